#include "result_corruption.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <map>
#include <stdexcept>
#include <vector>

#include "shard/io/hdf5_support.hpp"

namespace shard::testing {

namespace {

hdf5::Handle open_file(const std::filesystem::path& file, unsigned flags) {
  return hdf5::checked(H5Fopen(file.c_str(), flags, H5P_DEFAULT), H5Fclose,
                       "cannot open " + file.string());
}

/// Changes the bytes [offset, offset + count) of `file`: bit 4 of each (`mask` 0x10), or
/// every bit (`mask` 0xff).
void change_bytes(const std::filesystem::path& file, std::uint64_t offset, std::size_t count,
                  unsigned char mask) {
  std::fstream stream(file, std::ios::in | std::ios::out | std::ios::binary);
  if (!stream) throw std::runtime_error("cannot open " + file.string());
  std::vector<char> bytes(count);
  stream.seekg(static_cast<std::streamoff>(offset));
  stream.read(bytes.data(), static_cast<std::streamsize>(count));
  for (char& byte : bytes)
    byte = static_cast<char>(static_cast<unsigned char>(byte) ^ mask);
  stream.seekp(static_cast<std::streamoff>(offset));
  stream.write(bytes.data(), static_cast<std::streamsize>(count));
  if (!stream) throw std::runtime_error("cannot change " + file.string());
}

haddr_t object_address(hid_t object) {
#if H5_VERSION_GE(1, 12, 0)
  H5O_info2_t info;
  hdf5::check(H5Oget_info3(object, &info, H5O_INFO_BASIC), "HDF5: object info");
  haddr_t address = HADDR_UNDEF;
  hdf5::check(H5VLnative_token_to_addr(object, info.token, &address), "HDF5: object address");
  return address;
#else
  H5O_info_t info;
  hdf5::check(H5Oget_info2(object, &info, H5O_INFO_BASIC), "HDF5: object info");
  return info.addr;
#endif
}

/// Copies every attribute of `from` to `to`; with `variable_strings`, fixed-length string
/// attributes become variable-length ones (as files before checksums stored them).
void copy_attributes(hid_t from, hid_t to, bool variable_strings) {
  struct Context {
    hid_t to;
    bool variable_strings;
  } context{to, variable_strings};
  const auto copy = [](hid_t object, const char* name, const H5A_info_t*, void* data) -> herr_t {
    const auto& c = *static_cast<Context*>(data);
    hdf5::Handle attribute = hdf5::checked(H5Aopen(object, name, H5P_DEFAULT), H5Aclose, name);
    hdf5::Handle type = hdf5::checked(H5Aget_type(attribute.get()), H5Tclose, name);
    hdf5::Handle space = hdf5::checked(H5Aget_space(attribute.get()), H5Sclose, name);
    if (c.variable_strings && H5Tget_class(type.get()) == H5T_STRING &&
        H5Tis_variable_str(type.get()) == 0) {
      if (H5Sget_simple_extent_ndims(space.get()) == 0)
        hdf5::write_attribute(c.to, name, hdf5::read_string_attribute(object, name));
      else
        hdf5::write_attribute(c.to, name, hdf5::read_strings_attribute(object, name));
      return 0;
    }
    const auto count = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.get()));
    std::vector<unsigned char> buffer(count * H5Tget_size(type.get()));
    hdf5::check(H5Aread(attribute.get(), type.get(), buffer.data()), name);
    hdf5::Handle copy = hdf5::checked(
        H5Acreate2(c.to, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose, name);
    hdf5::check(H5Awrite(copy.get(), type.get(), buffer.data()), name);
    if (H5Tdetect_class(type.get(), H5T_VLEN) > 0 || H5Tis_variable_str(type.get()) > 0)
      H5Dvlen_reclaim(type.get(), space.get(), H5P_DEFAULT, buffer.data());
    return 0;
  };
  hsize_t index = 0;
  hdf5::check(H5Aiterate2(from, H5_INDEX_NAME, H5_ITER_INC, &index, copy, &context),
              "HDF5: cannot copy the attributes");
}

/// A copy of dataset `source` as `name` in `location`: same type, shape and values, storage as
/// `properties` says.
hdf5::Handle copy_dataset(hid_t source, hid_t location, const std::string& name, hid_t properties,
                          hsize_t rows_removed = 0, bool write_values = true) {
  hdf5::Handle type = hdf5::checked(H5Dget_type(source), H5Tclose, "HDF5: type");
  hdf5::Handle space = hdf5::checked(H5Dget_space(source), H5Sclose, "HDF5: space");
  const int rank = H5Sget_simple_extent_ndims(space.get());
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank)), max_dims(dims.size());
  H5Sget_simple_extent_dims(space.get(), dims.data(), max_dims.data());
  const std::size_t value_bytes = H5Tget_size(type.get());
  std::size_t count = 1;
  for (hsize_t d : dims)
    count *= static_cast<std::size_t>(d);
  std::vector<unsigned char> buffer(count * value_bytes);
  if (count > 0)
    hdf5::check(H5Dread(source, type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()),
                "HDF5: cannot read " + name);
  if (rows_removed > 0) {
    if (dims.empty() || dims[0] < rows_removed) throw std::runtime_error(name + " is too short");
    dims[0] -= rows_removed;
    if (max_dims[0] != H5S_UNLIMITED) max_dims[0] = dims[0];
  }
  hdf5::Handle new_space = hdf5::checked(
      rank == 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(rank, dims.data(), max_dims.data()),
      H5Sclose, "HDF5: space");
  hdf5::Handle copy = hdf5::checked(H5Dcreate2(location, name.c_str(), type.get(), new_space.get(),
                                               H5P_DEFAULT, properties, H5P_DEFAULT),
                                    H5Dclose, "HDF5: cannot create " + name);
  std::size_t kept = 1;
  for (hsize_t d : dims)
    kept *= static_cast<std::size_t>(d);
  if (kept > 0 && write_values)
    hdf5::check(H5Dwrite(copy.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()),
                "HDF5: cannot write " + name);
  return copy;
}

}  // namespace

