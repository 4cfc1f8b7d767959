#include "shard/io/checkpoint_file.hpp"

#include <hdf5.h>

#include <array>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "shard/io/hdf5_support.hpp"

namespace shard {

namespace {

constexpr const char* kFormat = "shard-checkpoint";
constexpr std::int64_t kFormatVersion = 1;

/// The HDF5 native type of an archive entry's scalar kind.
hid_t native_type(StateScalar scalar) {
  switch (scalar) {
    case StateScalar::f64:
      return H5T_NATIVE_DOUBLE;
    case StateScalar::i32:
      return H5T_NATIVE_INT32;
    case StateScalar::i64:
      return H5T_NATIVE_INT64;
    case StateScalar::u8:
      return H5T_NATIVE_UINT8;
    case StateScalar::u32:
      return H5T_NATIVE_UINT32;
    case StateScalar::u64:
      return H5T_NATIVE_UINT64;
  }
  throw std::runtime_error("checkpoint: unknown scalar kind");
}

std::size_t scalar_bytes(StateScalar scalar) {
  switch (scalar) {
    case StateScalar::f64:
    case StateScalar::i64:
    case StateScalar::u64:
      return 8;
    case StateScalar::i32:
    case StateScalar::u32:
      return 4;
    case StateScalar::u8:
      return 1;
  }
  return 1;
}

void write_entry(hid_t state, const std::string& name, const StateArchive::Entry& entry) {
  const std::array<hsize_t, 2> dims{entry.count, entry.components};
  hdf5::Handle space =
      hdf5::checked(H5Screate_simple(2, dims.data(), nullptr), H5Sclose, "checkpoint: space");
  hdf5::Handle links = hdf5::checked(H5Pcreate(H5P_LINK_CREATE), H5Pclose, "checkpoint: links");
  hdf5::check(H5Pset_create_intermediate_group(links.get(), 1), "checkpoint: links");
  const hid_t type = native_type(entry.scalar);
  hdf5::Handle dataset = hdf5::checked(
      H5Dcreate2(state, name.c_str(), type, space.get(), links.get(), H5P_DEFAULT, H5P_DEFAULT),
      H5Dclose, "checkpoint: cannot create state/" + name);
  if (!entry.bytes.empty())
    hdf5::check(H5Dwrite(dataset.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, entry.bytes.data()),
                "checkpoint: cannot write state/" + name);
  hdf5::write_attribute(dataset.get(), "scalar", static_cast<std::int64_t>(entry.scalar));
}

/// Collects the datasets under /state into the archive (H5Ovisit's callback).
struct Visit {
  hid_t state;
  StateArchive* archive;
  std::string error;
};

#if H5_VERSION_GE(1, 12, 0)
using ObjectInfo = H5O_info2_t;
#else
using ObjectInfo = H5O_info_t;
#endif

herr_t visit_entry(hid_t, const char* name, const ObjectInfo* info, void* data) {
  auto& visit = *static_cast<Visit*>(data);
  if (info->type != H5O_TYPE_DATASET) return 0;
  try {
    hdf5::Handle dataset = hdf5::open_dataset(visit.state, name);
    const std::vector<hsize_t> shape = hdf5::dataset_shape(dataset.get());
    if (shape.size() != 2) hdf5::fail("state/" + std::string(name) + " is not two-dimensional");
    const std::int64_t kind = hdf5::read_int_attribute(dataset.get(), "scalar");
    if (kind < 0 || kind > static_cast<std::int64_t>(StateScalar::u64))
      hdf5::fail("state/" + std::string(name) + ": unknown scalar kind");
    StateArchive::Entry entry;
    entry.scalar = static_cast<StateScalar>(kind);
    entry.count = shape[0];
    entry.components = shape[1];
    entry.bytes.resize(entry.count * entry.components * scalar_bytes(entry.scalar));
    if (!entry.bytes.empty())
      hdf5::check(H5Dread(dataset.get(), native_type(entry.scalar), H5S_ALL, H5S_ALL, H5P_DEFAULT,
                          entry.bytes.data()),
                  "checkpoint: cannot read state/" + std::string(name));
    visit.archive->put_entry(name, std::move(entry));
  } catch (const std::exception& e) {
    visit.error = e.what();
    return -1;
  }
  return 0;
}

}  // namespace

std::filesystem::path checkpoint_path(const std::filesystem::path& result) {
  std::filesystem::path stem = result;
  if (stem.extension() == ".h5") stem.replace_extension();
  return stem.string() + ".checkpoint.h5";
}

void write_checkpoint(const std::filesystem::path& path, const Checkpoint& checkpoint) {
  hdf5::turn_off_error_printing();
  const std::filesystem::path temporary = path.string() + ".tmp";
  {
    hdf5::Handle file =
        hdf5::checked(H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                      H5Fclose, "cannot create checkpoint file " + temporary.string());
    hdf5::write_attribute(file.get(), "format", kFormat, hdf5::StringStorage::fixed);
    hdf5::write_attribute(file.get(), "format_version", kFormatVersion);
    hdf5::write_string_dataset(file.get(), "case", checkpoint.case_text);
    hdf5::Handle state =
        hdf5::checked(H5Gcreate2(file.get(), "state", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                      H5Gclose, "checkpoint: cannot create group state");
    for (const auto& [name, entry] : checkpoint.state.entries())
      write_entry(state.get(), name, entry);
    state.close();
    hdf5::check(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), "checkpoint: cannot flush");
    file.close();
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error)
    throw std::runtime_error("cannot rename " + temporary.string() + " to " + path.string() + ": " +
                             error.message());
}

Checkpoint read_checkpoint(const std::filesystem::path& path) {
  hdf5::turn_off_error_printing();
  if (!std::filesystem::exists(path))
    throw std::runtime_error("no checkpoint file " + path.string());
  hdf5::Handle file = hdf5::checked(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose,
                                    "cannot open checkpoint file " + path.string());
  if (!hdf5::has_attribute(file.get(), "format") ||
      hdf5::read_string_attribute(file.get(), "format") != kFormat)
    throw std::runtime_error(path.string() + " is not a Shard checkpoint file");
  const std::int64_t version = hdf5::read_int_attribute(file.get(), "format_version");
  if (version != kFormatVersion)
    throw std::runtime_error(path.string() + ": checkpoint format version " +
                             std::to_string(version) + ", this build reads " +
                             std::to_string(kFormatVersion));
  Checkpoint checkpoint;
  checkpoint.case_text = hdf5::read_string_dataset(file.get(), "case");
  hdf5::Handle state = hdf5::open_group(file.get(), "state");
  Visit visit{state.get(), &checkpoint.state, {}};
#if H5_VERSION_GE(1, 12, 0)
  const herr_t visited =
      H5Ovisit3(state.get(), H5_INDEX_NAME, H5_ITER_NATIVE, visit_entry, &visit, H5O_INFO_BASIC);
#else
  const herr_t visited =
      H5Ovisit2(state.get(), H5_INDEX_NAME, H5_ITER_NATIVE, visit_entry, &visit, H5O_INFO_BASIC);
#endif
  if (visited < 0)
    throw std::runtime_error(path.string() + ": " +
                             (visit.error.empty() ? "cannot read the state" : visit.error));
  return checkpoint;
}

}  // namespace shard
