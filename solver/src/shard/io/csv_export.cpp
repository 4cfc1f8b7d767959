#include "shard/io/csv_export.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "shard/io/result_file.hpp"

namespace shard {

namespace {

/// One CSV column: its header and where its values come from (component `component` of a
/// dataset with `stride` values per particle).
struct Column {
  Column(std::string header_text, std::vector<double> column_values, std::size_t values_stride,
         std::size_t values_component)
      : header(std::move(header_text)),
        values(std::move(column_values)),
        stride(values_stride),
        component(values_component) {}
  std::string header;
  std::vector<double> values;
  std::size_t stride = 1;
  std::size_t component = 0;
  std::vector<std::string> text;               ///< a column of words instead (values empty)
  const std::vector<double>* table = nullptr;  ///< values read from a table's instead of `values`
};

std::string header_for(std::string_view label, std::string_view unit) {
  std::string header(label);
  if (!unit.empty() && unit != "1") {
    header += '[';
    header += unit;
    header += ']';
  }
  return header;
}

/// The fixed columns, in order: field name, CSV label (without components).
struct FixedColumn {
  std::string_view field;
  std::string_view label;
};
constexpr FixedColumn kFixedScalars[] = {
    {"mass", "m"},
    {"density", "rho"},
    {"pressure", "p"},
    {"specific_internal_energy", "e"},
    {"smoothing_length", "h"},
    {"sound_speed", "c"},
    {"body", "body"},
    {"material", "material"},
    {"id", "id"},
};

void append_number(std::string& line, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  line.append(buffer, result.ptr);
}

/// The step index `step` asks for (the last for none), refusing one outside the file and an
/// existing `csv` unless overwriting.
std::size_t checked_step(const ResultFile& file, const std::filesystem::path& h5,
                         std::optional<long> step, const std::filesystem::path& csv,
                         bool overwrite) {
  const std::size_t steps = file.step_count();
  if (steps == 0) throw std::runtime_error(h5.string() + " has no output steps");
  if (step && (*step < 0 || static_cast<std::size_t>(*step) >= steps))
    throw std::out_of_range("output step " + std::to_string(*step) +
                            " is out of range: " + h5.string() + " has output steps 0.." +
                            std::to_string(steps - 1) + " (or last)");
  if (!overwrite && std::filesystem::exists(csv))
    throw std::runtime_error("CSV file " + csv.string() +
                             " exists; refusing to overwrite it (ask for overwrite to replace it)");
  return step ? static_cast<std::size_t>(*step) : steps - 1;
}

/// The header row and `rows` rows of `columns`.
void write_columns(const std::filesystem::path& csv, const std::vector<Column>& columns,
                   std::size_t rows) {
  std::ofstream out(csv, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write CSV file " + csv.string());
  std::string line;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (c > 0) line += ',';
    line += columns[c].header;
  }
  line += '\n';
  out << line;
  for (std::size_t i = 0; i < rows; ++i) {
    line.clear();
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (c > 0) line += ',';
      const Column& column = columns[c];
      if (!column.text.empty())
        line += column.text[i];
      else
        append_number(line, (column.table ? *column.table
                                          : column.values)[i * column.stride + column.component]);
    }
    line += '\n';
    out << line;
  }
  out.flush();
  if (!out) throw std::runtime_error("cannot write CSV file " + csv.string());
}

}  // namespace

void export_csv(const std::filesystem::path& h5, std::optional<long> step,
                const std::filesystem::path& csv, bool overwrite) {
  const ResultFile file(h5);
  const std::size_t k = checked_step(file, h5, step, csv, overwrite);

  // Every dataset of the step is read and checked first, so that a damaged step is refused as a
  // whole (ResultFileError naming the dataset) rather than exported in part.
  file.verify(k);
  const std::size_t n = file.particle_count(k);
  const int dim = file.dimension();
  const std::vector<ResultField> fields = file.fields(k);
  const auto find = [&](std::string_view name) -> const ResultField* {
    for (const auto& f : fields)
      if (f.name == name) return &f;
    return nullptr;
  };

  std::vector<Column> columns;
  std::vector<std::string_view> used;
  const auto add_vector = [&](std::string_view name, std::string_view prefix) {
    const ResultField* field = find(name);
    if (field == nullptr) return;
    used.push_back(name);
    FieldData data = file.read_field(k, name);
    const char* axes[3] = {"x", "y", "z"};
    for (int d = 0; d < dim; ++d)
      columns.push_back({header_for(std::string(prefix) + axes[d], field->unit), data.values,
                         static_cast<std::size_t>(dim), static_cast<std::size_t>(d)});
  };
  const auto add_scalar = [&](std::string_view name, std::string_view label) {
    const ResultField* field = find(name);
    if (field == nullptr || field->rank != FieldRank::scalar) return;
    used.push_back(name);
    columns.push_back({header_for(label, field->unit), file.read_field(k, name).values, 1, 0});
  };

  add_vector("position", "");
  add_vector("velocity", "v");
  for (const auto& fixed : kFixedScalars)
    add_scalar(fixed.field, fixed.label);
  for (const auto& field : fields)
    if (field.rank == FieldRank::scalar &&
        std::find(used.begin(), used.end(), field.name) == used.end())
      add_scalar(field.name, field.name);

  for (const auto& column : columns)
    if (column.values.size() != n * column.stride)
      throw std::runtime_error(h5.string() + ": column " + column.header +
                               " does not have one value per particle");

  write_columns(csv, columns, n);
}

