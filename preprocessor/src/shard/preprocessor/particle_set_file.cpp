#include "shard/preprocessor/particle_set_file.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

#include "shard/io/hdf5_object_headers.hpp"
#include "shard/io/hdf5_support.hpp"

namespace shard {

namespace {
constexpr const char* kPosition = "position";
constexpr const char* kVolume = "volume";
}  // namespace

void write_particle_set(const std::filesystem::path& path, const ShapeFill& fill,
                        const ParticleSetInfo& info, bool overwrite) {
  if (fill.x.size() != fill.volume.size())
    throw std::invalid_argument("write_particle_set: as many volumes as positions are needed");
  if (!overwrite && std::filesystem::exists(path))
    throw std::runtime_error(path.string() + ": exists (remove it, or ask for overwrite)");
  std::filesystem::path partial = path;
  partial += ".partial";
  {
    hdf5::ErrorSilencer silence;
    // As the result files (io/result_writer.cpp): the HDF5 1.8 format, whose object headers carry
    // checksums, fixed-length strings under them, and the datasets in checksummed chunks, so a
    // damaged set is refused rather than read (docs/preprocessor.md, "Particle set files").
    const hdf5::Handle access = hdf5::checksummed_format_access();
    hdf5::Handle file =
        hdf5::checked(H5Fcreate(partial.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()),
                      H5Fclose, "cannot create particle set file " + partial.string());
    const hid_t root = file.get();
    const auto text = [&](hid_t object, const char* name, std::string_view value) {
      hdf5::write_attribute(object, name, value, hdf5::StringStorage::fixed);
    };
    text(root, "format", kParticleSetFormat);
    hdf5::write_attribute(root, "format_version", kParticleSetVersion);
    hdf5::write_attribute(root, "dimension", std::int64_t{3});
    text(root, "source", info.source);
    text(root, "method", info.method);
    hdf5::write_attribute(root, "scale", info.scale);
    hdf5::write_attribute(root, "spacing", fill.spacing);
    hdf5::write_attribute(root, "shape_volume", fill.shape_volume);
    hdf5::write_attribute(root, "raw_volume", fill.raw_volume);
    text(root, "volume_source", info.volume_source);
    hdf5::write_attribute(root, "count", static_cast<std::int64_t>(fill.x.size()));

    std::vector<double> positions(3 * fill.x.size());
    for (std::size_t i = 0; i < fill.x.size(); ++i)
      for (int d = 0; d < 3; ++d)
        positions[3 * i + d] = fill.x[i][d];
    const std::array<hsize_t, 2> position_dims{fill.x.size(), 3};
    hdf5::Handle position =
        hdf5::write_dataset(root, kPosition, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, position_dims,
                            positions.data(), hdf5::Checksum::fletcher32);
    text(position.get(), "unit", "m");
    text(position.get(), "description", "particle centre");
    const std::array<hsize_t, 1> volume_dims{fill.volume.size()};
    hdf5::Handle volume =
        hdf5::write_dataset(root, kVolume, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, volume_dims,
                            fill.volume.data(), hdf5::Checksum::fletcher32);
    text(volume.get(), "unit", "m^3");
    text(volume.get(), "description", "volume the particle represents (mass = density * volume)");
    position.close();
    volume.close();
    file.close();
  }
  std::error_code error;
  std::filesystem::rename(partial, path, error);
  if (error)
    throw std::runtime_error("cannot rename " + partial.string() + " to " + path.string() + ": " +
                             error.message());
}

namespace {

/// Runs `read` so that whatever it throws names the file: the HDF5 helpers name the attribute or
/// dataset and HDF5's reason, not the file.
template <class Read>
auto naming_file(const std::filesystem::path& path, Read&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const std::runtime_error& error) {
    const std::string message = error.what();
    if (message.find(path.string()) != std::string::npos) throw;
    throw std::runtime_error(path.string() + ": " + message);
  }
}

ShapeFill read_particle_set_checked(const std::filesystem::path& path, ParticleSetInfo* info) {
  ShapeFill fill;
  fill.spacing = read_particle_set_header(path).spacing;
  hdf5::ErrorSilencer silence;
  const std::string where = path.string() + ": ";
  hdf5::Handle file = hdf5::checked(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose,
                                    "cannot open particle set file " + path.string());
  const hid_t root = file.get();
  fill.shape_volume = hdf5::read_double_attribute(root, "shape_volume");
  fill.raw_volume = hdf5::read_double_attribute(root, "raw_volume");
  if (info) {
    constexpr auto fixed = hdf5::StringsAccepted::fixed_only;
    info->source = hdf5::read_string_attribute(root, "source", fixed);
    info->method = hdf5::read_string_attribute(root, "method", fixed);
    info->scale = hdf5::read_double_attribute(root, "scale");
    info->volume_source = hdf5::read_string_attribute(root, "volume_source", fixed);
  }
  // Their headers are checked first: one whose signature is damaged would be read unchecked.
  for (const char* name : {kPosition, kVolume})
    if (const std::string problem = hdf5::object_headers_problem(root, path, name);
        !problem.empty())
      throw std::runtime_error(where + problem);
  hdf5::Handle position = hdf5::open_dataset(root, kPosition);
  hdf5::Handle volume = hdf5::open_dataset(root, kVolume);
  const auto position_shape = hdf5::dataset_shape(position.get());
  const auto volume_shape = hdf5::dataset_shape(volume.get());
  if (position_shape.size() != 2 || position_shape[1] != 3 || volume_shape.size() != 1 ||
      volume_shape[0] != position_shape[0])
    throw std::runtime_error(where + "'position' must be N x 3 and 'volume' N long");
  // The writer stores both uncompressed (checksummed chunks): 32 bytes a particle cannot exceed the
  // file, and a damaged count is refused before anything is allocated for it.
  std::error_code size_error;
  const std::uintmax_t file_size = std::filesystem::file_size(path, size_error);
  if (size_error || position_shape[0] > file_size / 32)
    throw std::runtime_error(
        where + "'position' and 'volume' claim " + std::to_string(position_shape[0]) +
        " particles, more than the file's " + std::to_string(file_size) + " bytes can hold");
  // HDF5 reads a chunk missing from a damaged chunk index as zeros, without an error.
  for (const auto& [name, dataset] :
       {std::pair{kPosition, position.get()}, {kVolume, volume.get()}})
    if (const std::string problem = hdf5::chunk_index_problem(dataset); !problem.empty())
      throw std::runtime_error(where + "'" + name + "': " + problem);
  const std::vector<double> positions = hdf5::read_doubles(position.get());
  fill.volume = hdf5::read_doubles(volume.get());
  fill.x.resize(fill.volume.size());
  for (std::size_t i = 0; i < fill.x.size(); ++i) {
    fill.x[i] = Vec<3>(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
    if (!fill.x[i].allFinite())
      throw std::runtime_error(where + "'position' of particle " + std::to_string(i) +
                               " is not finite");
    if (!std::isfinite(fill.volume[i]) || fill.volume[i] <= 0.0)
      throw std::runtime_error(where + "'volume' of particle " + std::to_string(i) + " is " +
                               std::to_string(fill.volume[i]) + ": volumes are finite and > 0");
  }
  return fill;
}

}  // namespace

ShapeFill read_particle_set(const std::filesystem::path& path, ParticleSetInfo* info) {
  return naming_file(path, [&] { return read_particle_set_checked(path, info); });
}

}  // namespace shard
