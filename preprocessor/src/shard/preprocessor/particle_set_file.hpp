#pragma once
// A particle set file (HDF5): the particles `shard fill` makes from a geometry file, with their
// volumes and how they were made. Layout in docs/preprocessor.md ("Particle set files").

#include <cstdint>
#include <filesystem>
#include <string>

#include "shard/case/particle_set_header.hpp"
#include "shard/preprocessor/shape_fill.hpp"

namespace shard {

/// How a particle set was made, stored as attributes of the file's root group.
struct ParticleSetInfo {
  std::string source;         ///< the geometry file
  std::string method;         ///< "lattice", "hcp" or "mesh"
  double scale = 1.0;         ///< m per file unit
  std::string volume_source;  ///< where shape_volume comes from (to_string(VolumeSource))
};

/// Writes the fill to path (through a temporary file renamed into place, so a crash never leaves a
/// half-written set under the name). Throws std::runtime_error if the file exists and overwrite is
/// false, or if HDF5 fails.
void write_particle_set(const std::filesystem::path& path, const ShapeFill& fill,
                        const ParticleSetInfo& info, bool overwrite);

/// Reads positions, volumes and the volume attributes back. Throws std::runtime_error when the
/// file is not a particle set of a known version (read_particle_set_header,
/// case/particle_set_header.hpp) or is inconsistent.
ShapeFill read_particle_set(const std::filesystem::path& path, ParticleSetInfo* info = nullptr);

}  // namespace shard
