#pragma once
// The polar fill of round shapes: particles on concentric rings (and, in a cylinder, in layers
// along its axis; in a sphere, on concentric shells), so that the curved free surfaces are smooth
// circles and spheres rather than the staircase a lattice cut by them leaves. Colliding rubber
// rings, Taylor bars and spheres in contact (Hertz) need that surface: a lattice sphere has a flat
// bottom layer about sqrt(R s) wide, and strikes a wall as a flat punch.

#include <vector>

#include "shard/preprocessor/primitive_fill.hpp"

namespace shard {

/// One ring of a polar fill: count particles at radius from the centre, the first at angle phase.
struct PolarRing {
  double radius = 0.0;  ///< m
  long count = 0;
  double phase = 0.0;  ///< rad
};

/// The rings that fill radii [inner, outer] at spacing s: n = max(1, round((outer - inner) / s))
/// rings at r_k = inner + (k + 1/2) dr with dr = (outer - inner) / n, each with the count m >= 1
/// of particles whose arc spacing 2 pi r_k / m is closest to s; odd rings are turned by half their
/// angular step, so that particles of neighbouring rings do not line up along radii. The arc
/// spacing is within a factor 1 +- 1 / (2 m) of s. Throws std::invalid_argument unless
/// 0 <= inner < outer and s > 0.
std::vector<PolarRing> polar_rings(double inner, double outer, double spacing);

/// A disc or annulus on the rings of polar_rings. The particle of ring k stands for its share of
/// the ring [r_k - dr/2, r_k + dr/2], 2 pi r_k dr / m_k, and these shares add up to the exact area
/// (scaled to it for the round-off). Throws std::invalid_argument for spacing <= 0, for more than
/// kMaxLatticePoints particles, and when count * spacing^2 is more than 50 % off the area
/// (fill_resolution.hpp).
PrimitiveFill<2> fill_polar(const DiscShape& disc, double spacing);

/// A cylinder or tube: the rings of its cross-section, as for a disc, in n_z = max(1, round(length
/// / s)) layers at (j + 1/2) length / n_z along the axis from the base. Volumes are the ring shares
/// times the layer thickness, adding up to the exact volume. Throws as the disc's fill does.
PrimitiveFill<3> fill_polar(const CylinderShape& cylinder, double spacing);

/// A ball or spherical shell on concentric shells: n = max(1, round((outer - inner) / s)) shells
/// at r_k = inner + (k + 1/2) dr, dr = (outer - inner) / n, so the outer surface is half a shell
/// in from the sphere's. Each shell is cut into an even number n_k >= 2 of bands of equal polar
/// angle dtheta = pi / n_k about the z axis, the even count closest to pi r_k / s; band j has a
/// ring of particles at theta_j = (j + 1/2) dtheta, as many as the multiple of 4 (at least 4)
/// closest to 2 pi r_k sin(theta_j) / s, at the azimuths (i + 1/2) 2 pi / m. So the fill is
/// mirror-symmetric about the three coordinate planes through the centre and has no particle on
/// them: a symmetry plane through the centre of a sphere lies between particles, as a quarter or
/// an eighth model needs. A ball's first shell, the ball of radius dr, is its 8 octants instead,
/// each particle at its octant's centroid, 3/8 dr from the three planes. A particle stands for its
/// share of the band, (2 pi / 3) (r_o^3 - r_i^3) (cos(theta_j - dtheta/2) - cos(theta_j +
/// dtheta/2)) / m, and these shares add up to the exact volume (scaled to it for the round-off).
/// Throws as the disc's fill does.
PrimitiveFill<3> fill_polar(const SphereShape& sphere, double spacing);

}  // namespace shard
