#include "shard/io/result_file.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "shard/io/hdf5_object_headers.hpp"
#include "shard/io/hdf5_superblock.hpp"
#include "shard/io/result_format.hpp"

namespace shard {

namespace fmt = result_format;
using result_checks::Where;

namespace {

/// Runs `read` and turns a failure of the HDF5 layer (std::runtime_error with HDF5's reason)
/// into a ResultFileError at `where`; refusals that are already ResultFileErrors pass through.
template <class Read>
auto guarded(const Where& where, Read&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const ResultFileError&) {
    throw;
  } catch (const std::out_of_range&) {
    throw;
  } catch (const std::exception& error) {
    const std::string reason = error.what();
    if (reason.find("metadata checksum") != std::string::npos)
      where.refuse("the metadata checksum does not match: the file's structure is damaged here (" +
                   reason + ")");
    where.refuse(reason);
  }
}

std::string class_name(H5T_class_t type_class) {
  switch (type_class) {
    case H5T_INTEGER:
      return "integers";
    case H5T_FLOAT:
      return "floating point";
    case H5T_STRING:
      return "strings";
    case H5T_COMPOUND:
      return "a compound type";
    default:
      return "a non-numeric type";
  }
}

/// Checks a dataset's storage before it is read: its shape must not need more bytes than the
/// file has (a damaged shape, caught before anything is allocated for it), and each of its chunks
/// must be in the chunk index (a damaged index makes HDF5 return zeros for a chunk it cannot
/// find: hdf5::chunk_index_problem).
void check_storage(const Where& where, hid_t dataset, std::uintmax_t file_size) {
  const std::vector<hsize_t> shape = guarded(where, [&] { return hdf5::dataset_shape(dataset); });
  hdf5::Handle type =
      guarded(where, [&] { return hdf5::checked(H5Dget_type(dataset), H5Tclose, "HDF5: type"); });
  long double bytes = static_cast<long double>(std::max<std::size_t>(H5Tget_size(type.get()), 1));
  for (hsize_t d : shape)
    bytes *= static_cast<long double>(d);
  if (bytes > static_cast<long double>(file_size)) {
    const std::vector<std::size_t> dims(shape.begin(), shape.end());
    where.refuse("shape " + result_checks::shape_text(dims) + " needs " +
                 std::to_string(static_cast<unsigned long long>(bytes)) +
                 " bytes, more than the file's " + std::to_string(file_size));
  }
  const std::string problem = guarded(where, [&] { return hdf5::chunk_index_problem(dataset); });
  if (!problem.empty()) where.refuse(problem);
}

/// Reads a whole dataset with `read`, reporting a Fletcher32 mismatch as damage and any other
/// failure with HDF5's reason.
template <class Read>
auto read_checksummed(const Where& where, hid_t dataset, Read&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const std::runtime_error& error) {
    const std::string reason = error.what();
    const bool checksum = reason.find("Fletcher32") != std::string::npos ||
                          reason.find("checksum") != std::string::npos;
    bool filtered = false;
    try {
      filtered = hdf5::has_fletcher32(dataset);
    } catch (const std::exception&) {
    }
    if (checksum && filtered)
      where.refuse("the Fletcher32 checksum does not match: the stored values are damaged");
    where.refuse("cannot be read: " + reason);
  }
}

/// The shape of a dataset as std::size_t.
std::vector<std::size_t> shape_of(const Where& where, hid_t dataset) {
  const auto dims = guarded(where, [&] { return hdf5::dataset_shape(dataset); });
  return std::vector<std::size_t>(dims.begin(), dims.end());
}

/// The names of the links of a group, in name order.
std::vector<std::string> link_names(hid_t group) {
  std::vector<std::string> names;
  const auto collect = [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
    static_cast<std::vector<std::string>*>(data)->emplace_back(name);
    return 0;
  };
  hdf5::check(H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect, &names),
              "HDF5: cannot list the group");
  return names;
}

/// Counts a dataset that verify() has read, when it holds values (an empty one has nothing to
/// check, and HDF5 stores it without chunks or checksum).
void note(VerifyReport& report, const Where& where, hid_t dataset) {
  std::size_t values = 1;
  for (hsize_t d : guarded(where, [&] { return hdf5::dataset_shape(dataset); }))
    values *= static_cast<std::size_t>(d);
  if (values == 0) return;
  ++report.datasets;
  if (guarded(where, [&] { return hdf5::has_fletcher32(dataset); })) ++report.checksummed;
}

/// The refusal of a result in the HDF5 format without checksums, and how to read an intact one.
constexpr char kOlderFormatAdvice[] =
    "the file is in the HDF5 format without checksums, so it is not a shard-result as this build "
    "writes them: it is another program's file, or a result of a shard from before its results "
    "carried checksums, which this build does not read, since damage in it cannot be told from "
    "data. Run the case again: the case file is the file's dataset /case (h5dump -d /case FILE, "
    "Debian package hdf5-tools, prints it)";

bool printable(std::string_view text) {
  return std::all_of(text.begin(), text.end(),
                     [](char ch) { return static_cast<unsigned char>(ch) >= 0x20 && ch != 0x7f; });
}

}  // namespace

