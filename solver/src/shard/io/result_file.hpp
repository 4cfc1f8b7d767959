#pragma once
// Reading a shard-result file (docs/results.md) through the file format alone, as the ParaView
// plugin, `shard info` and `shard export` do: no solver types beyond FieldRank. Every read is
// checked against the format (result_checks.hpp): a damaged or inconsistent file is refused
// with a ResultFileError that names the file, the dataset and what is wrong.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shard/io/hdf5_support.hpp"
#include "shard/io/result_checks.hpp"
#include "shard/io/run_provenance.hpp"
#include "shard/particles/field_info.hpp"

namespace shard {

/// A field of an output step, as its dataset's attributes describe it.
struct ResultField {
  std::string name;
  std::string symbol;
  std::string unit;
  std::string description;
  FieldRank rank = FieldRank::scalar;
  bool integer = false;  ///< stored as integers (body, material, id, fragment, ...)
};

/// An FE part of a result (docs/results.md, "FE parts"): its name and mesh size.
struct ResultFePart {
  std::string name;
  std::size_t nodes = 0;     ///< rows of /fe_parts/NAME/reference_position
  std::size_t elements = 0;  ///< rows of /fe_parts/NAME/hexahedra
};

/// The mesh of an FE part (docs/results.md, "FE parts"), as written once at its first output.
struct ResultFeMesh {
  std::size_t nodes = 0;
  std::size_t elements = 0;
  std::vector<double> reference_positions;  ///< nodes x 3, row-major: X of each node, m
  std::vector<std::int64_t> hexahedra;      ///< elements x 8, row-major: node indices in [0, nodes)
                                            ///< in the Hexahedron order of VTK and XDMF
};

/// Where the fields of an FE part sit: on its nodes (group nodes/) or its elements (elements/).
enum class FeCentre { nodes, elements };

/// The values of one dataset, converted to double, in the file's C (row-major) order.
struct FieldData {
  std::vector<double> values;
  std::vector<std::size_t> shape;  ///< (n), (n, Dim) or (n, Dim, Dim)
};

/// The diagnostics table: one row per output step.
struct DiagnosticsTable {
  std::vector<std::string> columns;
  std::vector<std::string> units;
  std::size_t rows = 0;
  std::vector<double> values;                    ///< rows x columns, row-major
  std::vector<std::string> limit_reasons;        ///< per row: "courant", "force", ...
  std::vector<std::int64_t> limit_particle_ids;  ///< per row; -1 when no particle limits dt

  double at(std::size_t row, std::size_t column) const {
    return values[row * columns.size() + column];
  }
  /// The index of the column named `name`; throws std::out_of_range if there is none.
  std::size_t column(std::string_view name) const;
};

/// What ResultFile::verify read.
struct VerifyReport {
  std::size_t datasets = 0;     ///< datasets read and checked that hold values (empty ones too
                                ///< are read, but have nothing to check)
  std::size_t checksummed = 0;  ///< of them, those with a Fletcher32 checksum (files written
                                ///< before checksums have none)
};

/// An open result file (read only). "Output step" k is the group /steps/k, k = 0..step_count()-1;
/// solver_step(k) is the simulation's step number at that output.
class ResultFile {
 public:
  /// Opens `path`; throws std::runtime_error naming the path if it is missing, not HDF5, not a
  /// shard-result file, or of a newer format version, and ResultFileError if its root or step
  /// attributes break the format (docs/results.md, "What the readers check").
  explicit ResultFile(const std::filesystem::path& path);
  /// Whether `path` is an HDF5 file whose root attribute format says shard-result (however
  /// damaged the rest): the ParaView plugin claims such files and reports what is wrong.
  static bool is_result_file(const std::filesystem::path& path) noexcept;
  ResultFile(ResultFile&&) noexcept = default;
  ResultFile& operator=(ResultFile&&) noexcept = default;

