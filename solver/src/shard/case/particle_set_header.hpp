#pragma once
// What a case needs of a particle set file (written by `shard fill`,
// preprocessor/particle_set_file.hpp; layout in docs/preprocessor.md, "Particle set files")
// before its particles: that it is one, of a version this build reads, and the spacing it was
// filled at, which a body of type = "particles" takes as its own.

#include <cstdint>
#include <filesystem>

namespace shard {

inline constexpr const char* kParticleSetFormat = "shard-particle-set";
/// Version 2 stores every string with fixed length and the datasets in checksummed chunks, in the
/// HDF5 1.8 format. Version 1's variable-length strings are not read: HDF5 1.10 follows a damaged
/// one's global-heap reference into a segfault (found by fuzz_particle_set); a set is filled again
/// from its geometry.
inline constexpr std::int64_t kParticleSetVersion = 2;

/// The root attributes of a particle set that the case reader checks.
struct ParticleSetHeader {
  double spacing = 0.0;  ///< m, the lattice spacing it was filled at; 0 for a mesh fill
};

/// Reads the header of the particle set at path. Throws std::runtime_error, with the path, when
/// the file is not a Shard particle set or is of another format version.
ParticleSetHeader read_particle_set_header(const std::filesystem::path& path);

}  // namespace shard