void flip_dataset_bytes(const std::filesystem::path& file, const std::string& object,
                        std::size_t count, bool invert) {
  std::uint64_t offset = 0, size = 0;
  {
    hdf5::ErrorSilencer silence;
    hdf5::Handle h5 = open_file(file, H5F_ACC_RDONLY);
    hdf5::Handle dataset = hdf5::open_dataset(h5.get(), object);
    hdf5::Handle properties =
        hdf5::checked(H5Dget_create_plist(dataset.get()), H5Pclose, "HDF5: properties");
    if (H5Pget_layout(properties.get()) == H5D_CHUNKED) {
      hsize_t chunk_offset[H5S_MAX_RANK];
      unsigned filter_mask = 0;
      haddr_t address = HADDR_UNDEF;
      hsize_t bytes = 0;
      hdf5::Handle space =
          hdf5::checked(H5Dget_space(dataset.get()), H5Sclose, "HDF5: space of " + object);
      hdf5::check(H5Dget_chunk_info(dataset.get(), space.get(), 0, chunk_offset, &filter_mask,
                                    &address, &bytes),
                  "HDF5: no chunk in " + object);
      offset = address;
      // The values written: a chunk of an extendible table is longer than its rows so far.
      const auto dims = hdf5::dataset_shape(dataset.get());
      hdf5::Handle type = hdf5::checked(H5Dget_type(dataset.get()), H5Tclose, "HDF5: type");
      std::uint64_t written = H5Tget_size(type.get());
      for (hsize_t d : dims)
        written *= d;
      size = std::min<std::uint64_t>(bytes, written);
    } else {
      offset = H5Dget_offset(dataset.get());
      size = H5Dget_storage_size(dataset.get());
      if (offset == HADDR_UNDEF) size = 0;
    }
  }
  if (size < count + 8) throw std::runtime_error(object + " stores too few bytes to damage");
  change_bytes(file, offset + size / 2, count, invert ? 0xff : 0x10);
}

void flip_header_byte(const std::filesystem::path& file, const std::string& object) {
  haddr_t address = HADDR_UNDEF;
  {
    hdf5::ErrorSilencer silence;
    hdf5::Handle h5 = open_file(file, H5F_ACC_RDONLY);
    hdf5::Handle handle = hdf5::checked(H5Oopen(h5.get(), object.c_str(), H5P_DEFAULT), H5Oclose,
                                        "HDF5: cannot open " + object);
    address = object_address(handle.get());
  }
  change_bytes(file, address + 16, 1, 0x10);
}