void export_fe_csv(const std::filesystem::path& h5, std::optional<long> step,
                   const std::string& part, bool elements, const std::filesystem::path& csv,
                   bool overwrite) {
  const ResultFile file(h5);
  const std::size_t k = checked_step(file, h5, step, csv, overwrite);
  std::string names;
  bool found = false;
  for (const ResultFePart& p : file.fe_parts()) {
    if (!names.empty()) names += ", ";
    names += p.name;
    found |= p.name == part;
  }
  if (!found)
    throw std::out_of_range(h5.string() + " has no FE part " + part +
                            (names.empty() ? " (it has none)" : "; it has: " + names));
  file.verify(k);  // the whole step first, as export_csv does
  const FeCentre centre = elements ? FeCentre::elements : FeCentre::nodes;
  const std::vector<ResultField> fields = file.fe_fields(k, part, centre);
  std::vector<Column> columns;
  std::vector<std::string> used;
  const auto add_vector = [&](const std::string& name, const std::string& prefix) {
    for (const ResultField& field : fields)
      if (field.name == name && field.rank == FieldRank::vector) {
        used.push_back(name);
        const std::vector<double> values = file.read_fe_field(k, part, centre, name).values;
        const char* axes[3] = {"x", "y", "z"};
        for (std::size_t d = 0; d < 3; ++d)
          columns.push_back({header_for(prefix + axes[d], field.unit), values, 3, d});
      }
  };
  std::size_t rows = 0;
  if (elements) {
    const ResultFeMesh mesh = file.read_fe_mesh(part);
    rows = mesh.elements;
    std::vector<double> index(rows), nodes(mesh.hexahedra.begin(), mesh.hexahedra.end());
    for (std::size_t e = 0; e < rows; ++e)
      index[e] = static_cast<double>(e);
    columns.push_back({"element", index, 1, 0});
    for (std::size_t a = 0; a < 8; ++a)
      columns.push_back({std::string(1, 'n').append(std::to_string(a)), nodes, 8, a});
  } else {
    add_vector("position", "");
    add_vector("velocity", "v");
    add_vector("displacement", "u");
    for (const ResultField& field : fields)
      if (field.rank == FieldRank::vector &&
          std::find(used.begin(), used.end(), field.name) == used.end())
        add_vector(field.name, field.name);
    if (!columns.empty()) rows = columns.front().values.size() / 3;
  }
  for (const ResultField& field : fields)
    if (field.rank == FieldRank::scalar)
      columns.push_back({header_for(field.name, field.unit),
                         file.read_fe_field(k, part, centre, field.name).values, 1, 0});
  for (const Column& column : columns)
    if (column.values.size() != rows * column.stride)
      throw std::runtime_error(h5.string() + ": FE part " + part + ": column " + column.header +
                               " does not have one value per " + (elements ? "element" : "node"));
  write_columns(csv, columns, rows);
}

void export_table_csv(const std::filesystem::path& h5, ExportTable table,
                      const std::filesystem::path& csv, bool overwrite) {
  const ResultFile file(h5);
  if (!overwrite && std::filesystem::exists(csv))
    throw std::runtime_error("CSV file " + csv.string() +
                             " exists; refusing to overwrite it (ask for overwrite to replace it)");
  const DiagnosticsTable diagnostics = file.read_diagnostics();
  std::vector<Column> columns;
  const auto add_columns = [&](const DiagnosticsTable& from, std::size_t first, std::size_t last) {
    for (std::size_t c = first; c < last; ++c) {
      columns.emplace_back(header_for(from.columns[c], from.units[c]), std::vector<double>{},
                           from.columns.size(), c);
      columns.back().table = &from.values;
    }
  };
  std::size_t rows = diagnostics.rows;
  if (table == ExportTable::diagnostics) {
    add_columns(diagnostics, 0, diagnostics.columns.size());
    // The limit of each row, where every row has one (a killed run may leave the last without).
    if (diagnostics.limit_reasons.size() == rows) {
      columns.emplace_back("limit", std::vector<double>{}, 1, 0);
      columns.back().text = diagnostics.limit_reasons;
      std::vector<std::string> ids;
      for (const std::int64_t id : diagnostics.limit_particle_ids)
        ids.push_back(std::to_string(id));
      columns.emplace_back("limit_particle_id", std::vector<double>{}, 1, 0);
      columns.back().text = std::move(ids);
    }
    write_columns(csv, columns, rows);
    return;
  }
  const DiagnosticsTable forces = file.read_interface_forces();
  if (forces.columns.empty())
    throw std::runtime_error(h5.string() +
                             " has no interface forces (the run had no contacts, rigid planes or "
                             "rigid surfaces)");
  // Each row of the two tables is written at once; a run killed between them leaves one more
  // diagnostics row.
  rows = std::min(rows, forces.rows);
  for (const char* name : {"step", "time"}) {
    const std::size_t c = diagnostics.column(name);
    add_columns(diagnostics, c, c + 1);
  }
  add_columns(forces, 0, forces.columns.size());
  write_columns(csv, columns, rows);
}

}  // namespace shard