  const std::filesystem::path& path() const { return path_; }
  int format_version() const { return format_version_; }
  int dimension() const { return dimension_; }
  const std::string& title() const { return title_; }
  const std::string& created() const { return created_; }
  /// False when the run stopped on an error or is still running (root attribute completed = 0).
  bool completed() const { return completed_; }
  /// How the run ended (root attribute status, simulation/run_outcome.hpp: "running",
  /// "completed", "stopped by a guard: ...", "interrupted: ...", "failed: ..."); empty in a file
  /// from before it was recorded.
  const std::string& status() const { return status_; }
  /// The output interval the run asked for, in s (0: first and last only).
  double output_interval() const { return output_interval_; }
  /// The name of each body (index = field body) and material (index = field material), or empty
  /// for a file written without them (root attributes body_names, material_names).
  const std::vector<std::string>& body_names() const { return body_names_; }
  const std::vector<std::string>& material_names() const { return material_names_; }
  /// The case file text embedded at the start of the run.
  std::string case_text() const;
  /// The FE parts named by the root attribute fe_part_names, with their mesh sizes (empty for a
  /// result without FE bodies); throws ResultFileError when a named part has no mesh.
  std::vector<ResultFePart> fe_parts() const;
  /// The mesh of FE part `part`: /fe_parts/NAME/reference_position (float, (N, 3), finite) and
  /// /fe_parts/NAME/hexahedra (integers, (E, 8), every node index in [0, N)), read through their
  /// checksums; throws std::out_of_range when the file names no such part and ResultFileError,
  /// naming the dataset, when either breaks the format.
  ResultFeMesh read_fe_mesh(std::string_view part) const;
  /// The fields of FE part `part` at output step `step` on its nodes or elements, as the group's
  /// attribute fields lists them (docs/results.md, "FE parts"). Checked as fields() checks the
  /// particles': every listed dataset exists with its attributes, holds numbers and has the shape
  /// of its rank for the part's node or element count.
  std::vector<ResultField> fe_fields(std::size_t step, std::string_view part,
                                     FeCentre centre) const;
  /// One field of FE part `part` at output step `step`; throws std::out_of_range for an unknown
  /// step, part or field (a name the group's fields do not list). Checked as read_field checks a
  /// particle field: the shape, the checksum, and masses finite and positive.
  FieldData read_fe_field(std::size_t step, std::string_view part, FeCentre centre,
                          std::string_view name) const;
  /// Version, commit, command line and threads of the run that wrote the file (empty and 0 in
  /// files written before provenance was recorded, or by a writer that was given none).
  const RunProvenance& provenance() const { return provenance_; }
  /// When the run ended (UTC, ISO 8601), or empty while it runs or when it was killed.
  const std::string& finished() const { return finished_; }

  std::size_t step_count() const { return times_.size(); }
  const std::vector<double>& times() const { return times_; }
  double time(std::size_t step) const;
  long solver_step(std::size_t step) const;
  std::size_t particle_count(std::size_t step) const;

  /// The fields of an output step, in the solver's declaration order. Checked: every listed
  /// dataset exists with its attributes, holds numbers (integers for body, material, fragment and
  /// id) and has the shape of its rank for the step's particle count and the dimension.
  std::vector<ResultField> fields(std::size_t step) const;
  /// Whether the step has a dataset of that name (fields and helper datasets like position3).
  bool has_dataset(std::size_t step, std::string_view name) const;
  /// One dataset of an output step; throws std::out_of_range for an unknown step or name.
  /// Checked: the shape (as fields()), the checksum, and the values the format constrains
  /// (masses finite and positive; body, material and fragment indices in range; ids >= 0).
  FieldData read_field(std::size_t step, std::string_view name) const;

