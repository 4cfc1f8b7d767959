#include "shard/io/result_checks.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "shard/io/result_file.hpp"
#include "shard/io/result_format.hpp"

namespace shard {

ResultFileError::ResultFileError(const std::string& file, const std::string& object,
                                 const std::string& what)
    : std::runtime_error(file + ": " + (object.empty() ? std::string() : object + ": ") + what) {}

namespace result_checks {

namespace {

bool is_integer(double value) {
  return std::isfinite(value) && value == std::floor(value);
}

/// " (2 bodies)": what an index counts, for messages.
std::string index_limit_text(std::size_t count, std::string_view what) {
  return " (" + std::to_string(count) + " " + std::string(what) + ")";
}

}  // namespace

std::string number_text(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

void Where::refuse(const std::string& what) const {
  throw ResultFileError(file, object, what);
}

ValueRule value_rule(std::string_view name) {
  if (name == "mass") return ValueRule::finite_positive;
  if (name == "id") return ValueRule::particle_id;
  if (name == "body" || name == "material" || name == "fragment") return ValueRule::index;
  return ValueRule::any;
}

bool integer_field(std::string_view name) {
  return name == "body" || name == "material" || name == "fragment" || name == "id";
}

std::string shape_text(std::span<const std::size_t> shape) {
  std::string text = "(";
  for (std::size_t k = 0; k < shape.size(); ++k) {
    if (k > 0) text += ", ";
    text += std::to_string(shape[k]);
  }
  return text + (shape.size() == 1 ? ",)" : ")");
}

std::vector<std::size_t> field_shape(FieldRank rank, int dimension, std::size_t n) {
  const auto dim = static_cast<std::size_t>(dimension);
  switch (rank) {
    case FieldRank::scalar:
      return {n};
    case FieldRank::vector:
      return {n, dim};
    case FieldRank::tensor:
      return {n, dim, dim};
  }
  return {n};
}

void check_shape(const Where& where, std::span<const std::size_t> shape,
                 std::span<const std::size_t> expected, std::string_view what_expected) {
  if (std::equal(shape.begin(), shape.end(), expected.begin(), expected.end())) return;
  if (shape.size() == 1 && expected.size() == 1)
    where.refuse(std::to_string(shape[0]) + " values, the step has " + std::to_string(expected[0]) +
                 " particles");
  if (!shape.empty() && !expected.empty() && shape[0] != expected[0])
    where.refuse(std::to_string(shape[0]) + " rows (shape " + shape_text(shape) +
                 "), the step has " + std::to_string(expected[0]) + " particles");
  where.refuse("shape " + shape_text(shape) + ", " + std::string(what_expected) + " has shape " +
               shape_text(expected));
}

void check_values(const Where& where, std::span<const double> values, ValueRule rule,
                  std::size_t count, std::string_view what) {
  const auto at = [&](std::size_t i) {
    return "value " + number_text(values[i]) + " at particle index " + std::to_string(i);
  };
  switch (rule) {
    case ValueRule::any:
      return;
    case ValueRule::finite_positive:
      for (std::size_t i = 0; i < values.size(); ++i)
        if (!(std::isfinite(values[i]) && values[i] > 0.0))
          where.refuse(at(i) + ": " + std::string(what) + " must be finite and positive");
      return;
    case ValueRule::particle_id:
      for (std::size_t i = 0; i < values.size(); ++i)
        if (!(is_integer(values[i]) && values[i] >= 0.0))
          where.refuse(at(i) + ": particle ids are integers >= 0");
      return;
    case ValueRule::index:
      for (std::size_t i = 0; i < values.size(); ++i) {
        const double v = values[i];
        if (!is_integer(v) || v < 0.0 || (count > 0 && v >= static_cast<double>(count)))
          where.refuse(at(i) + " is not " + std::string(what));
      }
      return;
  }
}

void check_table_columns(const Where& where, const DiagnosticsTable& table,
                         std::span<const std::string_view> required) {
  if (table.units.size() != table.columns.size())
    where.refuse(std::to_string(table.columns.size()) + " column names but " +
                 std::to_string(table.units.size()) + " units (attributes columns and units)");
  if (table.values.size() != table.rows * table.columns.size())
    where.refuse(std::to_string(table.values.size()) + " values, not rows x columns = " +
                 std::to_string(table.rows) + " x " + std::to_string(table.columns.size()));
  for (std::string_view name : required)
    if (std::find(table.columns.begin(), table.columns.end(), name) == table.columns.end())
      where.refuse("no column " + std::string(name) + " (attribute columns)");
}

void check_unused_components(const Where& where, std::span<const double> values,
                             std::size_t row_length, std::size_t first, std::size_t triples,
                             int dimension, std::span<const std::string> column_names) {
  if (row_length == 0) return;
  const std::size_t rows = values.size() / row_length;
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = first; c < first + 3 * triples; ++c) {
      if (static_cast<int>((c - first) % 3) < dimension) continue;
      const double v = values[r * row_length + c];
      if (v == 0.0) continue;
      const std::string column =
          c < column_names.size() ? "column " + column_names[c] : "component " + std::to_string(c);
      where.refuse("row " + std::to_string(r) + ", " + column + ": value " + number_text(v) +
                   ": a " + std::to_string(dimension) + "D result stores 0 there");
    }
}

void check_fragment_table(const Where& where, const DiagnosticsTable& table, std::size_t n,
                          std::size_t bodies, int dimension) {
  check_table_columns(where, table, result_format::kFragmentColumns);
  const std::size_t body = table.column("body"), count = table.column("particle_count"),
                    mass = table.column("mass"), radius = table.column("radius_of_gyration");
  const auto cell = [&](std::size_t r, std::size_t c) {
    return "row " + std::to_string(r) + ", column " + table.columns[c] + ": value " +
           number_text(table.at(r, c));
  };
  double particles = 0.0;
  for (std::size_t r = 0; r < table.rows; ++r) {
    for (std::size_t c = 0; c < table.columns.size(); ++c)
      if (!std::isfinite(table.at(r, c))) where.refuse(cell(r, c) + ": values must be finite");
    const double b = table.at(r, body);
    if (!is_integer(b) || b < 0.0 || (bodies > 0 && b >= static_cast<double>(bodies)))
      where.refuse(cell(r, body) + " is not a body index" +
                   (bodies > 0 ? index_limit_text(bodies, "bodies") : std::string()));
    const double k = table.at(r, count);
    if (!is_integer(k) || k < 1.0 || k > static_cast<double>(n))
      where.refuse(cell(r, count) + ": a fragment has 1 to " + std::to_string(n) + " particles");
    if (!(table.at(r, mass) > 0.0))
      where.refuse(cell(r, mass) + ": fragment masses must be positive");
    if (!(table.at(r, radius) >= 0.0))
      where.refuse(cell(r, radius) + ": radii of gyration must be >= 0");
    particles += k;
  }
  if (particles != static_cast<double>(n))
    where.refuse("the fragments' particle counts sum to " + number_text(particles) +
                 ", the step has " + std::to_string(n) + " particles (each is in one fragment)");
  for (const char* vector : {"centroid.x", "velocity.x"})
    check_unused_components(where, table.values, table.columns.size(), table.column(vector), 1,
                            dimension, table.columns);
}

void check_diagnostics(const Where& where, const DiagnosticsTable& table, int dimension) {
  static constexpr std::string_view required[] = {"step",
                                                  "time",
                                                  "dt",
                                                  "mass",
                                                  "momentum_x",
                                                  "momentum_y",
                                                  "momentum_z",
                                                  "momentum_scale",
                                                  "kinetic_energy",
                                                  "internal_energy",
                                                  "potential_energy",
                                                  "total_energy"};
  check_table_columns(where, table, required);
  const std::size_t step = table.column("step"), time = table.column("time"),
                    dt = table.column("dt"), mass = table.column("mass");
  for (std::size_t r = 0; r < table.rows; ++r)
    for (std::size_t c : {step, time, dt, mass}) {
      const double v = table.at(r, c);
      if (!(std::isfinite(v) && v >= 0.0))
        where.refuse("row " + std::to_string(r) + ", column " + table.columns[c] + ": value " +
                     number_text(v) + ": must be finite and >= 0");
      if (c == time && r > 0 && v < table.at(r - 1, time))
        where.refuse("row " + std::to_string(r) + ": time " + number_text(v) +
                     " is before the previous row's " + number_text(table.at(r - 1, time)));
    }
  check_unused_components(where, table.values, table.columns.size(), table.column("momentum_x"), 1,
                          dimension, table.columns);
  // The external impulse, in results written since it was kept.
  const auto impulse = std::find(table.columns.begin(), table.columns.end(), "external_impulse_x");
  if (impulse != table.columns.end() && impulse + 3 <= table.columns.end())
    check_unused_components(where, table.values, table.columns.size(),
                            table.column("external_impulse_x"), 1, dimension, table.columns);
}

void check_broken_bonds(const Where& where, std::span<const std::int64_t> pairs,
                        std::span<const double> step_ids) {
  std::vector<std::int64_t> ids;
  ids.reserve(step_ids.size());
  for (double id : step_ids)
    ids.push_back(static_cast<std::int64_t>(id));
  std::sort(ids.begin(), ids.end());
  for (std::size_t k = 0; k + 1 < pairs.size(); k += 2) {
    const std::string row = "row " + std::to_string(k / 2) + ": (" + std::to_string(pairs[k]) +
                            ", " + std::to_string(pairs[k + 1]) + ")";
    if (pairs[k] >= pairs[k + 1]) where.refuse(row + ": the smaller id must come first");
    for (std::int64_t id : {pairs[k], pairs[k + 1]})
      if (!std::binary_search(ids.begin(), ids.end(), id))
        where.refuse(row + ": " + std::to_string(id) + " is not the id of a particle of the step");
  }
}

}  // namespace result_checks
}  // namespace shard
