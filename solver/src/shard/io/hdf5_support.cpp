#include "shard/io/hdf5_support.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace shard::hdf5 {

namespace {

/// Collects the most specific description on the HDF5 error stack (walked upward, the first
/// entry is where the error was detected) and the API function that reported it.
struct ErrorReport {
  std::string detail;
  std::string api;
};

herr_t collect_error(unsigned n, const H5E_error2_t* error, void* data) {
  auto* report = static_cast<ErrorReport*>(data);
  const std::string description = error->desc != nullptr ? error->desc : "";
  if (n == 0) report->detail = description;
  report->api = description;
  return 0;
}

Handle variable_string_type() {
  Handle type = checked(H5Tcopy(H5T_C_S1), H5Tclose, "HDF5: cannot copy the string type");
  check(H5Tset_size(type.get(), H5T_VARIABLE), "HDF5: cannot make a variable-length string");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "HDF5: cannot set UTF-8");
  return type;
}

/// A fixed-length, NUL-padded string type of `size` bytes (at least 1: HDF5 has no empty
/// fixed-length string). The bytes are UTF-8, but the type keeps HDF5's default character set
/// tag (ASCII): HDF5 converts no fixed-length string between ASCII and UTF-8, and readers that
/// read strings as H5T_C_S1, this project's before checksums among them, would refuse a UTF-8
/// tag.
Handle fixed_string_type(std::size_t size) {
  Handle type = checked(H5Tcopy(H5T_C_S1), H5Tclose, "HDF5: cannot copy the string type");
  check(H5Tset_size(type.get(), std::max<std::size_t>(size, 1)),
        "HDF5: cannot size a fixed-length string");
  check(H5Tset_strpad(type.get(), H5T_STR_NULLPAD), "HDF5: cannot pad a string");
  return type;
}

/// The values laid out for a fixed-length string type as long as the longest one.
std::vector<char> fixed_string_buffer(std::span<const std::string> values, std::size_t& size) {
  size = 1;
  for (const auto& v : values)
    size = std::max(size, v.size());
  std::vector<char> buffer(size * values.size(), '\0');
  for (std::size_t k = 0; k < values.size(); ++k)
    std::copy(values[k].begin(), values[k].end(), buffer.begin() + k * size);
  return buffer;
}

void delete_attribute_if_present(hid_t object, const std::string& name) {
  if (has_attribute(object, name))
    check(H5Adelete(object, name.c_str()), "HDF5: cannot replace attribute " + name);
}

