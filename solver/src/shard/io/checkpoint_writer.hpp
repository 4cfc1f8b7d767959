#pragma once
// The checkpoints of a run (docs/results.md, "Checkpoints in runs"): an observer that writes the
// run's complete state (Simulation::save_state) and where its result writer stands
// (ResultResumePoint) to STEM.checkpoint.h5, atomically (io/checkpoint_file.hpp), every interval
// of simulated or wall-clock time and at the end of the run, so that `shard run --restart`
// continues from the last one into the same result as if the run had not stopped.

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <string>

#include "shard/core/state_archive.hpp"
#include "shard/io/result_writer.hpp"
#include "shard/simulation/observer.hpp"

namespace shard {

/// Puts a result writer's resume point into `archive` under "result/".
void save_resume_point(StateArchive& archive, const ResultResumePoint& point);
/// The resume point that save_resume_point put into `archive`; StateArchiveError when the
/// archive has none (a checkpoint written without a result, by a test).
ResultResumePoint load_resume_point(const StateArchive& archive);

/// Writes the checkpoints of a run. Place it after the result writer among the observers, so
/// that the output of a step is in the resume point of that step's checkpoint. Not copyable.
template <int Dim>
class CheckpointWriter final : public Observer<Dim> {
 public:
  /// `interval` > 0 s: simulated time between checkpoints, or real time when `wall_clock`.
  /// `record` is added to every checkpoint under "run/" (what the command line needs to restart:
  /// the case file's path, the seed offset, the thread count). Throws std::invalid_argument for
  /// an interval that is not positive and finite.
  CheckpointWriter(std::filesystem::path path, std::string case_text, double interval,
                   bool wall_clock, const ResultWriter<Dim>& result, StateArchive record);
  CheckpointWriter(const CheckpointWriter&) = delete;
  CheckpointWriter& operator=(const CheckpointWriter&) = delete;

  void on_start(const Simulation<Dim>& simulation) override;
  void on_step(const Simulation<Dim>& simulation) override;
  /// The last checkpoint, at the final step, when the run completed.
  /// A checkpoint of the last state when the run completed or was interrupted.
  void on_finish(const Simulation<Dim>& simulation, const RunOutcome& outcome) override;

  /// Writes a checkpoint of the state now, with the result writer as it stood after the last
  /// step the observers saw (an interrupt's checkpoint, say); nothing when this step already has
  /// one. Throws std::runtime_error when the file cannot be written.
  void write_now(const Simulation<Dim>& simulation);

  const std::filesystem::path& path() const { return path_; }
  std::size_t count() const { return count_; }         ///< checkpoints written
  std::uintmax_t bytes() const { return bytes_; }      ///< size of the last one
  double seconds_writing() const { return seconds_; }  ///< wall time in save and write

 private:
  bool due(const Simulation<Dim>& simulation) const;

  std::filesystem::path path_;
  std::string case_text_;
  double interval_;
  bool wall_clock_;
  const ResultWriter<Dim>& result_;
  StateArchive record_;
  ResultResumePoint point_;  ///< the result writer after the last step seen (grids left out)
  double next_time_ = 0.0;   ///< s: simulated time of the next checkpoint
  std::chrono::steady_clock::time_point last_wall_;
  long last_step_ = -1;  ///< step of the last checkpoint; -1: none yet
  std::size_t count_ = 0;
  std::uintmax_t bytes_ = 0;
  double seconds_ = 0.0;
};

extern template class CheckpointWriter<1>;
extern template class CheckpointWriter<2>;
extern template class CheckpointWriter<3>;

}  // namespace shard