std::size_t DiagnosticsTable::column(std::string_view name) const {
  for (std::size_t k = 0; k < columns.size(); ++k)
    if (columns[k] == name) return k;
  throw std::out_of_range("diagnostics table has no column " + std::string(name));
}

bool ResultFile::is_result_file(const std::filesystem::path& path) noexcept {
  try {
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error)) return false;
    hdf5::ErrorSilencer silence;
    if (H5Fis_hdf5(path.c_str()) <= 0) {
      H5Eclear2(H5E_DEFAULT);
      return false;
    }
    // Only a superblock as results are written (version 2 or 3, its checksum, the root's
    // version 2 header) is read further: the root's attributes of anything else are unchecked.
    if (const hdf5::SuperblockCheck check = hdf5::check_superblock(path);
        !check.hdf5 || check.version < 2 || !check.problem.empty())
      return false;
    const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (id < 0) {
      H5Eclear2(H5E_DEFAULT);
      return false;
    }
    hdf5::Handle file(id, H5Fclose);
    return hdf5::has_attribute(id, fmt::kFormatAttribute) &&
           hdf5::read_string_attribute(id, fmt::kFormatAttribute) == fmt::kFormatName;
  } catch (...) {
    return false;
  }
}

ResultFile::ResultFile(const std::filesystem::path& path) : path_(path) {
  const std::string where_text = path.string();
  if (!std::filesystem::exists(path))
    throw std::runtime_error("result file " + where_text + " not found");
  std::error_code size_error;
  file_size_ = std::filesystem::file_size(path, size_error);
  if (size_error)
    throw std::runtime_error("cannot read the size of " + where_text + ": " + size_error.message());
  hdf5::ErrorSilencer silence;
  if (H5Fis_hdf5(path.c_str()) <= 0) {
    H5Eclear2(H5E_DEFAULT);
    throw std::runtime_error(where_text + " is not an HDF5 file");
  }
  const Where root_where = where("/");
  // Results since the 1.8 file format have a version 2 superblock (version 3 while HDF5 holds
  // them open for writing): checked before HDF5 reads it, since HDF5 1.10 takes the version from
  // the file and reads a damaged one (2 to 0) in the older format, without checksums
  // (io/hdf5_superblock.hpp). Results written before, in that older format (version 0), are
  // refused: nothing in them can tell damage from data, and HDF5 1.10 segfaults on some damages
  // of it (a string type damaged into a variable-length one, read as a global heap reference)
  // instead of refusing them. (h5repack --latest is no way out: HDF5 1.10's copies keep their
  // version 1 object headers, which have no checksums either.)
  if (const hdf5::SuperblockCheck check = hdf5::check_superblock(path); check.hdf5) {
    if (check.version == 0 || check.version == 1) {
      if (!check.older_format_problem.empty())
        throw ResultFileError(where_text, "superblock", check.older_format_problem);
      throw ResultFileError(where_text, "superblock", kOlderFormatAdvice);
    }
    if (!check.problem.empty()) throw ResultFileError(where_text, "superblock", check.problem);
  }
  file_ = guarded(root_where, [&] {
    // Closing the file closes whatever HDF5 still holds open in it: after a failed metadata
    // checksum HDF5 1.10 can keep an object of the file open internally.
    hdf5::Handle access = hdf5::checked(H5Pcreate(H5P_FILE_ACCESS), H5Pclose,
                                        "HDF5: cannot create file access properties");
    hdf5::check(H5Pset_fclose_degree(access.get(), H5F_CLOSE_STRONG),
                "HDF5: cannot set the close degree");
    return hdf5::checked(H5Fopen(path.c_str(), H5F_ACC_RDONLY, access.get()), H5Fclose,
                         "cannot open the file (damaged or truncated)");
  });
  const hid_t root = file_.get();
  const auto attribute = [&](auto read, const char* name) {
    return guarded(Where{where_text, std::string("attribute ") + name},
                   [&] { return read(root, name); });
  };
  const auto read_int = [](hid_t o, const char* n) { return hdf5::read_int_attribute(o, n); };
  const auto read_double = [](hid_t o, const char* n) { return hdf5::read_double_attribute(o, n); };
  const auto read_string = [](hid_t o, const char* n) { return hdf5::read_string_attribute(o, n); };
  const auto read_strings = [](hid_t o, const char* n) {
    return hdf5::read_strings_attribute(o, n);
  };
  const auto has = [&](const char* name) {
    return guarded(root_where, [&] { return hdf5::has_attribute(root, name); });
  };

  if (!has(fmt::kFormatAttribute) ||
      attribute(read_string, fmt::kFormatAttribute) != fmt::kFormatName)
    throw std::runtime_error(where_text + " is not a " + std::string(fmt::kFormatName) +
                             " file (root attribute format)");
  format_version_ = static_cast<int>(attribute(read_int, fmt::kVersionAttribute));
  if (format_version_ < 1 || format_version_ > fmt::kFormatVersion)
    throw std::runtime_error(where_text + " has format version " + std::to_string(format_version_) +
                             "; this build reads versions 1 to " +
                             std::to_string(fmt::kFormatVersion));
  dimension_ = static_cast<int>(attribute(read_int, fmt::kDimensionAttribute));
  if (dimension_ < 1 || dimension_ > 3)
    throw ResultFileError(where_text, "attribute dimension",
                          std::to_string(dimension_) + ", not 1, 2 or 3");
  title_ = attribute(read_string, fmt::kTitleAttribute);
  created_ = attribute(read_string, fmt::kCreatedAttribute);
  completed_ = attribute(read_int, fmt::kCompletedAttribute) != 0;
  if (has(fmt::kIntervalAttribute)) {
    output_interval_ = attribute(read_double, fmt::kIntervalAttribute);
    if (!(std::isfinite(output_interval_) && output_interval_ >= 0.0))
      throw ResultFileError(
          where_text, "attribute output_interval",
          "value " + result_checks::number_text(output_interval_) + ", not finite and >= 0");
  }
  if (has(fmt::kBodyNamesAttribute))
    body_names_ = attribute(read_strings, fmt::kBodyNamesAttribute);
  if (has(fmt::kMaterialNamesAttribute))
    material_names_ = attribute(read_strings, fmt::kMaterialNamesAttribute);
  if (has(fmt::kFePartNamesAttribute))
    fe_part_names_ = attribute(read_strings, fmt::kFePartNamesAttribute);
  if (has(fmt::kShardVersionAttribute))
    provenance_.version = attribute(read_string, fmt::kShardVersionAttribute);
  if (has(fmt::kShardCommitAttribute))
    provenance_.commit = attribute(read_string, fmt::kShardCommitAttribute);
  if (has(fmt::kCommandLineAttribute))
    provenance_.command_line = attribute(read_string, fmt::kCommandLineAttribute);
  if (has(fmt::kThreadsAttribute))
    provenance_.threads = static_cast<int>(attribute(read_int, fmt::kThreadsAttribute));
  if (has(fmt::kRestartsAttribute))
    provenance_.restarts = attribute(read_strings, fmt::kRestartsAttribute);
  if (has(fmt::kFinishedAttribute)) finished_ = attribute(read_string, fmt::kFinishedAttribute);
  if (has(fmt::kStatusAttribute)) status_ = attribute(read_string, fmt::kStatusAttribute);

  // Output steps are /steps/000000, 000001, ...; a step counts once its field list is written
  // (the writer sets it last), so a step cut short by a crash is left out.
  const bool has_steps = exists(fmt::kStepsGroup);
  for (std::size_t k = 0; has_steps; ++k) {
    const std::string group_path = fmt::step_group_path(k);
    const Where step_where = where(group_path);
    if (!exists(group_path)) break;
    hdf5::Handle group = guarded(step_where, [&] { return open_group(group_path); });
    const hid_t g = group.get();
    if (!guarded(step_where, [&] { return hdf5::has_attribute(g, fmt::kFieldsAttribute); })) break;
    const auto step_attribute = [&](auto read, const char* name) {
      return guarded(Where{where_text, group_path + ": attribute " + name},
                     [&] { return read(g, name); });
    };
    const double time = step_attribute(read_double, fmt::kTimeAttribute);
    const std::int64_t solver_step = step_attribute(read_int, fmt::kStepAttribute);
    const std::int64_t n = step_attribute(read_int, fmt::kParticleCountAttribute);
    using result_checks::number_text;
    if (!std::isfinite(time))
      step_where.refuse("attribute time is " + number_text(time) + ": times must be finite");
    if (!times_.empty() && time < times_.back())
      step_where.refuse("time " + number_text(time) + " s is before the previous step's " +
                        number_text(times_.back()) + " s");
    if (solver_step < 0 || (!solver_steps_.empty() && solver_step < solver_steps_.back()))
      step_where.refuse("attribute step is " + std::to_string(solver_step) +
                        ": solver steps are >= 0 and never decrease");
    // Every particle stores at least its 8-byte mass: a larger count is damage.
    if (n < 0 || static_cast<std::uintmax_t>(n) > file_size_ / 8)
      step_where.refuse("attribute particle_count is " + std::to_string(n) +
                        ", impossible in a file of " + std::to_string(file_size_) + " bytes");
    times_.push_back(time);
    solver_steps_.push_back(static_cast<long>(solver_step));
    particle_counts_.push_back(static_cast<std::size_t>(n));
  }
}

