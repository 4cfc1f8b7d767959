#pragma once
// Where a shape goes: its file's units (a scale factor), an orientation and a position. A point x
// of the file becomes x' = R (scale x) + translate, with R = Rz(gamma) Ry(beta) Rx(alpha) for
// rotate_deg = (alpha, beta, gamma): rotations about the fixed x, y and z axes, in that order.

#include <array>

#include "shard/core/tensor_types.hpp"
#include "shard/preprocessor/triangle_surface.hpp"
#include "shard/preprocessor/volume_mesh.hpp"

namespace shard {

struct Placement {
  double scale = 1.0;                         ///< metres per file unit (0.001 for millimetres)
  std::array<double, 3> rotate_deg{0, 0, 0};  ///< degrees about x, then y, then z
  std::array<double, 3> translate{0, 0, 0};   ///< m, applied last

  /// R = Rz Ry Rx.
  Mat<3> rotation() const;
  /// x' = R (scale x) + translate.
  Vec<3> apply(const Vec<3>& x) const;
};

/// Applies the placement to every vertex; throws std::invalid_argument unless scale > 0.
void place(TriangleSurface& surface, const Placement& placement);
/// Applies the placement to every node; throws std::invalid_argument unless scale > 0.
void place(VolumeMesh& mesh, const Placement& placement);

}  // namespace shard
