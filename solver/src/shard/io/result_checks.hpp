#pragma once
// What a reader of a shard-result file checks before it trusts a value (docs/results.md, "What
// the readers check"): shapes against the step's particle count and the dimension, the values
// the format constrains (masses finite and positive, body, material and fragment indices in
// range, broken bonds between ids of the step, the fragment and diagnostics tables), and the
// message a refusal gives, "FILE: DATASET: what is wrong". ResultFile applies these to every
// dataset it reads, so `shard info`, `shard export`, `shard fragments` and the ParaView plugin
// refuse a damaged file the same way instead of crashing or printing a figure made of garbage.

#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "shard/particles/field_info.hpp"

namespace shard {

struct DiagnosticsTable;

/// A result file that does not hold what the format says: the message names the file, the
/// object (dataset, group or attribute) and what is wrong.
class ResultFileError : public std::runtime_error {
 public:
  ResultFileError(const std::string& file, const std::string& object, const std::string& what);
};

namespace result_checks {

/// Where a check looks: the file (as the user named it) and the object's path inside it.
struct Where {
  std::string file;
  std::string object;
  [[noreturn]] void refuse(const std::string& what) const;
};

/// What the format requires of the values of a per-particle dataset.
enum class ValueRule {
  any,              ///< no constraint (a run stopped by a guard may hold non-finite states)
  finite_positive,  ///< mass: never changes in a run, so anything else is damage
  particle_id,      ///< id: an integer >= 0
  index,            ///< body, material, fragment: an integer in [0, count) (count 0: >= 0)
};

/// The rule of the per-particle dataset `name` ("mass", "body", ...).
ValueRule value_rule(std::string_view name);
/// Whether the dataset `name` must be stored as integers (the fields readers use as indices).
bool integer_field(std::string_view name);

/// The shortest text that reads back as `value` ("1e-06", "nan"), independent of the locale.
std::string number_text(double value);

/// "(452, 3)".
std::string shape_text(std::span<const std::size_t> shape);

/// The shape of a field of `rank` in a `dimension`-D result of n particles: (n), (n, Dim) or
/// (n, Dim, Dim).
std::vector<std::size_t> field_shape(FieldRank rank, int dimension, std::size_t n);

/// Refuses `shape` unless it is `expected`; for a one-dimensional dataset the message counts
/// values against particles ("448 values, the step has 452 particles").
void check_shape(const Where& where, std::span<const std::size_t> shape,
                 std::span<const std::size_t> expected, std::string_view what_expected);

/// Refuses the first value of `values` that breaks `rule`; `count` is the number of bodies,
/// materials or fragments an index must stay below (0: no upper bound known). `what` completes
/// the message: "masses" ("...: masses must be finite and positive"), "a body index (the file
/// names 2 bodies)" ("value 7 at particle index 12 is not a body index (...)").
void check_values(const Where& where, std::span<const double> values, ValueRule rule,
                  std::size_t count, std::string_view what);

/// The columns of a (rows, columns) table against its `columns` and `units` attributes, and the
/// presence of the columns a reader needs.
void check_table_columns(const Where& where, const DiagnosticsTable& table,
                         std::span<const std::string_view> required);

/// Refuses a non-zero value in the components a `dimension`-D result leaves unused: component
/// (index % 3) >= dimension of each (x, y, z) triple of `columns` (the components are columns
/// first, first .. first + 3 k - 1) of the table, or of each row of an (n, 3) padded copy.
/// Unused components are stored as zeros, and a damaged zero is what Fletcher32 can miss (it
/// sums 16-bit words modulo 65535, so 0x0000 and 0xffff count the same).
void check_unused_components(const Where& where, std::span<const double> values,
                             std::size_t row_length, std::size_t first, std::size_t triples,
                             int dimension, std::span<const std::string> column_names = {});

/// The fragment table of a step of n particles and `bodies` bodies (0: not named) of a
/// `dimension`-D result: the documented columns, finite values, integer body indices in range,
/// particle counts >= 1 that sum to n, masses finite and positive, radii >= 0, zeros in the
/// unused components.
void check_fragment_table(const Where& where, const DiagnosticsTable& table, std::size_t n,
                          std::size_t bodies, int dimension);

/// The diagnostics table of a `dimension`-D result: the documented columns; step, time and dt
/// finite and >= 0, the time non-decreasing; the mass finite and >= 0; zeros in the unused
/// momentum and external-impulse components (energies and momenta may be non-finite in the last
/// state of a run stopped by a guard).
void check_diagnostics(const Where& where, const DiagnosticsTable& table, int dimension);

/// The broken bonds of a step, flattened (id_i, id_j) pairs: id_i < id_j, both ids of the step
/// (`step_ids`, the step's field id, in any order).
void check_broken_bonds(const Where& where, std::span<const std::int64_t> pairs,
                        std::span<const double> step_ids);

}  // namespace result_checks
}  // namespace shard
