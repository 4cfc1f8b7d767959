#pragma once
// The result writer: one HDF5 file STEM.h5 per run, a group per output step with every particle
// field (names and units from the field declarations, the physics packages' included), the
// diagnostics table, the forces on the interfaces (contacts, rigid planes), the fragments and
// broken bonds of runs with bonds, and the XDMF sidecar STEM.xdmf for stock ParaView. What a
// package writes it hands over itself (PhysicsPackage::write_outputs). Layout: docs/results.md.

#include <cstddef>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "shard/io/hdf5_support.hpp"
#include "shard/io/run_provenance.hpp"
#include "shard/physics/physics_package.hpp"
#include "shard/simulation/model.hpp"
#include "shard/simulation/observer.hpp"

namespace shard {

/// Where a result writer stands between two steps, as a checkpoint records it (docs/results.md,
/// "Checkpoints in runs"): a restart from that checkpoint keeps the first `steps` output steps
/// (and as many rows of each table) and goes on from there as the writer would have.
struct ResultResumePoint {
  std::size_t steps = 0;                     ///< output steps written
  double next_output_time = 0.0;             ///< s: the time of the next regular output
  long last_written_step = -1;               ///< solver step of the last output; -1: none
  std::size_t shared_connectivity_size = 0;  ///< length of /connectivity
  std::vector<std::string> grids_xml;        ///< the sidecar's grid of each kept output step
  /// rows of the diagnostics, time-step limit and interface-force tables written (the output
  /// steps' and the diagnostics interval's)
  std::size_t rows = 0;
  double next_row_time = 0.0;  ///< s: the time of the next row of the diagnostics interval
  long last_row_step = -1;     ///< solver step of the last row; -1: none
};

/// Writes a run's results as it goes. Output at t = 0 (on_start), at the first step at or past
/// each multiple of the output interval (interval 0: first and last only), and at the end. Every
/// output step is flushed to disk and the sidecar rewritten atomically, so a crash loses at most
/// one interval and never corrupts what was written. Every dataset carries a Fletcher32 checksum
/// and the file's metadata the 1.8 format's checksums, so that readers detect damaged bytes
/// (docs/results.md, "Integrity"). Not copyable (it owns the open file).
/// The particle fields every output step writes, whatever [output].fields selects: the
/// positions (the XDMF geometry), the ids (broken bonds are id pairs), the bodies (the plugin's
/// blocks), the masses (the fragments' masses) and the fragments (the plugin's fragment filters).
inline constexpr std::string_view kAlwaysWrittenFields[] = {"position", "id", "body", "mass",
                                                            "fragment"};

template <int Dim>
class ResultWriter final : public Observer<Dim> {
 public:
  /// Creates DIRECTORY/STEM.h5 (and the directory if needed) and writes the root attributes.
  /// Throws std::runtime_error naming the path if STEM.h5 exists and `overwrite` is false, and
  /// std::invalid_argument for an empty stem or a negative or non-finite interval.
  ResultWriter(std::filesystem::path directory, std::string stem, double output_interval,
               std::string title, std::string case_text, bool overwrite = false);
  /// Reopens the result `h5_path` of a run restarted from a checkpoint (docs/results.md,
  /// "Checkpoints in runs"): keeps the first `point.steps` output steps and as many rows of the
  /// diagnostics, time-step limit and interface-force tables, removes the later ones (the file
  /// then reads as if the run had never gone past the checkpoint), rewrites the sidecar from
  /// `point.grids_xml`, marks the file not completed, and goes on as the writer was at the
  /// checkpoint: on_start writes nothing. Throws std::runtime_error, naming what is wrong, when
  /// the file is not a result of this dimension or lacks steps or rows the checkpoint counts.
  ResultWriter(const std::filesystem::path& h5_path, double output_interval, std::string title,
               const ResultResumePoint& point);
  ~ResultWriter() override;
  ResultWriter(const ResultWriter&) = delete;
  ResultWriter& operator=(const ResultWriter&) = delete;