std::string ResultFile::case_text() const {
  hdf5::ErrorSilencer silence;
  if (!exists(fmt::kCaseDataset)) return {};
  const Where w = where(fmt::kCaseDataset);
  hdf5::Handle dataset = guarded(w, [&] { return open_dataset(fmt::kCaseDataset); });
  check_storage(w, dataset.get(), file_size_);
  return read_checksummed(
      w, dataset.get(), [&] { return hdf5::read_string_dataset(file_.get(), fmt::kCaseDataset); });
}

std::vector<ResultFePart> ResultFile::fe_parts() const {
  hdf5::ErrorSilencer silence;
  std::vector<ResultFePart> parts;
  for (const std::string& name : fe_part_names_) {
    const std::string mesh = std::string(fmt::kFePartsGroup) + "/" + name;
    ResultFePart part{name, 0, 0};
    for (const auto& [dataset, count] :
         {std::pair{std::string(fmt::kReferencePositionName), &part.nodes},
          std::pair{std::string(fmt::kHexahedraName), &part.elements}}) {
      const std::string path = mesh + "/" + dataset;
      const Where w = where(path);
      if (!exists(path)) w.refuse("FE part " + name + " is named but has no " + dataset);
      hdf5::Handle d = guarded(w, [&] { return open_dataset(path); });
      const std::vector<std::size_t> shape = shape_of(w, d.get());
      if (shape.size() != 2) w.refuse("not a table");
      *count = shape[0];
    }
    parts.push_back(part);
  }
  return parts;
}

