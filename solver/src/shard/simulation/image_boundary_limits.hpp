#pragma once
// What the image particles of symmetry planes and periodic boundaries
// (boundaries/image_particles.hpp, boundaries/boundary_images.hpp) cannot serve yet, each with
// its one reason. The case reader refuses a case at the key that asks for it (case/case_reader.cpp)
// and the Simulation a model built in code (simulation.cpp), with the same text.
//   - Total-lagrangian SPH with a periodic boundary: it takes the images of its reference
//     configuration itself (formulations/total_lagrangian.hpp), but a particle that leaves the
//     periodic cell is wrapped back by a period, which its deformation gradient would take as a
//     stretch.
//   - Stress-point SPH in 1D with a symmetry plane: its velocity and stress particles alternate
//     half a spacing apart, so no plane lies between two layers of particles of one kind.
//   - Bonds (pair damage, and the bonds that particle-level damage keeps for its fragments):
//     they would join real particles to images, which are picked again at every rebuild.

#include <optional>
#include <string>

#include "shard/formulations/formulation_kind.hpp"

namespace shard {

/// Which part of a model image boundaries cannot serve.
enum class ImageBoundaryConflict {
  formulation,  ///< the formulation (in this dimension)
  bonds,        ///< the materials' damage
};

/// Which image boundaries the limit is about.
enum class ImageBoundaryCause {
  symmetry_plane,
  periodic,
  any,  ///< the first of either
};

struct ImageBoundaryLimit {
  ImageBoundaryConflict conflict;
  ImageBoundaryCause cause;
  std::string reason;  ///< why, and what to do instead; begins in lower case
};

/// The first limit that a model with `symmetry_planes` and `periodic` boundaries of `formulation`
/// in `dimension` D, whose materials keep `bonds`, runs into; none when it has no image
/// boundaries or none applies.
inline std::optional<ImageBoundaryLimit> image_boundary_limit(FormulationKind formulation,
                                                              int dimension, bool symmetry_planes,
                                                              bool periodic, bool bonds) {
  if (!symmetry_planes && !periodic) return std::nullopt;
  if (formulation == FormulationKind::total_lagrangian && periodic)
    return ImageBoundaryLimit{
        ImageBoundaryConflict::formulation, ImageBoundaryCause::periodic,
        "a particle that leaves the cell comes back a period away, which its "
        "deformation gradient would take as a stretch; not supported yet (symmetry planes are); "
        "use \"standard\", \"cnsph\", \"moving-referential\" or \"stress-point\""};
  if (formulation == FormulationKind::stress_point && dimension == 1 && symmetry_planes)
    return ImageBoundaryLimit{ImageBoundaryConflict::formulation,
                              ImageBoundaryCause::symmetry_plane,
                              "its nodes and stress particles alternate half a spacing apart, so "
                              "no plane lies between two layers of particles; model the whole bar"};
  if (bonds)
    return ImageBoundaryLimit{ImageBoundaryConflict::bonds, ImageBoundaryCause::any,
                              "its image particles would be joined to the real ones by bonds; "
                              "not supported yet"};
  return std::nullopt;
}

}  // namespace shard
