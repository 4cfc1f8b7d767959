#include "shard/case/particle_set_header.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "shard/io/hdf5_superblock.hpp"
#include "shard/io/hdf5_support.hpp"

namespace shard {

namespace {

ParticleSetHeader read_header(const std::filesystem::path& path) {
  hdf5::ErrorSilencer silence;
  const std::string where = path.string() + ": ";
  // Version 2 sets are in the HDF5 1.8 format: a damaged superblock version would make HDF5
  // read the file without its checksums (io/hdf5_superblock.hpp). A file that is not HDF5 at all
  // is left to H5Fopen's refusal.
  const hdf5::SuperblockCheck check = hdf5::check_superblock(path);
  if (check.hdf5 && check.version < 2)  // the format of version 1 sets (or damage)
    throw std::runtime_error(
        where +
        "particle set format version 1, written by an older shard fill, is no longer "
        "read: fill the shape again with shard fill (or the file is not a particle set, or "
        "is damaged: its HDF5 superblock is of version " +
        std::to_string(check.version) + "; this build writes and reads version 2)");
  if (check.hdf5 && !check.problem.empty())
    throw std::runtime_error(where + "not a readable particle set: " + check.problem);
  hdf5::Handle file = hdf5::checked(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose,
                                    "cannot open particle set file " + path.string());
  const hid_t root = file.get();
  if (!hdf5::has_attribute(root, "format") || !hdf5::has_attribute(root, "format_version"))
    throw std::runtime_error(where + "not a Shard particle set (no format = '" +
                             std::string(kParticleSetFormat) + "' attribute)");
  // The version first, an integer: version 1 stored its strings with variable length, which
  // this build does not read (particle_set_header.hpp).
  const std::int64_t version = hdf5::read_int_attribute(root, "format_version");
  if (version == 1)
    throw std::runtime_error(where +
                             "particle set format version 1, written by an older shard "
                             "fill, is no longer read: fill the shape again with shard "
                             "fill (this build writes and reads version " +
                             std::to_string(kParticleSetVersion) + ")");
  if (version != kParticleSetVersion)
    throw std::runtime_error(where + "particle set format version " + std::to_string(version) +
                             " is not known (this build reads version " +
                             std::to_string(kParticleSetVersion) + ")");
  if (hdf5::read_string_attribute(root, "format", hdf5::StringsAccepted::fixed_only) !=
      kParticleSetFormat)
    throw std::runtime_error(where + "not a Shard particle set (no format = '" +
                             std::string(kParticleSetFormat) + "' attribute)");
  ParticleSetHeader header;
  header.spacing = hdf5::read_double_attribute(root, "spacing");
  if (!std::isfinite(header.spacing) || header.spacing < 0.0)
    throw std::runtime_error(where + "attribute spacing is " + std::to_string(header.spacing) +
                             ": a spacing is finite and >= 0");
  return header;
}

}  // namespace

ParticleSetHeader read_particle_set_header(const std::filesystem::path& path) {
  // The HDF5 helpers name the attribute and HDF5's reason, not the file.
  try {
    return read_header(path);
  } catch (const std::runtime_error& error) {
    const std::string message = error.what();
    if (message.find(path.string()) != std::string::npos) throw;
    throw std::runtime_error(path.string() + ": " + message);
  }
}

}  // namespace shard
