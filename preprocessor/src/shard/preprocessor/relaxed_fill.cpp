#include "shard/preprocessor/relaxed_fill.hpp"

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "shard/preprocessor/clipped_volume.hpp"
#include "shard/preprocessor/fill_resolution.hpp"
#include "shard/preprocessor/lattice_points.hpp"
#include "shard/preprocessor/outline_distance.hpp"
#include "shard/preprocessor/planar_inside_test.hpp"
#include "shard/preprocessor/primitive_distance.hpp"
#include "shard/preprocessor/surface_distance.hpp"
#include "shard/preprocessor/surface_inside_test.hpp"

namespace shard {

namespace {

/// The mirrors' normals completed to an orthonormal frame of Dim directions: the normals first
/// (in 2D their first two components), then with one mirror in 3D the coordinate direction most
/// nearly perpendicular to it, made perpendicular, and the cross product of the first two; with
/// one mirror in 2D the normal turned by a right angle.
template <int Dim>
std::array<Vec<Dim>, Dim> mirror_frame(const std::vector<MirrorPlane>& mirrors) {
  std::array<Vec<Dim>, Dim> e;
  for (std::size_t d = 0; d < mirrors.size(); ++d)
    e[d] = mirrors[d].normal.head<Dim>();
  if constexpr (Dim == 3) {
    if (mirrors.size() == 1) {
      int least = 0;
      e[0].cwiseAbs().minCoeff(&least);
      e[1] = (Vec<3>::Unit(least) - e[0][least] * e[0]).normalized();
    }
    if (mirrors.size() < 3) e[2] = e[0].cross(e[1]);
  } else {
    if (mirrors.size() == 1) e[1] = Vec<2>(-e[0][1], e[0][0]);
  }
  return e;
}

/// The cubic (2D: square) lattice on the modelled side of the mirrors, in their frame
/// (mirror_frame) about the point o common to them nearest the centre of the vertices' box: at
/// o + s (i + 1/2) e_d along a mirror's normal (i >= 0, up to the vertices' extent), and along the
/// other directions round(extent / s) points centred on the vertices' extent, as lattice_points
/// lays them. The candidates the caller's inside test keeps; `what` names the shape in messages.
template <int Dim>
std::vector<Vec<Dim>> modelled_side_lattice(std::span<const Vec<Dim>> vertices, double spacing,
                                            const std::vector<MirrorPlane>& mirrors,
                                            const std::string& what) {
  if (!(spacing > 0.0)) throw std::invalid_argument("fill_relaxed: spacing must be > 0");
  if (mirrors.size() > static_cast<std::size_t>(Dim))
    throw std::invalid_argument(what + ": at most " + std::to_string(Dim) + " mirrors in " +
                                std::to_string(Dim) + "D");
  Vec<Dim> box_min = vertices.front(), box_max = box_min;
  for (const Vec<Dim>& v : vertices) {
    box_min = box_min.cwiseMin(v);
    box_max = box_max.cwiseMax(v);
  }
  Vec<3> centre = Vec<3>::Zero();
  centre.head<Dim>() = 0.5 * (box_min + box_max);
  const Vec<Dim> o = common_point(mirrors, centre).head<Dim>();
  const std::array<Vec<Dim>, Dim> e = mirror_frame<Dim>(mirrors);
  std::array<double, Dim> lo, hi;
  lo.fill(std::numeric_limits<double>::infinity());
  hi.fill(-std::numeric_limits<double>::infinity());
  for (const Vec<Dim>& v : vertices)
    for (int d = 0; d < Dim; ++d) {
      lo[d] = std::min(lo[d], (v - o).dot(e[d]));
      hi[d] = std::max(hi[d], (v - o).dot(e[d]));
    }
  std::array<long, Dim> count;
  std::array<double, Dim> first;  // the first point's coordinate along e_d
  double points = 1.0;
  for (int d = 0; d < Dim; ++d) {
    if (d < static_cast<int>(mirrors.size())) {
      count[d] = hi[d] > 0.0 ? static_cast<long>(std::ceil(hi[d] / spacing)) : 0;
      first[d] = 0.5 * spacing;
    } else {
      count[d] = std::max(1L, std::lround((hi[d] - lo[d]) / spacing));
      first[d] = 0.5 * (lo[d] + hi[d]) - 0.5 * static_cast<double>(count[d] - 1) * spacing;
    }
    points *= static_cast<double>(count[d]);
  }
  if (points > kMaxLatticePoints)
    throw std::invalid_argument(what + ": spacing " + std::to_string(spacing) +
                                " m would make more than 2e9 lattice points");
  std::vector<Vec<Dim>> candidates;
  candidates.reserve(static_cast<std::size_t>(points));
  // The last direction fastest (for 3D: i, then j, then k innermost).
  std::array<long, Dim> index{};
  for (long n = 0; n < static_cast<long>(points); ++n) {
    long rest = n;
    for (int d = Dim - 1; d >= 0; --d) {
      index[d] = rest % count[d];
      rest /= count[d];
    }
    Vec<Dim> x = o;
    for (int d = 0; d < Dim; ++d)
      x += (first[d] + spacing * static_cast<double>(index[d])) * e[d];
    candidates.push_back(x);
  }
  return candidates;
}

/// Refuses a fill on mirrors that keeps no point or no volume (area) on the modelled side.
void refuse_empty_side(const std::string& what, double spacing, std::size_t points, double part) {
  if (points == 0 || !(part > 0.0))
    throw std::invalid_argument(what + ": no lattice point at spacing " + std::to_string(spacing) +
                                " m falls inside the shape on the modelled side of the symmetry "
                                "planes: use a smaller spacing, or check the planes");
}

/// The cubic lattice on the mirrors' modelled side (modelled_side_lattice) inside the surface
/// (SurfaceInsideTest), its volume that side's.
ShapeFill mirrored_lattice(const Geometry& geometry, double spacing,
                           const std::vector<MirrorPlane>& mirrors) {
  const std::string what = geometry.file.string();
  const std::vector<Vec<3>> candidates =
      modelled_side_lattice<3>(geometry.surface.vertices, spacing, mirrors, what);
  const std::vector<std::uint8_t> inside = SurfaceInsideTest(geometry.surface).classify(candidates);
  ShapeFill fill;
  fill.spacing = spacing;
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (inside[i]) fill.x.push_back(candidates[i]);
  // The modelled part's volume: the clipped surface's, scaled as the whole's is (for CAD, the
  // exact solid's volume over its tessellation's).
  fill.shape_volume = clipped_volume(geometry.surface, mirrors) *
                      (geometry.volume / enclosed_volume(geometry.surface));
  refuse_empty_side(what, spacing, fill.x.size(), fill.shape_volume);
  fill.raw_volume = static_cast<double>(fill.x.size()) * spacing * spacing * spacing;
  refuse_unresolved_fill(what, spacing, fill.x.size(), fill.raw_volume, fill.shape_volume, "volume",
                         "is it in metres, and the scale right?");
  return fill;
}

}  // namespace

ShapeFill fill_relaxed(const Geometry& geometry, double spacing, const RelaxationOptions& options) {
  ShapeFill fill = options.mirrors.empty() ? fill_lattice(geometry, LatticeType::cubic, spacing)
                                           : mirrored_lattice(geometry, spacing, options.mirrors);
  const SurfaceDistance surface(geometry.surface);
  fill.relaxation =
      relax_particles(fill.x, fill.volume, spacing, fill.shape_volume, surface, options);
  fill.raw_volume = fill.relaxation->kernel_volume;
  return fill;
}

AreaFill fill_relaxed(const PlanarShape& shape, double spacing, const RelaxationOptions& options) {
  const std::string what = shape.file.string();
  PlanarOutline outline;
  try {
    outline = outline_of(shape.mesh);
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument(what + ": " + error.what());
  }
  AreaFill fill;
  if (options.mirrors.empty()) {
    fill = fill_area_lattice(shape, LatticeType::cubic, spacing);
  } else {
    const std::vector<Vec<2>> candidates =
        modelled_side_lattice<2>(shape.mesh.nodes, spacing, options.mirrors, what);
    const std::vector<std::uint8_t> inside =
        classify_inside(boundary_edges(shape.mesh), candidates);
    for (std::size_t i = 0; i < candidates.size(); ++i)
      if (inside[i]) fill.x.push_back(candidates[i]);
    // The modelled part's area: the clipped outline's, scaled as the whole's is (for CAD, the
    // exact face's area over its mesh's).
    fill.shape_area =
        clipped_area(outline, options.mirrors) * (shape.area / enclosed_area(outline));
    refuse_empty_side(what, spacing, fill.x.size(), fill.shape_area);
    fill.raw_area = static_cast<double>(fill.x.size()) * spacing * spacing;
    refuse_unresolved_fill(what, spacing, fill.x.size(), fill.raw_area, fill.shape_area, "area",
                           "is it in metres, and the scale right?");
  }
  const OutlineDistance distance(outline);
  fill.relaxation = relax_particles(fill.x, fill.area, spacing, fill.shape_area, distance, options);
  fill.raw_area = fill.relaxation->kernel_volume;
  return fill;
}

namespace {

/// The frame a primitive's piece is relaxed in and mirrored about: the centre and Dim
/// orthonormal directions; the piece is the part at (x - centre) . e_d > 0 for every d, the
/// mirrors the planes (2D: lines) through the centre normal to e_d.
template <int Dim>
struct MirrorFrame {
  Vec<Dim> centre;
  std::array<Vec<Dim>, Dim> e;
};

/// A cylinder's frame: its centre, two directions across the axis and the axis. The first is the
/// coordinate direction most nearly perpendicular to the axis, made perpendicular to it, the
/// second axis x first: for an axis along a coordinate direction the mirrors are the coordinate
/// planes through the centre, those a quarter model's symmetry planes through the axis are.
MirrorFrame<3> cylinder_frame(const CylinderShape& cylinder) {
  const Vec<3>& a = cylinder.axis;
  int least = 0;
  a.cwiseAbs().minCoeff(&least);
  const Vec<3> e0 = (Vec<3>::Unit(least) - a[least] * a).normalized();
  return {cylinder.centre(), {e0, a.cross(e0), a}};
}

/// A point of the plane as a MirrorPlane's (z = 0).
Vec<3> embed(const Vec<2>& x) {
  return {x[0], x[1], 0.0};
}
Vec<3> embed(const Vec<3>& x) {
  return x;
}

/// The piece of shape on the positive side of the frame's Dim planes, on the cubic (2D: square)
/// lattice at centre + s sum_d (i_d + 1/2) e_d (per_side[d] points along e_d, those the shape
/// contains), relaxed in surface with the planes as mirrors and mirrored into the other 2^Dim - 1
/// pieces. Each particle's image about a plane is a particle, with its volume. Throws
/// std::invalid_argument for spacing <= 0, too many points, or a spacing that does not resolve
/// the shape (fill_resolution.hpp).
template <int Dim, class Shape>
PrimitiveFill<Dim> relax_piece(const Shape& shape, const MirrorFrame<Dim>& frame,
                               const Vec<Dim>& extent, const BasicSignedDistance<Dim>& surface,
                               double spacing, const RelaxationOptions& options) {
  constexpr int pieces = 1 << Dim;
  if (!(spacing > 0.0)) throw std::invalid_argument(shape.describe() + ": spacing must be > 0");
  const Vec<Dim> per_side = (extent / spacing).array().ceil();
  if (per_side.prod() > kMaxLatticePoints / pieces)
    throw std::invalid_argument(shape.describe() + ": spacing " + std::to_string(spacing) +
                                " m would make more than 2e9 lattice points");
  const auto count = static_cast<long>(per_side.prod());
  std::vector<Vec<Dim>> piece;
  for (long n = 0; n < count; ++n) {
    // The last direction fastest: for 3D, i, then j, then k innermost.
    long rest = n;
    std::array<long, Dim> index;
    for (int d = Dim - 1; d >= 0; --d) {
      const auto side = static_cast<long>(per_side[d]);
      index[d] = rest % side;
      rest /= side;
    }
    Vec<Dim> offset = Vec<Dim>::Zero();
    for (int d = 0; d < Dim; ++d)
      offset += (static_cast<double>(index[d]) + 0.5) * frame.e[d];
    const Vec<Dim> x = frame.centre + spacing * offset;
    if (shape.contains(x)) piece.push_back(x);
  }
  PrimitiveFill<Dim> fill;
  fill.shape_volume = shape.volume();
  const double cell = std::pow(spacing, static_cast<double>(Dim));
  fill.raw_volume = pieces * static_cast<double>(piece.size()) * cell;
  if (piece.empty())
    throw std::invalid_argument(shape.describe() + ": no lattice point at spacing " +
                                std::to_string(spacing) +
                                " m falls inside the shape: use a smaller spacing");
  refuse_unresolved_fill(shape.describe(), spacing, pieces * piece.size(), fill.raw_volume,
                         fill.shape_volume, Dim == 2 ? "area" : "volume", "is it in metres?");

  RelaxationOptions piece_options = options;
  piece_options.mirrors.clear();
  for (int d = 0; d < Dim; ++d)
    piece_options.mirrors.push_back({embed(frame.centre), embed(frame.e[d])});
  std::vector<double> volume;
  RelaxationReport report =
      relax_particles(piece, volume, spacing, fill.shape_volume / pieces, surface, piece_options);
  report.kernel_volume *= pieces;
  fill.x.reserve(pieces * piece.size());
  fill.volume.reserve(pieces * piece.size());
  for (int sign = 0; sign < pieces; ++sign) {
    for (std::size_t i = 0; i < piece.size(); ++i) {
      const Vec<Dim> d = piece[i] - frame.centre;
      Vec<Dim> image = frame.centre;
      for (int a = 0; a < Dim; ++a)
        image += (((sign >> a) & 1 ? -1.0 : 1.0) * d.dot(frame.e[a])) * frame.e[a];
      fill.x.push_back(image);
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
  const MirrorFrame<3> frame{sphere.centre, {Vec<3>::UnitX(), Vec<3>::UnitY(), Vec<3>::UnitZ()}};
  return relax_piece<3>(sphere, frame, Vec<3>::Constant(sphere.radius), SphereDistance(sphere),
                        spacing, options);
}

PrimitiveFill<3> fill_relaxed(const CylinderShape& cylinder, double spacing,
                              const RelaxationOptions& options) {
  return relax_piece<3>(cylinder, cylinder_frame(cylinder),
                        Vec<3>(cylinder.radius, cylinder.radius, 0.5 * cylinder.length),
                        CylinderDistance(cylinder), spacing, options);
}

PrimitiveFill<2> fill_relaxed(const DiscShape& disc, double spacing,
                              const RelaxationOptions& options) {
  const MirrorFrame<2> frame{disc.centre, {Vec<2>::UnitX(), Vec<2>::UnitY()}};
  return relax_piece<2>(disc, frame, Vec<2>::Constant(disc.radius), DiscDistance(disc), spacing,
                        options);
}

}  // namespace shard
