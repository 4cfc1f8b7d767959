#include "shard/preprocessor/shape_fill.hpp"

#include <cmath>
#include <stdexcept>

#include "shard/preprocessor/fill_resolution.hpp"
#include "shard/preprocessor/planar_inside_test.hpp"
#include "shard/preprocessor/relaxed_fill.hpp"
#include "shard/preprocessor/surface_inside_test.hpp"

namespace shard {

std::string_view to_string(FillMethod method) {
  return kFillMethodNames.name(method);
}

namespace {

/// What to check when a geometry file's fill is refused as unresolved.
constexpr std::string_view kScaleHint = "is it in metres, and the scale right?";

}  // namespace

ShapeFill fill_lattice(const Geometry& geometry, LatticeType type, double spacing) {
  if (!(spacing > 0.0)) throw std::invalid_argument("fill_lattice: spacing must be > 0");
  const auto [min, max] = bounding_box(geometry.surface);
  const std::vector<Vec<3>> candidates = lattice_points(type, min, max, spacing);
  const SurfaceInsideTest inside_test(geometry.surface);
  const std::vector<std::uint8_t> inside = inside_test.classify(candidates);

  ShapeFill fill;
  fill.spacing = spacing;
  fill.shape_volume = geometry.volume;
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (inside[i]) fill.x.push_back(candidates[i]);
  if (fill.x.empty())
    throw std::invalid_argument(geometry.file.string() + ": no lattice point at spacing " +
                                std::to_string(spacing) +
                                " m falls inside the shape: use a smaller spacing");
  const double point_volume = lattice_point_volume(type, spacing);
  fill.raw_volume = point_volume * static_cast<double>(fill.x.size());
  refuse_unresolved_fill(geometry.file.string(), spacing, fill.x.size(), fill.raw_volume,
                         fill.shape_volume, "volume", kScaleHint);
  fill.volume.assign(fill.x.size(), point_volume * (fill.shape_volume / fill.raw_volume));
  return fill;
}

ShapeFill fill_mesh(const Geometry& geometry) {
  if (!geometry.mesh)
    throw std::invalid_argument(geometry.file.string() +
                                ": a mesh fill needs a volume mesh, and this geometry has none "
                                "(a triangle surface only): use the lattice or hcp fill");
  ShapeFill fill;
  const std::vector<CellMoments> cells = cell_moments(*geometry.mesh);
  fill.x.reserve(cells.size());
  fill.volume.reserve(cells.size());
  for (std::size_t c = 0; c < cells.size(); ++c) {
    if (!(cells[c].volume > 0.0))
      throw std::invalid_argument(geometry.file.string() + ": volume-mesh cell " +
                                  std::to_string(c) + " is inverted or flat (volume " +
                                  std::to_string(cells[c].volume) + " m^3)");
    fill.x.push_back(cells[c].centroid);
    fill.volume.push_back(cells[c].volume);
    fill.raw_volume += cells[c].volume;
  }
  fill.shape_volume = geometry.volume;
  return fill;
}

ShapeFill fill_shape(const Geometry& geometry, FillMethod method, double spacing) {
  switch (method) {
    case FillMethod::lattice:
      return fill_lattice(geometry, LatticeType::cubic, spacing);
    case FillMethod::hcp:
      return fill_lattice(geometry, LatticeType::hcp, spacing);
    case FillMethod::mesh:
      return fill_mesh(geometry);
    case FillMethod::relaxed:
      return fill_relaxed(geometry, spacing);
    case FillMethod::polar:
      break;
  }
  throw std::invalid_argument("fill method '" + std::string(to_string(method)) +
                              "' fills round primitive shapes only, not geometry files");
}

AreaFill fill_area_mesh(const AreaMesh& mesh) {
  AreaFill fill;
  const std::vector<AreaMoments> cells = cell_moments(mesh);
  fill.x.reserve(cells.size());
  fill.area.reserve(cells.size());
  for (std::size_t c = 0; c < cells.size(); ++c) {
    if (cells[c].area == 0.0)
      throw std::invalid_argument("fill_area_mesh: cell " + std::to_string(c) + " has no area");
    fill.x.push_back(cells[c].centroid);
    fill.area.push_back(std::abs(cells[c].area));
    fill.raw_area += fill.area.back();
  }
  fill.shape_area = fill.raw_area;
  return fill;
}

AreaFill fill_area_lattice(const PlanarShape& shape, LatticeType type, double spacing) {
  if (!(spacing > 0.0)) throw std::invalid_argument("fill_area_lattice: spacing must be > 0");
  if (shape.mesh.nodes.empty())
    throw std::invalid_argument(shape.file.string() + ": the 2D mesh has no nodes");
  Vec<2> min = shape.mesh.nodes.front(), max = min;
  for (const Vec<2>& x : shape.mesh.nodes) {
    min = min.cwiseMin(x);
    max = max.cwiseMax(x);
  }
  const std::vector<Vec<2>> candidates = lattice_points_2d(type, min, max, spacing);
  const auto edges = boundary_edges(shape.mesh);
  const std::vector<std::uint8_t> inside = classify_inside(edges, candidates);
  AreaFill fill;
  fill.shape_area = shape.area;
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (inside[i]) fill.x.push_back(candidates[i]);
  if (fill.x.empty())
    throw std::invalid_argument(shape.file.string() + ": no lattice point at spacing " +
                                std::to_string(spacing) +
                                " m falls inside the shape: use a smaller spacing");
  const double raw = lattice_point_area(type, spacing) * static_cast<double>(fill.x.size());
  fill.raw_area = raw;
  refuse_unresolved_fill(shape.file.string(), spacing, fill.x.size(), raw, shape.area, "area",
                         kScaleHint);
  fill.area.assign(fill.x.size(), lattice_point_area(type, spacing) * (shape.area / raw));
  return fill;
}

}  // namespace shard