  /// Rows of the diagnostics, time-step limit and interface-force tables also at the first step
  /// at or past each multiple of `seconds` (> 0), besides those of the output steps (a contact
  /// time wants a finer force history than the fields; [output].diagnostics_interval). Before
  /// the run starts; throws std::invalid_argument for a value that is not finite and > 0.
  void set_diagnostics_interval(double seconds);
  /// Writes only these particle fields at each output step, besides those every result has
  /// (kAlwaysWrittenFields: the readers, the plugin and `shard fragments` need them), in the
  /// fields' order; empty: all ([output].fields). Before the run starts.
  void select_fields(std::vector<std::string> names);
  /// The names of the particle fields an output step of `simulation` would write, in order,
  /// the selection left aside.
  static std::vector<std::string> available_fields(const Simulation<Dim>& simulation);

  void on_start(const Simulation<Dim>& simulation) override;
  void on_step(const Simulation<Dim>& simulation) override;
  /// Writes the last state as an output step (unless it is the last one written), whatever the
  /// outcome, then finish(outcome).
  void on_finish(const Simulation<Dim>& simulation, const RunOutcome& outcome) override;

  /// Writes one output step from a state, without a Simulation (tests, converters): the step's
  /// time and solver step number come from `diagnostics`, the limit from `vote`; then the
  /// packages' fields, in their order, and for the bonds a package hands over the fragments
  /// (damage/fragments.hpp: the field `fragment` and the step's `fragments` table) and the
  /// step's `broken_bonds` (particle id pairs).
  void write_step(const Particles<Dim>& particles, const Diagnostics& diagnostics,
                  const TimeStepVote& vote,
                  std::span<const std::unique_ptr<PhysicsPackage<Dim>>> packages = {});
  /// Records the model's body and material names (root attributes body_names and
  /// material_names, indexed by the fields body and material), once; on_start calls it.
  void write_names(const Model<Dim>& model);
  /// Records where the run came from (root attributes shard_version, shard_commit,
  /// command_line, threads); `shard run` calls it before the run starts.
  void write_provenance(const RunProvenance& provenance);
  /// Records a restart of the run: appends `line` to the root attribute `restarts` (one string
  /// per restart, in order).
  void record_restart(const std::string& line);
  /// Where the writer stands now (see ResultResumePoint); with the sidecar's grids only when
  /// `with_grids`, since a checkpoint observer takes the rest at every step.
  ResultResumePoint resume_point(bool with_grids) const;
  /// Records how the run ended (root attributes status, the outcome's text, and completed, 1 or
  /// 0) and when (finished), and closes the file; later writes throw std::logic_error. The file
  /// reads status "running" until then.
  void finish(const RunOutcome& outcome);
  /// finish() with RunStatus::completed or, for false, RunStatus::failed (writers without a run).
  void finish(bool completed);

  const std::filesystem::path& h5_path() const { return h5_path_; }
  const std::filesystem::path& xdmf_path() const { return xdmf_path_; }
  /// Output steps written so far.
  std::size_t steps_written() const { return grids_xml_.size(); }

 private:
  void write_output(const Simulation<Dim>& simulation);
  /// A row of each table from the simulation's state, between output steps; then a flush.
  void append_rows(const Simulation<Dim>& simulation);
  /// Whether the field is one the output steps write (the selection's or an always-written one).
  bool selected(std::string_view name) const;
  void append_diagnostics(const Diagnostics& diagnostics, const TimeStepVote& vote);
  void append_interface_forces(const Simulation<Dim>& simulation);
  void write_sidecar() const;

  std::filesystem::path h5_path_;
  std::filesystem::path xdmf_path_;
  std::string title_;
  double interval_;
  hdf5::Handle file_;
  hdf5::Handle diagnostics_;
  hdf5::Handle limits_;
  hdf5::Handle interface_forces_;  ///< created at the first output of a run that has interfaces
  std::vector<double> force_row_;
  std::size_t shared_connectivity_size_ = 0;  ///< length of /connectivity; 0: not written yet
  std::vector<std::string> grids_xml_;        ///< one XDMF grid per output step
  double next_output_time_ = 0.0;
  double diagnostics_interval_ = 0.0;  ///< s; 0: rows at the output steps only
  double next_row_time_ = 0.0;
  std::size_t rows_ = 0;             ///< rows of the tables written
  long last_row_step_ = -1;          ///< solver step of the last row; -1: none yet
  std::vector<std::string> fields_;  ///< the selection; empty: all
  long last_written_step_ = -1;      ///< solver step of the last output; -1: none yet
  bool resumed_ = false;             ///< reopened for a restart: on_start writes nothing
};

extern template class ResultWriter<1>;
extern template class ResultWriter<2>;
extern template class ResultWriter<3>;

}  // namespace shard