  DiagnosticsTable read_diagnostics() const;
  /// The /interface_forces table (columns "contact(A,B).x", "plane(0).y", ...; no time-step
  /// limits), or an empty one (no columns) when the run had no contacts or rigid walls.
  DiagnosticsTable read_interface_forces() const;
  /// The fragment table of output step `step` (columns "body", "particle_count", "mass",
  /// "centroid.x", ..., "radius_of_gyration"; damage/fragments.hpp), or an empty one (no columns)
  /// when the run had no pair damage.
  DiagnosticsTable read_fragments(std::size_t step) const;
  /// The broken bonds of output step `step` as particle id pairs (id_i, id_j), flattened, or
  /// empty when the run had no pair damage.
  std::vector<std::int64_t> read_broken_bonds(std::size_t step) const;

  /// Reads and checks every dataset of output step `step` (its fields, the padded copies, its
  /// connectivity, fragment table and broken bonds), so that a damaged byte anywhere in the
  /// step is reported; throws ResultFileError naming the first damaged dataset.
  VerifyReport verify(std::size_t step) const;
  /// Reads and checks every dataset of the file: /case, /connectivity, the diagnostics and
  /// interface-force tables, the FE parts' meshes, and every output step.
  VerifyReport verify() const;

 private:
  /// verify(step)'s part for the FE parts' fields of the step (their checksums).
  void verify_fe_parts(std::size_t step, VerifyReport& report) const;
  void check_step(std::size_t step) const;
  /// Throws std::out_of_range unless the file names FE part `part`.
  void check_fe_part(std::string_view part) const;
  /// The group /steps/NNNNNN/fe/PART/{nodes, elements} of an FE part's fields.
  std::string fe_group_path(std::size_t step, std::string_view part, FeCentre centre) const;
  /// The node or element count of FE part `part`, from its mesh's shape.
  std::size_t fe_count(std::string_view part, FeCentre centre) const;
  result_checks::Where where(std::string object) const { return {path_.string(), object}; }
  /// The fields the group `group_path` lists in its attribute `fields`, each checked: present
  /// with its unit, symbol, description and rank, stored as numbers (integers for the integer
  /// fields), of the shape of its rank for `count` entries. `counted` says what counts them in a
  /// refusal ("FE part P has N nodes"); none: the step's particles. `container` is what the
  /// group is ("step", "group").
  std::vector<ResultField> listed_fields(const std::string& group_path, std::size_t count,
                                         const std::optional<std::string>& counted,
                                         const std::string& container) const;
  /// Whether the link `object` exists; refuses (ResultFileError) when HDF5 cannot tell, as in a
  /// group whose header or link index is damaged, so that a damaged group never reads as absent.
  bool exists(const std::string& object) const;
  /// The dataset or group at `object` (a path from the root), opened once the object headers on
  /// the way to it are checked (io/hdf5_object_headers.hpp): a header whose signature was damaged
  /// would be parsed without its checksum.
  hdf5::Handle open_dataset(const std::string& object) const;
  hdf5::Handle open_group(const std::string& object) const;
  /// Refuses (ResultFileError at `object`) unless the object headers on the way to it are version
  /// 2 headers.
  void check_object_headers(const std::string& object) const;
  /// A float64 (rows, columns) table with `columns` and `units` attributes.
  DiagnosticsTable read_table(const std::string& name) const;
  /// The number of rows of the step's fragment table (0 without one), from its shape alone.
  std::size_t fragment_rows(std::size_t step) const;

  std::filesystem::path path_;
  hdf5::Handle file_;
  int format_version_ = 0;
  int dimension_ = 0;
  std::string title_;
  std::string created_;
  bool completed_ = false;
  std::string status_;
  double output_interval_ = 0.0;
  std::vector<std::string> body_names_;
  std::vector<std::string> material_names_;
  std::vector<std::string> fe_part_names_;
  RunProvenance provenance_;
  std::string finished_;
  std::uintmax_t file_size_ = 0;  ///< bytes: no dataset can need more
  std::vector<double> times_;
  std::vector<long> solver_steps_;
  std::vector<std::size_t> particle_counts_;
};

}  // namespace shard