void ResultFile::check_fe_part(std::string_view part) const {
  if (std::find(fe_part_names_.begin(), fe_part_names_.end(), part) == fe_part_names_.end())
    throw std::out_of_range(path_.string() + " has no FE part " + std::string(part));
}

std::size_t ResultFile::fe_count(std::string_view part, FeCentre centre) const {
  const std::string path =
      std::string(fmt::kFePartsGroup) + "/" + std::string(part) + "/" +
      (centre == FeCentre::nodes ? fmt::kReferencePositionName : fmt::kHexahedraName);
  const Where w = where(path);
  if (!exists(path))
    w.refuse("FE part " + std::string(part) + " is named but has no " +
             (centre == FeCentre::nodes ? fmt::kReferencePositionName : fmt::kHexahedraName));
  hdf5::Handle d = guarded(w, [&] { return open_dataset(path); });
  const std::vector<std::size_t> shape = shape_of(w, d.get());
  if (shape.size() != 2) w.refuse("shape " + result_checks::shape_text(shape) + ", not a table");
  return shape[0];
}

std::string ResultFile::fe_group_path(std::size_t step, std::string_view part,
                                      FeCentre centre) const {
  return fmt::step_group_path(step) + "/" + fmt::kStepFeGroup + "/" + std::string(part) + "/" +
         (centre == FeCentre::nodes ? fmt::kFeNodesGroup : fmt::kFeElementsGroup);
}

ResultFeMesh ResultFile::read_fe_mesh(std::string_view part) const {
  check_fe_part(part);
  hdf5::ErrorSilencer silence;
  ResultFeMesh mesh;
  mesh.nodes = fe_count(part, FeCentre::nodes);
  mesh.elements = fe_count(part, FeCentre::elements);
  const std::string group = std::string(fmt::kFePartsGroup) + "/" + std::string(part) + "/";

  const std::string x_path = group + fmt::kReferencePositionName;
  const Where xw = where(x_path);
  hdf5::Handle x = guarded(xw, [&] { return open_dataset(x_path); });
  const H5T_class_t x_class = guarded(xw, [&] { return hdf5::type_class(x.get()); });
  if (x_class != H5T_FLOAT)
    xw.refuse("stored as " + class_name(x_class) + ", not as floating point positions");
  result_checks::check_shape(xw, shape_of(xw, x.get()), std::vector<std::size_t>{mesh.nodes, 3},
                             "the reference positions");
  check_storage(xw, x.get(), file_size_);
  mesh.reference_positions =
      read_checksummed(xw, x.get(), [&] { return hdf5::read_doubles(x.get()); });
  for (std::size_t i = 0; i < mesh.reference_positions.size(); ++i)
    if (!std::isfinite(mesh.reference_positions[i]))
      xw.refuse("value " + result_checks::number_text(mesh.reference_positions[i]) +
                " at node index " + std::to_string(i / 3) + ": reference positions must be finite");

  const std::string c_path = group + fmt::kHexahedraName;
  const Where cw = where(c_path);
  hdf5::Handle c = guarded(cw, [&] { return open_dataset(c_path); });
  const H5T_class_t c_class = guarded(cw, [&] { return hdf5::type_class(c.get()); });
  if (c_class != H5T_INTEGER)
    cw.refuse("stored as " + class_name(c_class) + ", not as node indices");
  result_checks::check_shape(cw, shape_of(cw, c.get()), std::vector<std::size_t>{mesh.elements, 8},
                             "the hexahedra");
  check_storage(cw, c.get(), file_size_);
  mesh.hexahedra = read_checksummed(cw, c.get(), [&] { return hdf5::read_int64s(c.get()); });
  for (std::size_t k = 0; k < mesh.hexahedra.size(); ++k)
    if (mesh.hexahedra[k] < 0 || static_cast<std::uint64_t>(mesh.hexahedra[k]) >= mesh.nodes)
      cw.refuse("node index " + std::to_string(mesh.hexahedra[k]) + " of hexahedron " +
                std::to_string(k / 8) + " is not in [0, " + std::to_string(mesh.nodes) +
                "): the part has " + std::to_string(mesh.nodes) + " nodes");
  return mesh;
}

std::vector<ResultField> ResultFile::fe_fields(std::size_t step, std::string_view part,
                                               FeCentre centre) const {
  check_step(step);
  check_fe_part(part);
  hdf5::ErrorSilencer silence;
  const std::string group_path = fe_group_path(step, part, centre);
  const Where group_where = where(group_path);
  if (!exists(group_path))
    group_where.refuse("FE part " + std::string(part) + " has no " +
                       (centre == FeCentre::nodes ? fmt::kFeNodesGroup : fmt::kFeElementsGroup) +
                       " at this step");
  const std::size_t n = fe_count(part, centre);
  return listed_fields(group_path, n,
                       "FE part " + std::string(part) + " has " + std::to_string(n) +
                           (centre == FeCentre::nodes ? " nodes" : " elements"),
                       "group");
}

