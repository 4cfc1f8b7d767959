#include "shard/preprocessor/polar_fill.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace shard {

namespace {

using std::numbers::pi;

/// The particle count m >= 1 that makes the arc spacing 2 pi r / m closest to spacing.
long ring_count(double radius, double spacing) {
  const double circumference = 2.0 * pi * radius;
  const long below = std::max(1L, static_cast<long>(std::floor(circumference / spacing)));
  const long above = below + 1;
  const double error_below = std::abs(circumference / static_cast<double>(below) - spacing);
  const double error_above = std::abs(circumference / static_cast<double>(above) - spacing);
  return error_above < error_below ? above : below;
}

/// Refuses a fill that would hold more particles than one fill makes (lattice_points.hpp).
void refuse_too_many(const std::string& shape, double estimate, double spacing) {
  if (estimate > kMaxLatticePoints)
    throw std::invalid_argument(shape + ": spacing " + std::to_string(spacing) + " m gives about " +
                                std::to_string(estimate) +
                                " particles, more than this build fills at once (" +
                                std::to_string(kMaxLatticePoints) + "): use a larger spacing");
}

/// Two unit vectors that make a right-handed orthonormal frame (e1, e2, axis) with the unit axis:
/// e1 is the coordinate axis least aligned with it, made orthogonal (x and y for the z axis).
std::pair<Vec<3>, Vec<3>> cross_section_frame(const Vec<3>& axis) {
  int least = 0;
  for (int d = 1; d < 3; ++d)
    if (std::abs(axis[d]) < std::abs(axis[least])) least = d;
  Vec<3> e1 = Vec<3>::Unit(least);
  e1 = (e1 - e1.dot(axis) * axis).normalized();
  return {e1, axis.cross(e1)};
}

}  // namespace

std::vector<PolarRing> polar_rings(double inner, double outer, double spacing) {
  if (!(spacing > 0.0)) throw std::invalid_argument("polar_rings: spacing must be > 0");
  if (!(inner >= 0.0 && outer > inner))
    throw std::invalid_argument("polar_rings: radii must satisfy 0 <= inner < outer");
  const double width = outer - inner;
  const long n = std::max(1L, std::lround(width / spacing));
  const double dr = width / static_cast<double>(n);
  std::vector<PolarRing> rings;
  rings.reserve(static_cast<std::size_t>(n));
  for (long k = 0; k < n; ++k) {
    PolarRing ring;
    ring.radius = inner + (static_cast<double>(k) + 0.5) * dr;
    ring.count = ring_count(ring.radius, spacing);
    ring.phase = k % 2 == 1 ? pi / static_cast<double>(ring.count) : 0.0;
    rings.push_back(ring);
  }
  return rings;
}

namespace {

/// A point of a polar cross-section about the origin, with its share of the ring's area.
struct RingPoint {
  Vec<2> x;     ///< m
  double area;  ///< m^2: 2 pi r_k dr / m_k
};

/// The points of the rings of polar_rings(inner, outer, spacing) about the origin.
std::vector<RingPoint> ring_points(double inner, double outer, double spacing) {
  const std::vector<PolarRing> rings = polar_rings(inner, outer, spacing);
  const double dr = (outer - inner) / static_cast<double>(rings.size());
  std::vector<RingPoint> points;
  for (const PolarRing& ring : rings) {
    const double area = 2.0 * pi * ring.radius * dr / static_cast<double>(ring.count);
    for (long i = 0; i < ring.count; ++i) {
      const double theta =
          ring.phase + 2.0 * pi * static_cast<double>(i) / static_cast<double>(ring.count);
      points.push_back({ring.radius * Vec<2>(std::cos(theta), std::sin(theta)), area});
    }
  }
  return points;
}

}  // namespace

PrimitiveFill<2> fill_polar(const DiscShape& disc, double spacing) {
  if (!(spacing > 0.0)) throw std::invalid_argument(disc.describe() + ": spacing must be > 0");
  refuse_too_many(disc.describe(), disc.volume() / (spacing * spacing), spacing);
  PrimitiveFill<2> fill;
  std::vector<double> shares;
  for (const RingPoint& point : ring_points(disc.inner_radius, disc.radius, spacing)) {
    fill.x.push_back(disc.centre + point.x);
    shares.push_back(point.area);
  }
  fill.shape_volume = disc.volume();
  fill.raw_volume = static_cast<double>(fill.x.size()) * spacing * spacing;
  settle_volumes(fill, std::move(shares), disc.describe(), spacing);
  return fill;
}