void truncate_file(const std::filesystem::path& file, double fraction) {
  const auto size = std::filesystem::file_size(file);
  std::filesystem::resize_file(file, static_cast<std::uintmax_t>(fraction * size));
}

void shorten_dataset(const std::filesystem::path& file, const std::string& object,
                     std::size_t rows_removed) {
  hdf5::ErrorSilencer silence;
  hdf5::Handle h5 = open_file(file, H5F_ACC_RDWR);
  const std::string temporary = object + "_shortened";
  {
    hdf5::Handle dataset = hdf5::open_dataset(h5.get(), object);
    hdf5::Handle properties =
        hdf5::checked(H5Dget_create_plist(dataset.get()), H5Pclose, "HDF5: properties");
    // The original's chunks may be longer than the shortened dataset: contiguous, unless the
    // original has a filter (then the same filter, in chunks of the new length).
    hdf5::Handle copy_properties = hdf5::checked(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "");
    if (H5Pget_nfilters(properties.get()) > 0) {
      const auto dims = hdf5::dataset_shape(dataset.get());
      std::vector<hsize_t> chunk(dims.begin(), dims.end());
      chunk[0] = std::max<hsize_t>(1, chunk[0] - rows_removed);
      H5Pset_chunk(copy_properties.get(), static_cast<int>(chunk.size()), chunk.data());
      H5Pset_fletcher32(copy_properties.get());
    }
    hdf5::Handle copy =
        copy_dataset(dataset.get(), h5.get(), temporary, copy_properties.get(), rows_removed);
    copy_attributes(dataset.get(), copy.get(), false);
  }
  hdf5::check(H5Ldelete(h5.get(), object.c_str(), H5P_DEFAULT), "HDF5: cannot unlink " + object);
  hdf5::check(
      H5Lmove(h5.get(), temporary.c_str(), h5.get(), object.c_str(), H5P_DEFAULT, H5P_DEFAULT),
      "HDF5: cannot rename to " + object);
}

void drop_chunks(const std::filesystem::path& file, const std::string& object) {
  hdf5::ErrorSilencer silence;
  hdf5::Handle h5 = open_file(file, H5F_ACC_RDWR);
  const std::string temporary = object + "_unwritten";
  {
    hdf5::Handle dataset = hdf5::open_dataset(h5.get(), object);
    hdf5::Handle properties =
        hdf5::checked(H5Dget_create_plist(dataset.get()), H5Pclose, "HDF5: properties");
    if (H5Pget_layout(properties.get()) != H5D_CHUNKED)
      throw std::runtime_error(object + " is not chunked");
    hdf5::Handle copy = copy_dataset(dataset.get(), h5.get(), temporary, properties.get(), 0,
                                     /*write_values=*/false);
    copy_attributes(dataset.get(), copy.get(), false);
  }
  hdf5::check(H5Ldelete(h5.get(), object.c_str(), H5P_DEFAULT), "HDF5: cannot unlink " + object);
  hdf5::check(
      H5Lmove(h5.get(), temporary.c_str(), h5.get(), object.c_str(), H5P_DEFAULT, H5P_DEFAULT),
      "HDF5: cannot rename to " + object);
}

void set_value(const std::filesystem::path& file, const std::string& object, std::size_t index,
               double value) {
  hdf5::ErrorSilencer silence;
  hdf5::Handle h5 = open_file(file, H5F_ACC_RDWR);
  hdf5::Handle dataset = hdf5::open_dataset(h5.get(), object);
  const auto dims = hdf5::dataset_shape(dataset.get());
  std::vector<hsize_t> coordinate(dims.size());
  std::size_t rest = index;
  for (std::size_t d = dims.size(); d-- > 0;) {
    coordinate[d] = rest % dims[d];
    rest /= dims[d];
  }
  hdf5::Handle space = hdf5::checked(H5Dget_space(dataset.get()), H5Sclose, "HDF5: space");
  hdf5::check(H5Sselect_elements(space.get(), H5S_SELECT_SET, 1, coordinate.data()),
              "HDF5: cannot select an element");
  const hsize_t one = 1;
  hdf5::Handle memory = hdf5::checked(H5Screate_simple(1, &one, nullptr), H5Sclose, "");
  hdf5::check(
      H5Dwrite(dataset.get(), H5T_NATIVE_DOUBLE, memory.get(), space.get(), H5P_DEFAULT, &value),
      "HDF5: cannot write into " + object);
}