FieldData ResultFile::read_fe_field(std::size_t step, std::string_view part, FeCentre centre,
                                    std::string_view name) const {
  const std::vector<ResultField> listed = fe_fields(step, part, centre);
  const auto field = std::find_if(listed.begin(), listed.end(),
                                  [&](const ResultField& f) { return f.name == name; });
  const std::string group_path = fe_group_path(step, part, centre);
  if (field == listed.end())
    throw std::out_of_range(path_.string() + ": " + group_path + " lists no field " +
                            std::string(name));
  hdf5::ErrorSilencer silence;
  const std::string object = group_path + "/" + std::string(name);
  const Where w = where(object);
  hdf5::Handle dataset = guarded(w, [&] { return open_dataset(object); });
  FieldData data;
  data.shape = shape_of(w, dataset.get());  // checked by fe_fields
  check_storage(w, dataset.get(), file_size_);
  data.values =
      read_checksummed(w, dataset.get(), [&] { return hdf5::read_doubles(dataset.get()); });
  if (result_checks::value_rule(name) == result_checks::ValueRule::finite_positive)
    for (std::size_t i = 0; i < data.values.size(); ++i)
      if (!(std::isfinite(data.values[i]) && data.values[i] > 0.0))
        w.refuse("value " + result_checks::number_text(data.values[i]) + " at " +
                 (centre == FeCentre::nodes ? "node" : "element") + " index " + std::to_string(i) +
                 ": masses must be finite and positive");
  return data;
}

bool ResultFile::exists(const std::string& object) const {
  hdf5::ErrorSilencer silence;
  check_object_headers(object);
  return guarded(where(object), [&] { return hdf5::link_exists(file_.get(), object); });
}

void ResultFile::check_object_headers(const std::string& object) const {
  hdf5::ErrorSilencer silence;
  const std::string problem = hdf5::object_headers_problem(file_.get(), path_, object);
  if (!problem.empty()) where(object).refuse(problem);
}

hdf5::Handle ResultFile::open_dataset(const std::string& object) const {
  check_object_headers(object);
  return hdf5::open_dataset(file_.get(), object);
}

hdf5::Handle ResultFile::open_group(const std::string& object) const {
  check_object_headers(object);
  return hdf5::open_group(file_.get(), object);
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
  return listed_fields(fmt::step_group_path(step), particle_counts_[step], std::nullopt, "step");
}

std::vector<ResultField> ResultFile::listed_fields(const std::string& group_path, std::size_t count,
                                                   const std::optional<std::string>& counted,
                                                   const std::string& container) const {
  hdf5::ErrorSilencer silence;
  const Where group_where = where(group_path);
  hdf5::Handle group = guarded(group_where, [&] { return open_group(group_path); });
  const std::vector<std::string> names = guarded(group_where, [&] {
    return hdf5::read_strings_attribute(group.get(), fmt::kFieldsAttribute);
  });
  std::set<std::string> seen;
  std::vector<ResultField> out;
  for (const auto& name : names) {
    if (name.empty() || !printable(name) || name.find('/') != std::string::npos)
      group_where.refuse("attribute fields lists a name that is not a dataset name");
    if (!seen.insert(name).second) group_where.refuse("attribute fields lists " + name + " twice");
    const Where w = where(group_path + "/" + name);
    if (!guarded(w, [&] { return hdf5::link_exists(group.get(), name); }))
      w.refuse("listed in the " + container + "'s fields, but the " + container +
               " has no such dataset");
    hdf5::Handle dataset = guarded(w, [&] { return open_dataset(group_path + "/" + name); });
    const hid_t d = dataset.get();
    ResultField field;
    field.name = name;
    guarded(w, [&] {
      field.unit = hdf5::read_string_attribute(d, fmt::kUnitAttribute);
      field.symbol = hdf5::read_string_attribute(d, fmt::kSymbolAttribute);
      field.description = hdf5::read_string_attribute(d, fmt::kDescriptionAttribute);
      return 0;
    });
    const std::string rank_text =
        guarded(w, [&] { return hdf5::read_string_attribute(d, fmt::kRankAttribute); });
    const auto rank = fmt::rank_from_name(rank_text);
    if (!rank) w.refuse("attribute rank is '" + rank_text + "', not scalar, vector or tensor");
    field.rank = *rank;
    const H5T_class_t type_class = guarded(w, [&] { return hdf5::type_class(d); });
    if (type_class != H5T_FLOAT && type_class != H5T_INTEGER)
      w.refuse("stored as " + class_name(type_class) + ", a field is stored as numbers");
    field.integer = type_class == H5T_INTEGER;
    if (result_checks::integer_field(name) && !field.integer)
      w.refuse("stored as " + class_name(type_class) + "; " + name + " is an integer field");
    const auto expected = result_checks::field_shape(field.rank, dimension_, count);
    const std::vector<std::size_t> shape = shape_of(w, d);
    if (!counted)  // a step's particle fields, in the particles' words
      result_checks::check_shape(
          w, shape, expected,
          "a " + rank_text + " field of a " + std::to_string(dimension_) + "D result");
    else if (shape != expected)
      w.refuse("shape " + result_checks::shape_text(shape) + ", a " + rank_text + " field has " +
               result_checks::shape_text(expected) + ": " + *counted);
    out.push_back(std::move(field));
  }
  return out;
}

