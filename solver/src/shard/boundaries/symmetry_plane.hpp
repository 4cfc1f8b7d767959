#pragma once
// A symmetry plane: the model is the half of a symmetric problem on the side the normal points
// to. The particles within reach of the plane are mirrored across it (boundaries/
// image_particles.hpp), so that the SPH sums of the particles next to it are those of the whole
// symmetric problem (ghost or image particles: Libersky, Petschek, Carney, Hipp & Allahdadi
// 1993, J. Comput. Phys. 109, 67; Randles & Libersky 1996, Comput. Methods Appl. Mech. Eng. 139,
// 375, section 3.3). The reflection R = I - 2 n n^T maps a point x to x - 2 ((x - x0) . n) n,
// a vector u to R u and a tensor A to R A R (R is symmetric and its own inverse).

#include "shard/core/tensor_types.hpp"

namespace shard {

template <int Dim>
struct SymmetryPlane {
  Vec<Dim> point = Vec<Dim>::Zero();    ///< m, a point of the plane
  Vec<Dim> normal = Vec<Dim>::Unit(0);  ///< unit normal, towards the modelled half

  /// Signed distance of x from the plane (m): positive on the modelled side.
  double distance(const Vec<Dim>& x) const { return (x - point).dot(normal); }
  Vec<Dim> mirror_point(const Vec<Dim>& x) const { return x - 2.0 * distance(x) * normal; }
  Vec<Dim> mirror_vector(const Vec<Dim>& u) const { return u - 2.0 * u.dot(normal) * normal; }
  Mat<Dim> reflection() const { return Mat<Dim>::Identity() - 2.0 * normal * normal.transpose(); }
  Mat<Dim> mirror_tensor(const Mat<Dim>& a) const {
    const Mat<Dim> r = reflection();
    return r * a * r;
  }
};

}  // namespace shard