PrimitiveFill<3> fill_polar(const CylinderShape& cylinder, double spacing) {
  if (!(spacing > 0.0)) throw std::invalid_argument(cylinder.describe() + ": spacing must be > 0");
  refuse_too_many(cylinder.describe(), cylinder.volume() / (spacing * spacing * spacing), spacing);
  const std::vector<RingPoint> section =
      ring_points(cylinder.inner_radius, cylinder.radius, spacing);
  const long layers = std::max(1L, std::lround(cylinder.length / spacing));
  const double dz = cylinder.length / static_cast<double>(layers);
  const auto [e1, e2] = cross_section_frame(cylinder.axis);
  PrimitiveFill<3> fill;
  std::vector<double> shares;
  fill.x.reserve(section.size() * static_cast<std::size_t>(layers));
  for (long j = 0; j < layers; ++j) {
    const Vec<3> layer_centre = cylinder.base + (static_cast<double>(j) + 0.5) * dz * cylinder.axis;
    for (const RingPoint& point : section) {
      fill.x.push_back(layer_centre + point.x[0] * e1 + point.x[1] * e2);
      shares.push_back(point.area * dz);
    }
  }
  fill.shape_volume = cylinder.volume();
  fill.raw_volume = static_cast<double>(fill.x.size()) * spacing * spacing * spacing;
  settle_volumes(fill, std::move(shares), cylinder.describe(), spacing);
  return fill;
}

namespace {

/// The even count >= 2 closest to x.
long nearest_even(double x) {
  return std::max(2L, 2 * std::lround(0.5 * x));
}

/// The multiple of 4 (at least 4) closest to x.
long nearest_multiple_of_four(double x) {
  return std::max(4L, 4 * std::lround(0.25 * x));
}

}  // namespace

PrimitiveFill<3> fill_polar(const SphereShape& sphere, double spacing) {
  if (!(spacing > 0.0)) throw std::invalid_argument(sphere.describe() + ": spacing must be > 0");
  refuse_too_many(sphere.describe(), sphere.volume() / (spacing * spacing * spacing), spacing);
  const double inner = sphere.inner_radius, outer = sphere.radius;
  const long shells = std::max(1L, std::lround((outer - inner) / spacing));
  const double dr = (outer - inner) / static_cast<double>(shells);
  PrimitiveFill<3> fill;
  std::vector<double> shares;
  long k = 0;
  if (inner == 0.0) {
    // The ball of radius dr at the centre: one particle at the centroid of each octant, 3/8 dr
    // from the three planes (a shell at dr/2 would put its particles a quarter spacing from them).
    const double c = 0.375 * dr, share = pi * dr * dr * dr / 6.0;
    for (const double sx : {-1.0, 1.0})
      for (const double sy : {-1.0, 1.0})
        for (const double sz : {-1.0, 1.0}) {
          fill.x.push_back(sphere.centre + c * Vec<3>(sx, sy, sz));
          shares.push_back(share);
        }
    k = 1;
  }
  for (; k < shells; ++k) {
    const double r = inner + (static_cast<double>(k) + 0.5) * dr;
    const double r_in = inner + static_cast<double>(k) * dr, r_out = r_in + dr;
    const double shell_cubes = (r_out * r_out * r_out - r_in * r_in * r_in) / 3.0;
    const long bands = nearest_even(pi * r / spacing);
    const double dtheta = pi / static_cast<double>(bands);
    for (long j = 0; j < bands; ++j) {
      const double theta = (static_cast<double>(j) + 0.5) * dtheta;
      const long count = nearest_multiple_of_four(2.0 * pi * r * std::sin(theta) / spacing);
      const double band = 2.0 * pi * shell_cubes *
                          (std::cos(theta - 0.5 * dtheta) - std::cos(theta + 0.5 * dtheta));
      const double share = band / static_cast<double>(count);
      const double z = r * std::cos(theta), ring = r * std::sin(theta);
      for (long i = 0; i < count; ++i) {
        const double phi = (static_cast<double>(i) + 0.5) * 2.0 * pi / static_cast<double>(count);
        fill.x.push_back(sphere.centre + Vec<3>(ring * std::cos(phi), ring * std::sin(phi), z));
        shares.push_back(share);
      }
    }
  }
  fill.shape_volume = sphere.volume();
  fill.raw_volume = static_cast<double>(fill.x.size()) * spacing * spacing * spacing;
  settle_volumes(fill, std::move(shares), sphere.describe(), spacing);
  return fill;
}

}  // namespace shard