bool ResultFile::has_dataset(std::size_t step, std::string_view name) const {
  check_step(step);
  hdf5::ErrorSilencer silence;
  return exists(fmt::step_group_path(step) + "/" + std::string(name));
}

std::size_t ResultFile::fragment_rows(std::size_t step) const {
  const std::string name = fmt::step_group_path(step) + "/" + fmt::kFragmentsName;
  if (!exists(name)) return 0;
  const Where w = where(name);
  hdf5::Handle dataset = guarded(w, [&] { return open_dataset(name); });
  const auto shape = shape_of(w, dataset.get());
  return shape.empty() ? 0 : shape[0];
}

FieldData ResultFile::read_field(std::size_t step, std::string_view name) const {
  if (!has_dataset(step, name))
    throw std::out_of_range(path_.string() + ": output step " + std::to_string(step) +
                            " has no dataset " + std::string(name));
  hdf5::ErrorSilencer silence;
  const std::string object = fmt::step_group_path(step) + "/" + std::string(name);
  const Where w = where(object);
  hdf5::Handle dataset = guarded(w, [&] { return open_dataset(object); });
  const hid_t d = dataset.get();
  const std::size_t n = particle_counts_[step];
  const H5T_class_t type_class = guarded(w, [&] { return hdf5::type_class(d); });
  if (type_class != H5T_FLOAT && type_class != H5T_INTEGER)
    w.refuse("stored as " + class_name(type_class) + ", not as numbers");
  if (result_checks::integer_field(name) && type_class != H5T_INTEGER)
    w.refuse("stored as " + class_name(type_class) + "; " + std::string(name) +
             " is an integer field");

  // The shape: a field's from its rank; a padded copy NAME3 (n, 3); the connectivity (n); the
  // step's tables (fragments, broken bonds) two-dimensional.
  const std::vector<std::size_t> shape = shape_of(w, d);
  const bool table = name == fmt::kFragmentsName || name == fmt::kBrokenBondsName;
  if (table) {
    if (shape.size() != 2) w.refuse("shape " + result_checks::shape_text(shape) + ", not a table");
  } else if (guarded(w, [&] { return hdf5::has_attribute(d, fmt::kRankAttribute); })) {
    const std::string rank_text =
        guarded(w, [&] { return hdf5::read_string_attribute(d, fmt::kRankAttribute); });
    const auto rank = fmt::rank_from_name(rank_text);
    if (!rank) w.refuse("attribute rank is '" + rank_text + "', not scalar, vector or tensor");
    // A 3D padded copy is a hard link to the field itself: (n, 3) either way.
    result_checks::check_shape(
        w, shape, result_checks::field_shape(*rank, dimension_, n),
        "a " + rank_text + " field of a " + std::to_string(dimension_) + "D result");
  } else if (name == fmt::kConnectivityName) {
    result_checks::check_shape(w, shape, std::vector<std::size_t>{n}, "the connectivity");
  } else if (name.size() > 1 && name.back() == '3') {
    result_checks::check_shape(w, shape, std::vector<std::size_t>{n, 3},
                               "a vector padded to three components");
  } else if (shape.empty() || shape[0] != n) {
    w.refuse("shape " + result_checks::shape_text(shape) + ", the step has " + std::to_string(n) +
             " particles");
  }

  FieldData data;
  data.shape = shape;
  check_storage(w, d, file_size_);
  data.values = read_checksummed(w, d, [&] { return hdf5::read_doubles(d); });

  using result_checks::ValueRule;
  const ValueRule rule = result_checks::value_rule(name);
  if (rule == ValueRule::finite_positive) {
    result_checks::check_values(w, data.values, rule, 0, "masses");
  } else if (rule == ValueRule::particle_id) {
    result_checks::check_values(w, data.values, rule, 0, "an id");
  } else if (rule == ValueRule::index) {
    std::size_t count = 0;
    std::string what;
    if (name == "body") {
      count = body_names_.size();
      what = count > 0 ? "a body index (the file names " + std::to_string(count) + " bodies)"
                       : "a body index";
    } else if (name == "material") {
      count = material_names_.size();
      what = count > 0 ? "a material index (the file names " + std::to_string(count) + " materials)"
                       : "a material index";
    } else {
      count = fragment_rows(step);
      what = "a fragment index (the step's fragment table has " + std::to_string(count) + " rows)";
    }
    result_checks::check_values(w, data.values, rule, count, what);
  }
  // A padded copy (1D, 2D: its own dataset without a rank) holds zeros past the dimension.
  if (!table && shape.size() == 2 && shape[1] == 3 && name.size() > 1 && name.back() == '3' &&
      dimension_ < 3)
    result_checks::check_unused_components(w, data.values, 3, 0, 1, dimension_);
  if (name == fmt::kConnectivityName)
    for (std::size_t i = 0; i < data.values.size(); ++i)
      if (data.values[i] != static_cast<double>(i))
        w.refuse("value " + result_checks::number_text(data.values[i]) + " at index " +
                 std::to_string(i) + ": the connectivity is 0, 1, ..., n - 1");
  return data;
}