void remove_link(const std::filesystem::path& file, const std::string& object) {
  hdf5::ErrorSilencer silence;
  hdf5::Handle h5 = open_file(file, H5F_ACC_RDWR);
  hdf5::check(H5Ldelete(h5.get(), object.c_str(), H5P_DEFAULT), "HDF5: cannot unlink " + object);
}

void write_legacy_copy(const std::filesystem::path& source, const std::filesystem::path& target) {
  hdf5::ErrorSilencer silence;
  hdf5::Handle from = open_file(source, H5F_ACC_RDONLY);
  hdf5::Handle to =
      hdf5::checked(H5Fcreate(target.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
                    "cannot create " + target.string());
  copy_attributes(from.get(), to.get(), true);

  struct Context {
    hid_t from, to;
    std::map<haddr_t, std::string> copied;  ///< object address -> its first path in `to`
  } context{from.get(), to.get(), {}};
  const auto visit = [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
    auto& c = *static_cast<Context*>(data);
    const std::string path = std::string("/") + name;
    hdf5::Handle object = hdf5::checked(H5Oopen(c.from, path.c_str(), H5P_DEFAULT), H5Oclose,
                                        "HDF5: cannot open " + path);
    const haddr_t address = object_address(object.get());
    if (const auto seen = c.copied.find(address); seen != c.copied.end()) {
      hdf5::check(
          H5Lcreate_hard(c.to, seen->second.c_str(), c.to, path.c_str(), H5P_DEFAULT, H5P_DEFAULT),
          "HDF5: cannot link " + path);
      return 0;
    }
    c.copied.emplace(address, path);
    const H5I_type_t kind = H5Iget_type(object.get());
    if (kind == H5I_GROUP) {
      hdf5::Handle group = hdf5::checked(
          H5Gcreate2(c.to, path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, path);
      copy_attributes(object.get(), group.get(), true);
      return 0;
    }
    if (kind != H5I_DATASET) return 0;
    if (path == "/case") {  // a scalar variable-length string before checksums
      const std::string text = hdf5::read_string_dataset(c.from, path);
      hdf5::Handle type = hdf5::checked(H5Tcopy(H5T_C_S1), H5Tclose, "");
      H5Tset_size(type.get(), H5T_VARIABLE);
      H5Tset_cset(type.get(), H5T_CSET_UTF8);
      hdf5::Handle space = hdf5::checked(H5Screate(H5S_SCALAR), H5Sclose, "");
      hdf5::Handle dataset = hdf5::checked(H5Dcreate2(c.to, path.c_str(), type.get(), space.get(),
                                                      H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                                           H5Dclose, path);
      const char* pointer = text.c_str();
      hdf5::check(H5Dwrite(dataset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &pointer),
                  path);
      return 0;
    }
    hdf5::Handle properties =
        hdf5::checked(H5Dget_create_plist(object.get()), H5Pclose, "HDF5: properties");
    hdf5::Handle copy_properties = hdf5::checked(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "");
    hdf5::Handle space = hdf5::checked(H5Dget_space(object.get()), H5Sclose, "");
    std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space.get())));
    std::vector<hsize_t> max_dims(dims.size());
    H5Sget_simple_extent_dims(space.get(), dims.data(), max_dims.data());
    const bool extendible = !max_dims.empty() && max_dims[0] == H5S_UNLIMITED;
    if (extendible) {  // the diagnostics tables: chunked by rows, as before, without filter
      std::vector<hsize_t> chunk(dims.size());
      H5Pget_chunk(properties.get(), static_cast<int>(chunk.size()), chunk.data());
      H5Pset_chunk(copy_properties.get(), static_cast<int>(chunk.size()), chunk.data());
    }
    hdf5::Handle dataset = copy_dataset(object.get(), c.to, path, copy_properties.get());
    copy_attributes(object.get(), dataset.get(), true);
    return 0;
  };
  hdf5::check(H5Lvisit(from.get(), H5_INDEX_NAME, H5_ITER_INC, visit, &context),
              "HDF5: cannot copy " + source.string());
}

}  // namespace shard::testing
