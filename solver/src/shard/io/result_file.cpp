#include "shard/io/result_file.hpp"

#include <stdexcept>

#include "shard/io/result_format.hpp"

namespace shard {

namespace fmt = result_format;

std::size_t DiagnosticsTable::column(std::string_view name) const {
  for (std::size_t k = 0; k < columns.size(); ++k)
    if (columns[k] == name) return k;
  throw std::out_of_range("diagnostics table has no column " + std::string(name));
}

ResultFile::ResultFile(const std::filesystem::path& path) : path_(path) {
  const std::string where = path.string();
  if (!std::filesystem::exists(path))
    throw std::runtime_error("result file " + where + " not found");
  hdf5::ErrorSilencer silence;
  if (H5Fis_hdf5(path.c_str()) <= 0) {
    H5Eclear2(H5E_DEFAULT);
    throw std::runtime_error(where + " is not an HDF5 file");
  }
  file_ = hdf5::checked(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose,
                        "cannot open result file " + where);
  const hid_t root = file_.get();
  if (!hdf5::has_attribute(root, fmt::kFormatAttribute) ||
      hdf5::read_string_attribute(root, fmt::kFormatAttribute) != fmt::kFormatName)
    throw std::runtime_error(where + " is not a " + std::string(fmt::kFormatName) +
                             " file (root attribute format)");
  format_version_ = static_cast<int>(hdf5::read_int_attribute(root, fmt::kVersionAttribute));
  if (format_version_ < 1 || format_version_ > fmt::kFormatVersion)
    throw std::runtime_error(where + " has format version " + std::to_string(format_version_) +
                             "; this build reads versions 1 to " +
                             std::to_string(fmt::kFormatVersion));
  dimension_ = static_cast<int>(hdf5::read_int_attribute(root, fmt::kDimensionAttribute));
  if (dimension_ < 1 || dimension_ > 3)
    throw std::runtime_error(where + " has dimension " + std::to_string(dimension_));
  title_ = hdf5::read_string_attribute(root, fmt::kTitleAttribute);
  created_ = hdf5::read_string_attribute(root, fmt::kCreatedAttribute);
  completed_ = hdf5::read_int_attribute(root, fmt::kCompletedAttribute) != 0;
  if (hdf5::has_attribute(root, fmt::kIntervalAttribute))
    output_interval_ = hdf5::read_double_attribute(root, fmt::kIntervalAttribute);
  if (hdf5::has_attribute(root, fmt::kBodyNamesAttribute))
    body_names_ = hdf5::read_strings_attribute(root, fmt::kBodyNamesAttribute);
  if (hdf5::has_attribute(root, fmt::kMaterialNamesAttribute))
    material_names_ = hdf5::read_strings_attribute(root, fmt::kMaterialNamesAttribute);

  // Output steps are /steps/000000, 000001, ...; a step counts once its field list is written
  // (the writer sets it last), so a step cut short by a crash is left out.
  for (std::size_t k = 0;; ++k) {
    const std::string group_path = fmt::step_group_path(k);
    if (!hdf5::link_exists(root, fmt::kStepsGroup) || !hdf5::link_exists(root, group_path)) break;
    hdf5::Handle group = hdf5::open_group(root, group_path);
    if (!hdf5::has_attribute(group.get(), fmt::kFieldsAttribute)) break;
    times_.push_back(hdf5::read_double_attribute(group.get(), fmt::kTimeAttribute));
    solver_steps_.push_back(
        static_cast<long>(hdf5::read_int_attribute(group.get(), fmt::kStepAttribute)));
    particle_counts_.push_back(static_cast<std::size_t>(
        hdf5::read_int_attribute(group.get(), fmt::kParticleCountAttribute)));
  }
}

std::string ResultFile::case_text() const {
  hdf5::ErrorSilencer silence;
  if (!hdf5::link_exists(file_.get(), fmt::kCaseDataset)) return {};
  return hdf5::read_string_dataset(file_.get(), fmt::kCaseDataset);
}

void ResultFile::check_step(std::size_t step) const {
  if (step >= step_count())
    throw std::out_of_range(
        "output step " + std::to_string(step) + " is out of range: " + path_.string() +
        " has output steps 0.." +
        (step_count() == 0 ? std::string("(none)") : std::to_string(step_count() - 1)));
}

double ResultFile::time(std::size_t step) const {
  check_step(step);
  return times_[step];
}

long ResultFile::solver_step(std::size_t step) const {
  check_step(step);
  return solver_steps_[step];
}

std::size_t ResultFile::particle_count(std::size_t step) const {
  check_step(step);
  return particle_counts_[step];
}

std::vector<ResultField> ResultFile::fields(std::size_t step) const {
  check_step(step);
  hdf5::ErrorSilencer silence;
  hdf5::Handle group = hdf5::open_group(file_.get(), fmt::step_group_path(step));
  std::vector<ResultField> out;
  for (const auto& name : hdf5::read_strings_attribute(group.get(), fmt::kFieldsAttribute)) {
    hdf5::Handle dataset = hdf5::open_dataset(group.get(), name);
    ResultField field;
    field.name = name;
    field.unit = hdf5::read_string_attribute(dataset.get(), fmt::kUnitAttribute);
    field.symbol = hdf5::read_string_attribute(dataset.get(), fmt::kSymbolAttribute);
    field.description = hdf5::read_string_attribute(dataset.get(), fmt::kDescriptionAttribute);
    const auto rank =
        fmt::rank_from_name(hdf5::read_string_attribute(dataset.get(), fmt::kRankAttribute));
    if (!rank)
      throw std::runtime_error(path_.string() + ": field " + name + " has an unknown rank");
    field.rank = *rank;
    field.integer = hdf5::is_integer_dataset(dataset.get());
    out.push_back(std::move(field));
  }
  return out;
}

bool ResultFile::has_dataset(std::size_t step, std::string_view name) const {
  check_step(step);
  hdf5::ErrorSilencer silence;
  return hdf5::link_exists(file_.get(), fmt::step_group_path(step) + "/" + std::string(name));
}

FieldData ResultFile::read_field(std::size_t step, std::string_view name) const {
  if (!has_dataset(step, name))
    throw std::out_of_range(path_.string() + ": output step " + std::to_string(step) +
                            " has no dataset " + std::string(name));
  hdf5::ErrorSilencer silence;
  hdf5::Handle dataset =
      hdf5::open_dataset(file_.get(), fmt::step_group_path(step) + "/" + std::string(name));
  FieldData data;
  for (hsize_t d : hdf5::dataset_shape(dataset.get()))
    data.shape.push_back(static_cast<std::size_t>(d));
  data.values = hdf5::read_doubles(dataset.get());
  return data;
}

DiagnosticsTable ResultFile::read_table(const std::string& name) const {
  DiagnosticsTable table;
  hdf5::Handle dataset = hdf5::open_dataset(file_.get(), name);
  table.columns = hdf5::read_strings_attribute(dataset.get(), fmt::kColumnsAttribute);
  table.units = hdf5::read_strings_attribute(dataset.get(), fmt::kUnitsAttribute);
  const auto shape = hdf5::dataset_shape(dataset.get());
  if (shape.size() != 2 || shape[1] != table.columns.size())
    throw std::runtime_error(path_.string() + ": " + name + " does not match its columns");
  table.rows = static_cast<std::size_t>(shape[0]);
  table.values = hdf5::read_doubles(dataset.get());
  return table;
}

DiagnosticsTable ResultFile::read_interface_forces() const {
  hdf5::ErrorSilencer silence;
  if (!hdf5::link_exists(file_.get(), fmt::kInterfaceForcesDataset)) return {};
  return read_table(fmt::kInterfaceForcesDataset);
}

DiagnosticsTable ResultFile::read_fragments(std::size_t step) const {
  check_step(step);
  hdf5::ErrorSilencer silence;
  const std::string name = fmt::step_group_path(step) + "/" + fmt::kFragmentsName;
  if (!hdf5::link_exists(file_.get(), name)) return {};
  return read_table(name);
}

std::vector<std::int64_t> ResultFile::read_broken_bonds(std::size_t step) const {
  check_step(step);
  hdf5::ErrorSilencer silence;
  const std::string name = fmt::step_group_path(step) + "/" + fmt::kBrokenBondsName;
  if (!hdf5::link_exists(file_.get(), name)) return {};
  hdf5::Handle dataset = hdf5::open_dataset(file_.get(), name);
  const auto shape = hdf5::dataset_shape(dataset.get());
  if (shape.size() != 2 || shape[1] != 2)
    throw std::runtime_error(path_.string() + ": " + name + " is not a (bonds, 2) table");
  return hdf5::read_int64s(dataset.get());
}

DiagnosticsTable ResultFile::read_diagnostics() const {
  hdf5::ErrorSilencer silence;
  DiagnosticsTable table = read_table(fmt::kDiagnosticsDataset);

  if (hdf5::link_exists(file_.get(), fmt::kTimeStepLimitDataset)) {
    hdf5::Handle limits = hdf5::open_dataset(file_.get(), fmt::kTimeStepLimitDataset);
    const auto limit_shape = hdf5::dataset_shape(limits.get());
    const std::size_t count = limit_shape.empty() ? 0 : static_cast<std::size_t>(limit_shape[0]);
    hdf5::Handle type = fmt::time_step_limit_type();
    std::vector<fmt::TimeStepLimitRecord> records(count);
    if (count > 0)
      hdf5::check(H5Dread(limits.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, records.data()),
                  "HDF5: cannot read " + std::string(fmt::kTimeStepLimitDataset));
    for (const auto& record : records) {
      std::size_t length = 0;
      while (length < fmt::kReasonLength && record.reason[length] != '\0')
        ++length;
      table.limit_reasons.emplace_back(record.reason, length);
      table.limit_particle_ids.push_back(record.particle_id);
    }
  }
  return table;
}

}  // namespace shard