DiagnosticsTable ResultFile::read_table(const std::string& name) const {
  const Where w = where(name);
  DiagnosticsTable table;
  hdf5::Handle dataset = guarded(w, [&] { return open_dataset(name); });
  const hid_t d = dataset.get();
  guarded(w, [&] {
    table.columns = hdf5::read_strings_attribute(d, fmt::kColumnsAttribute);
    table.units = hdf5::read_strings_attribute(d, fmt::kUnitsAttribute);
    return 0;
  });
  const H5T_class_t type_class = guarded(w, [&] { return hdf5::type_class(d); });
  if (type_class != H5T_FLOAT) w.refuse("stored as " + class_name(type_class) + ", not as floats");
  const auto shape = shape_of(w, d);
  if (shape.size() != 2 || shape[1] != table.columns.size())
    w.refuse("shape " + result_checks::shape_text(shape) + ", but the attribute columns names " +
             std::to_string(table.columns.size()) + " columns");
  table.rows = shape[0];
  check_storage(w, d, file_size_);
  table.values = read_checksummed(w, d, [&] { return hdf5::read_doubles(d); });
  result_checks::check_table_columns(w, table, {});
  return table;
}

DiagnosticsTable ResultFile::read_interface_forces() const {
  hdf5::ErrorSilencer silence;
  if (!exists(fmt::kInterfaceForcesDataset)) return {};
  DiagnosticsTable table = read_table(fmt::kInterfaceForcesDataset);
  const Where w = where(fmt::kInterfaceForcesDataset);
  if (table.columns.size() % 3 != 0)
    w.refuse(std::to_string(table.columns.size()) + " columns, not three (x, y, z) per interface");
  result_checks::check_unused_components(w, table.values, table.columns.size(), 0,
                                         table.columns.size() / 3, dimension_, table.columns);
  return table;
}

DiagnosticsTable ResultFile::read_fragments(std::size_t step) const {
  check_step(step);
  hdf5::ErrorSilencer silence;
  const std::string name = fmt::step_group_path(step) + "/" + fmt::kFragmentsName;
  if (!exists(name)) return {};
  DiagnosticsTable table = read_table(name);
  result_checks::check_fragment_table(where(name), table, particle_counts_[step],
                                      body_names_.size(), dimension_);
  return table;
}

std::vector<std::int64_t> ResultFile::read_broken_bonds(std::size_t step) const {
  check_step(step);
  hdf5::ErrorSilencer silence;
  const std::string name = fmt::step_group_path(step) + "/" + fmt::kBrokenBondsName;
  if (!exists(name)) return {};
  const Where w = where(name);
  hdf5::Handle dataset = guarded(w, [&] { return open_dataset(name); });
  const hid_t d = dataset.get();
  const auto shape = shape_of(w, d);
  if (shape.size() != 2 || shape[1] != 2)
    w.refuse("shape " + result_checks::shape_text(shape) + ", not a (bonds, 2) table");
  const H5T_class_t type_class = guarded(w, [&] { return hdf5::type_class(d); });
  if (type_class != H5T_INTEGER) w.refuse("stored as " + class_name(type_class) + ", not as ids");
  check_storage(w, d, file_size_);
  std::vector<std::int64_t> pairs = read_checksummed(w, d, [&] { return hdf5::read_int64s(d); });
  if (!pairs.empty()) {
    if (!has_dataset(step, "id"))
      w.refuse("the step has broken bonds but no field id to resolve them");
    result_checks::check_broken_bonds(w, pairs, read_field(step, "id").values);
  }
  return pairs;
}

DiagnosticsTable ResultFile::read_diagnostics() const {
  hdf5::ErrorSilencer silence;
  const Where w = where(fmt::kDiagnosticsDataset);
  if (!exists(fmt::kDiagnosticsDataset)) w.refuse("missing: every result has a diagnostics table");
  DiagnosticsTable table = read_table(fmt::kDiagnosticsDataset);
  result_checks::check_diagnostics(w, table, dimension_);

  if (exists(fmt::kTimeStepLimitDataset)) {
    const Where lw = where(fmt::kTimeStepLimitDataset);
    hdf5::Handle limits = guarded(lw, [&] { return open_dataset(fmt::kTimeStepLimitDataset); });
    const hid_t l = limits.get();
    const H5T_class_t type_class = guarded(lw, [&] { return hdf5::type_class(l); });
    if (type_class != H5T_COMPOUND)
      lw.refuse("stored as " + class_name(type_class) + ", not as (reason, particle_id) records");
    const auto limit_shape = shape_of(lw, l);
    if (limit_shape.size() != 1)
      lw.refuse("shape " + result_checks::shape_text(limit_shape) + ", not one record per row");
    const std::size_t count = limit_shape[0];
    if (count > table.rows)
      lw.refuse(std::to_string(count) + " records, more than the " + std::to_string(table.rows) +
                " rows of " + fmt::kDiagnosticsDataset);
    check_storage(lw, l, file_size_);
    hdf5::Handle type = fmt::time_step_limit_type();
    std::vector<fmt::TimeStepLimitRecord> records(count);
    if (count > 0)
      read_checksummed(lw, l, [&] {
        hdf5::check(H5Dread(l, type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, records.data()),
                    "HDF5: cannot read the records");
        return 0;
      });
    for (std::size_t r = 0; r < records.size(); ++r) {
      const auto& record = records[r];
      std::size_t length = 0;
      while (length < fmt::kReasonLength && record.reason[length] != '\0')
        ++length;
      const std::string_view reason(record.reason, length);
      if (length == fmt::kReasonLength || !printable(reason))
        lw.refuse("record " + std::to_string(r) + ": the reason is not a terminated text");
      if (record.particle_id < -1)
        lw.refuse("record " + std::to_string(r) + ": particle id " +
                  std::to_string(record.particle_id) + " (ids are >= 0, -1 for none)");
      table.limit_reasons.emplace_back(reason);
      table.limit_particle_ids.push_back(record.particle_id);
    }
  }
  return table;
}

