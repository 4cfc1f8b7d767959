#include "shard/case/particle_set_header.hpp"

#include <stdexcept>
#include <string>

#include "shard/io/hdf5_support.hpp"

namespace shard {

ParticleSetHeader read_particle_set_header(const std::filesystem::path& path) {
  hdf5::ErrorSilencer silence;
  const std::string where = path.string() + ": ";
  hdf5::Handle file = hdf5::checked(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose,
                                    "cannot open particle set file " + path.string());
  const hid_t root = file.get();
  if (!hdf5::has_attribute(root, "format") ||
      hdf5::read_string_attribute(root, "format") != kParticleSetFormat)
    throw std::runtime_error(where + "not a Shard particle set (no format = '" +
                             std::string(kParticleSetFormat) + "' attribute)");
  const std::int64_t version = hdf5::read_int_attribute(root, "format_version");
  if (version != kParticleSetVersion)
    throw std::runtime_error(where + "particle set format version " + std::to_string(version) +
                             " is not known (this build reads version " +
                             std::to_string(kParticleSetVersion) + ")");
  ParticleSetHeader header;
  header.spacing = hdf5::read_double_attribute(root, "spacing");
  return header;
}

}  // namespace shard
