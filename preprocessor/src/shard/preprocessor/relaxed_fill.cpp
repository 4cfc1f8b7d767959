#include "shard/preprocessor/relaxed_fill.hpp"

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "shard/preprocessor/fill_resolution.hpp"
#include "shard/preprocessor/lattice_points.hpp"
#include "shard/preprocessor/primitive_distance.hpp"
#include "shard/preprocessor/surface_distance.hpp"

namespace shard {

ShapeFill fill_relaxed(const Geometry& geometry, double spacing, const RelaxationOptions& options) {
  ShapeFill fill = fill_lattice(geometry, LatticeType::cubic, spacing);
  const SurfaceDistance surface(geometry.surface);
  fill.relaxation =
      relax_particles(fill.x, fill.volume, spacing, fill.shape_volume, surface, options);
  fill.raw_volume = fill.relaxation->kernel_volume;
  return fill;
}

namespace {

/// The frame a primitive's piece is relaxed in and mirrored about: the centre and three
/// orthonormal directions; the piece is the part at (x - centre) . e_d > 0 for every d, the
/// mirrors the planes through the centre normal to e_d.
struct MirrorFrame {
  Vec<3> centre;
  std::array<Vec<3>, 3> e;
};

/// A cylinder's frame: its centre, two directions across the axis and the axis. The first is the
/// coordinate direction most nearly perpendicular to the axis, made perpendicular to it, the
/// second axis x first: for an axis along a coordinate direction the mirrors are the coordinate
/// planes through the centre, those a quarter model's symmetry planes through the axis are.
MirrorFrame cylinder_frame(const CylinderShape& cylinder) {
  const Vec<3>& a = cylinder.axis;
  int least = 0;
  a.cwiseAbs().minCoeff(&least);
  const Vec<3> e0 = (Vec<3>::Unit(least) - a[least] * a).normalized();
  return {cylinder.centre(), {e0, a.cross(e0), a}};
}

/// The piece of shape on the positive side of the frame's three planes, on the cubic lattice
/// at centre + s ((i + 1/2) e_0 + (j + 1/2) e_1 + (k + 1/2) e_2) (per_side[d] points along e_d,
/// those the shape contains), relaxed in surface with the three planes as mirrors and mirrored
/// into the other seven pieces. Each particle's image about a plane is a particle, with its
/// volume. Throws std::invalid_argument for spacing <= 0, too many points, or a spacing that does
/// not resolve the shape (fill_resolution.hpp).
template <class Shape>
PrimitiveFill<3> relax_eighth(const Shape& shape, const MirrorFrame& frame, const Vec<3>& extent,
                              const SignedDistance& surface, double spacing,
                              const RelaxationOptions& options) {
  if (!(spacing > 0.0)) throw std::invalid_argument(shape.describe() + ": spacing must be > 0");
  const Vec<3> per_side = (extent / spacing).array().ceil();
  if (per_side.prod() > kMaxLatticePoints / 8.0)
    throw std::invalid_argument(shape.describe() + ": spacing " + std::to_string(spacing) +
                                " m would make more than 2e9 lattice points");
  const auto [ni, nj, nk] =
      std::array<long, 3>{static_cast<long>(per_side[0]), static_cast<long>(per_side[1]),
                          static_cast<long>(per_side[2])};
  std::vector<Vec<3>> piece;
  for (long i = 0; i < ni; ++i)
    for (long j = 0; j < nj; ++j)
      for (long k = 0; k < nk; ++k) {
        const Vec<3> x = frame.centre + spacing * ((i + 0.5) * frame.e[0] + (j + 0.5) * frame.e[1] +
                                                   (k + 0.5) * frame.e[2]);
        if (shape.contains(x)) piece.push_back(x);
      }
  PrimitiveFill<3> fill;
  fill.shape_volume = shape.volume();
  fill.raw_volume = 8.0 * static_cast<double>(piece.size()) * spacing * spacing * spacing;
  if (piece.empty())
    throw std::invalid_argument(shape.describe() + ": no lattice point at spacing " +
                                std::to_string(spacing) +
                                " m falls inside the shape: use a smaller spacing");
  refuse_unresolved_fill(shape.describe(), spacing, 8 * piece.size(), fill.raw_volume,
                         fill.shape_volume, "volume", "is it in metres?");

  RelaxationOptions piece_options = options;
  piece_options.mirrors = {
      {frame.centre, frame.e[0]}, {frame.centre, frame.e[1]}, {frame.centre, frame.e[2]}};
  std::vector<double> volume;
  RelaxationReport report =
      relax_particles(piece, volume, spacing, fill.shape_volume / 8.0, surface, piece_options);
  report.kernel_volume *= 8.0;
  fill.x.reserve(8 * piece.size());
  fill.volume.reserve(8 * piece.size());
  for (int sign = 0; sign < 8; ++sign) {
    const Vec<3> mirror((sign & 1) ? -1.0 : 1.0, (sign & 2) ? -1.0 : 1.0, (sign & 4) ? -1.0 : 1.0);
    for (std::size_t i = 0; i < piece.size(); ++i) {
      const Vec<3> d = piece[i] - frame.centre;
      fill.x.push_back(frame.centre + (mirror[0] * d.dot(frame.e[0])) * frame.e[0] +
                       (mirror[1] * d.dot(frame.e[1])) * frame.e[1] +
                       (mirror[2] * d.dot(frame.e[2])) * frame.e[2]);
      fill.volume.push_back(volume[i]);
    }
  }
  fill.raw_volume = report.kernel_volume;
  fill.relaxation = report;
  return fill;
}

}  // namespace

PrimitiveFill<3> fill_relaxed(const SphereShape& sphere, double spacing,
                              const RelaxationOptions& options) {
  const MirrorFrame frame{sphere.centre, {Vec<3>::UnitX(), Vec<3>::UnitY(), Vec<3>::UnitZ()}};
  return relax_eighth(sphere, frame, Vec<3>::Constant(sphere.radius), SphereDistance(sphere),
                      spacing, options);
}

PrimitiveFill<3> fill_relaxed(const CylinderShape& cylinder, double spacing,
                              const RelaxationOptions& options) {
  return relax_eighth(cylinder, cylinder_frame(cylinder),
                      Vec<3>(cylinder.radius, cylinder.radius, 0.5 * cylinder.length),
                      CylinderDistance(cylinder), spacing, options);
}

}  // namespace shard