VerifyReport ResultFile::verify(std::size_t step) const {
  check_step(step);
  VerifyReport report;
  const std::string group_path = fmt::step_group_path(step);
  const auto count = [&](std::string_view name) {
    hdf5::ErrorSilencer silence;
    const std::string object = group_path + "/" + std::string(name);
    hdf5::Handle dataset = guarded(where(object), [&] { return open_dataset(object); });
    note(report, where(object), dataset.get());
  };
  std::set<std::string> done;
  for (const ResultField& field : fields(step)) {
    read_field(step, field.name);
    count(field.name);
    done.insert(field.name);
  }
  std::vector<std::string> links;
  {
    hdf5::ErrorSilencer silence;
    hdf5::Handle group = guarded(where(group_path), [&] { return open_group(group_path); });
    links = guarded(where(group_path), [&] { return link_names(group.get()); });
  }
  for (const std::string& name : links) {
    if (done.count(name) > 0) continue;
    if (name == fmt::kStepFeGroup) {
      verify_fe_parts(step, report);
      continue;
    }
    if (name == fmt::kFragmentsName)
      read_fragments(step);
    else if (name == fmt::kBrokenBondsName)
      read_broken_bonds(step);
    else
      read_field(step, name);
    count(name);
  }
  return report;
}

void ResultFile::verify_fe_parts(std::size_t step, VerifyReport& report) const {
  hdf5::ErrorSilencer silence;
  for (const std::string& part : fe_part_names_)
    for (const FeCentre centre : {FeCentre::nodes, FeCentre::elements}) {
      const std::string path = fe_group_path(step, part, centre);
      for (const ResultField& field : fe_fields(step, part, centre)) {
        read_fe_field(step, part, centre, field.name);
        const std::string object = path + "/" + field.name;
        const Where w = where(object);
        hdf5::Handle dataset = guarded(w, [&] { return open_dataset(object); });
        note(report, w, dataset.get());
      }
    }
}

VerifyReport ResultFile::verify() const {
  VerifyReport report;
  const auto count = [&](const char* object) {
    hdf5::ErrorSilencer silence;
    if (!exists(object)) return;
    hdf5::Handle dataset = guarded(where(object), [&] { return open_dataset(object); });
    note(report, where(object), dataset.get());
  };
  case_text();
  count(fmt::kCaseDataset);
  {
    hdf5::ErrorSilencer silence;
    if (exists(fmt::kConnectivityDataset)) {
      const Where w = where(fmt::kConnectivityDataset);
      hdf5::Handle dataset = guarded(w, [&] { return open_dataset(fmt::kConnectivityDataset); });
      const auto shape = shape_of(w, dataset.get());
      if (shape.size() != 1) w.refuse("shape " + result_checks::shape_text(shape) + ", not (n,)");
      check_storage(w, dataset.get(), file_size_);
      const auto values =
          read_checksummed(w, dataset.get(), [&] { return hdf5::read_int64s(dataset.get()); });
      for (std::size_t i = 0; i < values.size(); ++i)
        if (values[i] != static_cast<std::int64_t>(i))
          w.refuse("value " + std::to_string(values[i]) + " at index " + std::to_string(i) +
                   ": the connectivity is 0, 1, ..., n - 1");
      count(fmt::kConnectivityDataset);
    }
  }
  read_diagnostics();
  count(fmt::kDiagnosticsDataset);
  count(fmt::kTimeStepLimitDataset);
  read_interface_forces();
  count(fmt::kInterfaceForcesDataset);
  for (const std::string& part : fe_part_names_) {
    read_fe_mesh(part);
    for (const char* dataset : {fmt::kReferencePositionName, fmt::kHexahedraName})
      count((std::string(fmt::kFePartsGroup) + "/" + part + "/" + dataset).c_str());
  }
  for (std::size_t k = 0; k < step_count(); ++k) {
    const VerifyReport step = verify(k);
    report.datasets += step.datasets;
    report.checksummed += step.checksummed;
  }
  return report;
}

}  // namespace shard
