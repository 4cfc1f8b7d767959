#pragma once
// Body-fitted particle relaxation (Zhu, Zhang & Hu 2021, "A CAD-compatible body-fitted particle
// generator for arbitrarily complex geometry and its application to wave-structure interaction",
// Comput. Phys. Commun. 258, 107276; Zhu et al., J. Hydrodyn. 33 (2021) 195): particles laid on
// a lattice inside a closed surface are moved in pseudo-time until they are distributed uniformly
// up to the surface, so that a curved body has a smooth outer layer rather than the staircase a
// lattice cut by it leaves (docs/preprocessor.md, "Relaxed fill").
//
// Every particle is pushed by a constant background pressure, the zero-order consistency residual
// of the kernel sum,
//   F_i = -2 (sum_j V_j grad_i W_ij + S(x_i)),   S(x) = int_outside grad_x W(x - y) dy,
// which vanishes where the particles are uniform up to the surface (the sum over the particles and
// the integral over the outside together are the gradient of a constant). V_j = s^3, W the
// Wendland C2 kernel (kernels/wendland_c2.hpp) at h = 1.3 s. S is the part of the kernel's support
// beyond the surface that no particle fills: without it the outer layer is sucked out onto the
// surface. The surface is the level set phi (signed_distance.hpp) on a grid of step s/2
// (level_set_grid.hpp); S is the midpoint rule over its cells, each weighted by the fraction of it
// outside at the centroid of that part, and depends on x alone, so it is integrated once at the
// nodes of a grid of step s/4 in the band near the surface and interpolated trilinearly. F_i is
// minus the gradient of sum_ij W_ij plus a potential of the surface, so the relaxation is a
// descent to a minimum: each iteration moves x_i by beta F_i, beta = min(0.2 h^2, 0.2 h / max_i
// |F_i|), so that no particle moves more than 0.2 h; a particle that leaves the body is projected
// back onto the surface along the normal, x_i - phi n_i (the paper's level-set constraint). It
// stops when the RMS of |F_i| h has fallen by the factor residual_drop, or after max_iterations.
//
// In 2D (plane strain) the same holds with the 2D kernel, s^2 and an outline for the surface.
//
// Mirror planes (a symmetry plane through the body) reflect: particles within the kernel's reach
// of a plane see their mirror images, and one that crosses it is reflected back, so that the
// relaxed part may be mirrored into the whole body.
//
// Volumes afterwards are the kernel volumes V~_i = 1 / (sum_j W_ij + int_outside W(x_i - y) dy /
// s^3) (the second term, the support beyond the surface, so that the outer layer is not given
// twice its share), scaled by V / sum_i V~_i so that they add up to the shape's exact volume V:
// the scaling keeps the body's mass exact, as every other fill does, and the kernel volumes keep a
// particle's share proportional to the room it has. Their sum's error against V is reported.

#include <span>
#include <vector>

#include "shard/preprocessor/relaxation_report.hpp"
#include "shard/preprocessor/signed_distance.hpp"

namespace shard {

/// A plane the relaxation mirrors particles in: the modelled side is (x - point) . normal > 0.
struct MirrorPlane {
  Vec<3> point;
  Vec<3> normal;  ///< unit
};

struct RelaxationOptions {
  double smoothing_ratio = 1.3;  ///< h / s
  int max_iterations = 400;
  double residual_drop = 0.01;  ///< stop when the residual is this fraction of the lattice's
  /// The surface term S in the force (off only to show what it does: without it
  /// the outer layer drifts out onto the surface).
  bool surface_term = true;
  /// Mutually perpendicular planes (at most three), or none. In 2D, lines: the planes' first two
  /// components (their normals must lie in the plane, normal z = 0), at most two.
  std::vector<MirrorPlane> mirrors;
};

/// The outer layer's distance from the surface (relaxation_report.hpp); spacing s > 0.
SurfaceError surface_error(std::span<const Vec<3>> x, double spacing,
                           const SignedDistance& surface);
/// The same for a planar body's outline layer.
SurfaceError surface_error(std::span<const Vec<2>> x, double spacing,
                           const PlanarSignedDistance& outline);

/// Relaxes the particles x (inside the surface, at the spacing s of the lattice they were laid
/// on) in place as the file comment says, and sets volume to their volumes, adding up to
/// shape_volume (that of the part on the modelled side of the mirrors). The report's
/// surface_before is x's on entry. Threaded with OpenMP over the particles; the work arrays are
/// allocated once. Throws std::invalid_argument for no particles, s <= 0, shape_volume <= 0, or
/// mirrors that are not perpendicular unit planes.
RelaxationReport relax_particles(std::vector<Vec<3>>& x, std::vector<double>& volume,
                                 double spacing, double shape_volume, const SignedDistance& surface,
                                 const RelaxationOptions& options = {});

/// The planar (plane-strain) relaxation: the same in 2D, with the 2D Wendland C2 kernel
/// (normalisation 7 / (4 pi h^2)), V_j = s^2, and S the kernel's integral over the outside of the
/// outline, on a level-set grid of step s/2 (level_set_grid.hpp in 2D); the areas add up to
/// shape_area. Throws as the 3D relaxation does, and for a mirror whose normal leaves the plane.
RelaxationReport relax_particles(std::vector<Vec<2>>& x, std::vector<double>& area, double spacing,
                                 double shape_area, const PlanarSignedDistance& outline,
                                 const RelaxationOptions& options = {});

}  // namespace shard