void write_scalar_attribute(hid_t object, const std::string& name, hid_t memory_type,
                            hid_t file_type, const void* value) {
  delete_attribute_if_present(object, name);
  Handle space = checked(H5Screate(H5S_SCALAR), H5Sclose, "HDF5: cannot create a dataspace");
  Handle attribute =
      checked(H5Acreate2(object, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
              H5Aclose, "HDF5: cannot create attribute " + name);
  check(H5Awrite(attribute.get(), memory_type, value), "HDF5: cannot write attribute " + name);
}

Handle open_attribute(hid_t object, const std::string& name) {
  return checked(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose,
                 "HDF5: cannot open attribute " + name);
}

/// The size of the file that holds `object`, in bytes (0 when HDF5 cannot say).
hsize_t containing_file_size(hid_t object) {
  const hid_t file = H5Iget_file_id(object);
  if (file < 0) return 0;
  hsize_t size = 0;
  if (H5Fget_filesize(file, &size) < 0) size = 0;
  H5Fclose(file);
  return size;
}

/// Reads the strings of an attribute or dataset of `object` (`read` reads with a given memory
/// type), stored as variable-length or fixed-length strings (`accepted` says which may be read).
/// A fixed-length string's stored bytes lie in the file: a damaged type or shape that claims more
/// is refused before the buffer is allocated.
template <class Read>
std::vector<std::string> read_strings(hid_t object, hid_t file_type, hid_t space, Read read,
                                      const std::string& what,
                                      StringsAccepted accepted = StringsAccepted::any) {
  if (H5Tget_class(file_type) != H5T_STRING) fail(what + " is not a string");
  const hssize_t count = H5Sget_simple_extent_npoints(space);
  if (count < 0) fail("HDF5: cannot size " + what);
  const htri_t variable = H5Tis_variable_str(file_type);
  if (variable < 0) fail("HDF5: cannot inspect the string type of " + what);
  if (variable > 0 && accepted == StringsAccepted::fixed_only)
    fail(what + " is a variable-length string, which this format does not store (damaged)");
  if (variable == 0) {
    const hsize_t file_size = containing_file_size(object);
    const std::size_t size = H5Tget_size(file_type);
    if (size == 0) fail("HDF5: cannot size the string type of " + what);
    if (file_size > 0 && (size > file_size || static_cast<hsize_t>(count) > file_size / size))
      fail(what + " claims " + std::to_string(count) + " strings of " + std::to_string(size) +
           " bytes, more than the file's " + std::to_string(file_size) + " bytes hold");
  }
  std::vector<std::string> values;
  values.reserve(static_cast<std::size_t>(count));
  // The memory type takes the stored character set: HDF5 converts no string between ASCII and
  // UTF-8.
  const H5T_cset_t cset = H5Tget_cset(file_type);
  if (cset < 0) fail("HDF5: cannot inspect the character set of " + what);
  if (variable > 0) {
    Handle memory_type = variable_string_type();
    check(H5Tset_cset(memory_type.get(), cset), "HDF5: cannot set a character set");
    std::vector<char*> pointers(static_cast<std::size_t>(count), nullptr);
    if (count > 0) {
      check(read(memory_type.get(), pointers.data()), "HDF5: cannot read " + what);
      for (char* p : pointers)
        values.emplace_back(p != nullptr ? p : "");
      H5Dvlen_reclaim(memory_type.get(), space, H5P_DEFAULT, pointers.data());
    }
  } else {
    const std::size_t size = H5Tget_size(file_type);
    Handle memory_type = checked(H5Tcopy(H5T_C_S1), H5Tclose, "HDF5: cannot copy a string type");
    check(H5Tset_size(memory_type.get(), size), "HDF5: cannot size a string type");
    check(H5Tset_strpad(memory_type.get(), H5T_STR_NULLPAD), "HDF5: cannot pad a string type");
    check(H5Tset_cset(memory_type.get(), cset), "HDF5: cannot set a character set");
    std::vector<char> buffer(size * static_cast<std::size_t>(count));
    if (count > 0) check(read(memory_type.get(), buffer.data()), "HDF5: cannot read " + what);
    for (hssize_t k = 0; k < count; ++k) {
      const char* begin = buffer.data() + static_cast<std::size_t>(k) * size;
      std::size_t length = 0;
      while (length < size && begin[length] != '\0')
        ++length;
      values.emplace_back(begin, length);
    }
  }
  return values;
}

std::vector<std::string> read_attribute_strings(hid_t object, const std::string& name,
                                                StringsAccepted accepted = StringsAccepted::any) {
  Handle attribute = open_attribute(object, name);
  Handle type = checked(H5Aget_type(attribute.get()), H5Tclose, "HDF5: type of " + name);
  Handle space = checked(H5Aget_space(attribute.get()), H5Sclose, "HDF5: space of " + name);
  return read_strings(
      object, type.get(), space.get(),
      [&](hid_t memory_type, void* buffer) {
        return H5Aread(attribute.get(), memory_type, buffer);
      },
      "attribute " + name, accepted);
}

/// Every value of a dataset converted (by HDF5, on read) to memory type `type`, in C order.
template <class T>
std::vector<T> read_all(hid_t dataset, hid_t type, const char* what) {
  hsize_t count = 1;
  for (hsize_t d : dataset_shape(dataset))
    count *= d;
  std::vector<T> values(count);
  if (count > 0)
    check(H5Dread(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
          std::string("HDF5: cannot read a dataset as ") + what);
  return values;
}

}  // namespace

Handle& Handle::operator=(Handle&& other) noexcept {
  if (this != &other) {
    reset();
    id_ = other.id_;
    close_ = other.close_;
    other.id_ = -1;
  }
  return *this;
}

void Handle::close() {
  if (id_ < 0) return;
  const hid_t id = id_;
  id_ = -1;
  check(close_(id), "HDF5: cannot close an object");
}

void Handle::reset() noexcept {
  if (id_ >= 0 && close_ != nullptr) close_(id_);
  id_ = -1;
}

ErrorSilencer::ErrorSilencer() {
  H5Eget_auto2(H5E_DEFAULT, &function_, &data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

ErrorSilencer::~ErrorSilencer() {
  H5Eset_auto2(H5E_DEFAULT, function_, data_);
}

void turn_off_error_printing() {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

void fail(const std::string& what) {
  ErrorReport report;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, collect_error, &report);
  H5Eclear2(H5E_DEFAULT);
  std::string message = what;
  if (!report.api.empty() && report.api != report.detail) message += ": " + report.api;
  if (!report.detail.empty()) message += ": " + report.detail;
  throw std::runtime_error(message);
}

void check(herr_t status, const std::string& what) {
  if (status < 0) fail(what);
}

Handle checked(hid_t id, Handle::Closer close, const std::string& what) {
  if (id < 0) fail(what);
  return Handle(id, close);
}

Handle open_group(hid_t location, const std::string& name) {
  return checked(H5Gopen2(location, name.c_str(), H5P_DEFAULT), H5Gclose,
                 "HDF5: cannot open group " + name);
}

Handle open_dataset(hid_t location, const std::string& name) {
  return checked(H5Dopen2(location, name.c_str(), H5P_DEFAULT), H5Dclose,
                 "HDF5: cannot open dataset " + name);
}

bool link_exists(hid_t location, const std::string& name) {
  const htri_t exists = H5Lexists(location, name.c_str(), H5P_DEFAULT);
  if (exists < 0) fail("HDF5: cannot look up " + name);
  return exists > 0;
}

std::vector<hsize_t> chunk_shape(std::span<const hsize_t> dims, std::size_t value_bytes) {
  std::vector<hsize_t> chunk(dims.begin(), dims.end());
  if (chunk.empty()) return chunk;
  std::size_t row_bytes = std::max<std::size_t>(value_bytes, 1);
  for (std::size_t d = 1; d < chunk.size(); ++d)
    row_bytes *= static_cast<std::size_t>(std::max<hsize_t>(chunk[d], 1));
  // As many chunks as kChunkBytes needs, of equal rows: HDF5 stores the last chunk whole, so
  // chunks of kChunkBytes would pad it with up to a chunk of nothing.
  const hsize_t n = std::max<hsize_t>(dims[0], 1);
  const hsize_t most_rows = std::max<hsize_t>(1, kChunkBytes / row_bytes);
  const hsize_t chunks = (n + most_rows - 1) / most_rows;
  chunk[0] = (n + chunks - 1) / chunks;
  return chunk;
}

Handle checksummed_format_access() {
  Handle access =
      checked(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "HDF5: cannot create file access properties");
  check(H5Pset_libver_bounds(access.get(), H5F_LIBVER_V18, H5F_LIBVER_V18),
        "HDF5: cannot select the 1.8 file format");
  return access;
}

Handle dataset_creation(std::span<const hsize_t> dims, hid_t file_type, Checksum checksum) {
  Handle properties =
      checked(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "HDF5: cannot create dataset properties");
  hsize_t count = 1;
  for (hsize_t d : dims)
    count *= d;
  // An empty or scalar dataset has no chunks (and no values to check).
  if (checksum == Checksum::none || count == 0 || dims.empty()) return properties;
  const std::vector<hsize_t> chunk = chunk_shape(dims, H5Tget_size(file_type));
  check(H5Pset_chunk(properties.get(), static_cast<int>(chunk.size()), chunk.data()),
        "HDF5: cannot set the chunks of a dataset");
  check(H5Pset_fletcher32(properties.get()), "HDF5: cannot set the Fletcher32 checksum");
  return properties;
}

Handle write_dataset(hid_t location, const std::string& name, hid_t memory_type, hid_t file_type,
                     std::span<const hsize_t> dims, const void* data, Checksum checksum) {
  Handle space = checked(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
                         H5Sclose, "HDF5: cannot create the dataspace of " + name);
  Handle properties = dataset_creation(dims, file_type, checksum);
  Handle dataset = checked(H5Dcreate2(location, name.c_str(), file_type, space.get(), H5P_DEFAULT,
                                      properties.get(), H5P_DEFAULT),
                           H5Dclose, "HDF5: cannot create dataset " + name);
  hsize_t count = 1;
  for (hsize_t d : dims)
    count *= d;
  if (count > 0)
    check(H5Dwrite(dataset.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
          "HDF5: cannot write dataset " + name);
  return dataset;
}

std::vector<hsize_t> dataset_shape(hid_t dataset) {
  Handle space = checked(H5Dget_space(dataset), H5Sclose, "HDF5: cannot get a dataspace");
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) fail("HDF5: cannot get the rank of a dataset");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0) H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return dims;
}

std::vector<double> read_doubles(hid_t dataset) {
  return read_all<double>(dataset, H5T_NATIVE_DOUBLE, "double");
}

std::vector<std::int64_t> read_int64s(hid_t dataset) {
  return read_all<std::int64_t>(dataset, H5T_NATIVE_INT64, "int64");
}

bool is_integer_dataset(hid_t dataset) {
  return type_class(dataset) == H5T_INTEGER;
}

H5T_class_t type_class(hid_t dataset) {
  Handle type = checked(H5Dget_type(dataset), H5Tclose, "HDF5: cannot get a dataset's type");
  return H5Tget_class(type.get());
}

std::string chunk_index_problem(hid_t dataset) {
#if H5_VERSION_GE(1, 10, 5)
  Handle properties = checked(H5Dget_create_plist(dataset), H5Pclose,
                              "HDF5: cannot get a dataset's creation properties");
  if (H5Pget_layout(properties.get()) != H5D_CHUNKED) return {};
  const std::vector<hsize_t> dims = dataset_shape(dataset);
  std::vector<hsize_t> chunk(dims.size());
  if (H5Pget_chunk(properties.get(), static_cast<int>(chunk.size()), chunk.data()) < 0)
    fail("HDF5: cannot get a dataset's chunks");
  for (std::size_t d = 0; d < dims.size(); ++d)
    if (dims[d] == 0)
      return {};
    else if (chunk[d] == 0)
      return "the dataset's chunks have a zero dimension";
  // A chunk must lie inside the file: HDF5 allocates a chunk's stored size, as the index says,
  // to read it, so a damaged size would allocate gigabytes.
  Handle file = checked(H5Iget_file_id(dataset), H5Fclose, "HDF5: cannot find a dataset's file");
  hsize_t file_size = 0;
  check(H5Fget_filesize(file.get(), &file_size), "HDF5: cannot size a dataset's file");
  // The stored size a chunk must have. Fletcher32 alone (as Shard writes every chunked dataset):
  // the chunk's values (an edge chunk is stored whole) and the 4-byte checksum. With other
  // filters the size is not known, but Fletcher32 among them needs its 4 bytes: HDF5 1.10 reads
  // them before the start of a shorter chunk, a segfault (a size damaged from 68 to 1 in the
  // index, which has no checksum: fuzz_particle_set).
  const int filters = H5Pget_nfilters(properties.get());
  if (filters < 0) fail("HDF5: cannot count a dataset's filters");
  bool fletcher32 = false;
  for (int k = 0; k < filters; ++k) {
    unsigned flags = 0, config = 0;
    std::size_t values = 0;
    fletcher32 |= H5Pget_filter2(properties.get(), static_cast<unsigned>(k), &flags, &values,
                                 nullptr, 0, nullptr, &config) == H5Z_FILTER_FLETCHER32;
  }
  hsize_t stored_chunk = 0;  // 0: not known
  if (fletcher32 && filters == 1) {
    Handle type = checked(H5Dget_type(dataset), H5Tclose, "HDF5: cannot get a dataset's type");
    stored_chunk = H5Tget_size(type.get());
    for (const hsize_t c : chunk)
      stored_chunk *= c;
    stored_chunk += 4;
  }
  // Every chunk of the grid, in C order: offsets k * chunk[d] below dims[d].
  std::vector<hsize_t> offset(dims.size(), 0);
  while (true) {
    unsigned filter_mask = 0;
    haddr_t address = HADDR_UNDEF;
    hsize_t size = 0;
    check(H5Dget_chunk_info_by_coord(dataset, offset.data(), &filter_mask, &address, &size),
          "HDF5: cannot look up a chunk");
    const auto at = [&] {
      std::string text = "(";
      for (std::size_t d = 0; d < offset.size(); ++d)
        text += (d > 0 ? ", " : "") + std::to_string(offset[d]);
      return text + ")";
    };
    if (address == HADDR_UNDEF || size == 0)
      return "the chunk at " + at() + " is missing from the dataset's chunk index (damaged)";
    if (filter_mask != 0)
      return "the chunk at " + at() + " is marked as stored without its filters (damaged index)";
    if (address > file_size || size > file_size - address)
      return "the chunk at " + at() + " is indexed as " + std::to_string(size) + " bytes at " +
             std::to_string(address) + ", past the end of the file (" + std::to_string(file_size) +
             " bytes; damaged index)";
    if (stored_chunk != 0 && size != stored_chunk)
      return "the chunk at " + at() + " is indexed as " + std::to_string(size) +
             " bytes, not the " + std::to_string(stored_chunk) +
             " its values and checksum take (damaged index)";
    if (fletcher32 && size < 4)
      return "the chunk at " + at() + " is indexed as " + std::to_string(size) +
             " bytes, less than its checksum's 4 (damaged index)";
    std::size_t d = dims.size();
    while (d > 0) {
      --d;
      offset[d] += chunk[d];
      if (offset[d] < dims[d]) break;
      offset[d] = 0;
      if (d == 0) return {};
    }
    if (dims.empty()) return {};
  }
#else
  (void)dataset;
  return {};
#endif
}

bool has_fletcher32(hid_t dataset) {
  Handle properties = checked(H5Dget_create_plist(dataset), H5Pclose,
                              "HDF5: cannot get a dataset's creation properties");
  const int filters = H5Pget_nfilters(properties.get());
  if (filters < 0) fail("HDF5: cannot count a dataset's filters");
  for (int k = 0; k < filters; ++k) {
    unsigned flags = 0, config = 0;
    std::size_t values = 0;
    if (H5Pget_filter2(properties.get(), static_cast<unsigned>(k), &flags, &values, nullptr, 0,
                       nullptr, &config) == H5Z_FILTER_FLETCHER32)
      return true;
  }
  return false;
}

void write_attribute(hid_t object, const std::string& name, std::string_view value,
                     StringStorage storage) {
  const std::string text(value);
  if (storage == StringStorage::fixed) {
    std::size_t size = 0;
    const std::vector<char> buffer = fixed_string_buffer(std::span(&text, 1), size);
    Handle type = fixed_string_type(size);
    write_scalar_attribute(object, name, type.get(), type.get(), buffer.data());
    return;
  }
  Handle type = variable_string_type();
  const char* pointer = text.c_str();
  write_scalar_attribute(object, name, type.get(), type.get(), &pointer);
}

void write_attribute(hid_t object, const std::string& name, double value) {
  write_scalar_attribute(object, name, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, &value);
}

void write_attribute(hid_t object, const std::string& name, std::int64_t value) {
  write_scalar_attribute(object, name, H5T_NATIVE_INT64, H5T_STD_I64LE, &value);
}

void write_attribute(hid_t object, const std::string& name, std::span<const std::string> values,
                     StringStorage storage) {
  delete_attribute_if_present(object, name);
  const hsize_t count = values.size();
  Handle space =
      checked(H5Screate_simple(1, &count, nullptr), H5Sclose, "HDF5: cannot create a dataspace");
  if (storage == StringStorage::fixed) {
    std::size_t size = 0;
    const std::vector<char> buffer = fixed_string_buffer(values, size);
    Handle type = fixed_string_type(size);
    Handle attribute =
        checked(H5Acreate2(object, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                H5Aclose, "HDF5: cannot create attribute " + name);
    if (count > 0)
      check(H5Awrite(attribute.get(), type.get(), buffer.data()),
            "HDF5: cannot write attribute " + name);
    return;
  }
  Handle type = variable_string_type();
  Handle attribute =
      checked(H5Acreate2(object, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
              H5Aclose, "HDF5: cannot create attribute " + name);
  std::vector<const char*> pointers;
  pointers.reserve(values.size());
  for (const auto& v : values)
    pointers.push_back(v.c_str());
  if (count > 0)
    check(H5Awrite(attribute.get(), type.get(), pointers.data()),
          "HDF5: cannot write attribute " + name);
}

bool has_attribute(hid_t object, const std::string& name) {
  const htri_t exists = H5Aexists(object, name.c_str());
  if (exists < 0) fail("HDF5: cannot look up attribute " + name);
  return exists > 0;
}

std::string read_string_attribute(hid_t object, const std::string& name, StringsAccepted accepted) {
  auto values = read_attribute_strings(object, name, accepted);
  if (values.size() != 1) fail("attribute " + name + " is not a single string");
  return values.front();
}

namespace {

/// Opens a numeric attribute that must hold one value: H5Aread writes every element of the
/// attribute's dataspace, so a damaged file whose attribute holds several would write past the
/// one value read into.
Handle open_single_value_attribute(hid_t object, const std::string& name) {
  Handle attribute = open_attribute(object, name);
  Handle space = checked(H5Aget_space(attribute.get()), H5Sclose, "HDF5: space of " + name);
  const hssize_t count = H5Sget_simple_extent_npoints(space.get());
  if (count != 1)
    fail("attribute " + name + " holds " + std::to_string(count) + " values, not one");
  return attribute;
}

}  // namespace

double read_double_attribute(hid_t object, const std::string& name) {
  Handle attribute = open_single_value_attribute(object, name);
  double value = 0.0;
  check(H5Aread(attribute.get(), H5T_NATIVE_DOUBLE, &value), "HDF5: cannot read attribute " + name);
  return value;
}

std::int64_t read_int_attribute(hid_t object, const std::string& name) {
  Handle attribute = open_single_value_attribute(object, name);
  std::int64_t value = 0;
  check(H5Aread(attribute.get(), H5T_NATIVE_INT64, &value), "HDF5: cannot read attribute " + name);
  return value;
}

std::vector<std::string> read_strings_attribute(hid_t object, const std::string& name) {
  return read_attribute_strings(object, name);
}

void write_string_dataset(hid_t location, const std::string& name, std::string_view value) {
  const std::string text(value);
  std::size_t size = 0;
  const std::vector<char> buffer = fixed_string_buffer(std::span(&text, 1), size);
  Handle type = fixed_string_type(size);
  const std::array<hsize_t, 1> dims{1};
  write_dataset(location, name, type.get(), type.get(), dims, buffer.data(), Checksum::fletcher32);
}

std::string read_string_dataset(hid_t location, const std::string& name) {
  Handle dataset = open_dataset(location, name);
  Handle type = checked(H5Dget_type(dataset.get()), H5Tclose, "HDF5: type of " + name);
  Handle space = checked(H5Dget_space(dataset.get()), H5Sclose, "HDF5: space of " + name);
  auto values = read_strings(
      dataset.get(), type.get(), space.get(),
      [&](hid_t memory_type, void* buffer) {
        return H5Dread(dataset.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer);
      },
      "dataset " + name);
  if (values.size() != 1) fail("dataset " + name + " is not a single string");
  return values.front();
}

}  // namespace shard::hdf5
