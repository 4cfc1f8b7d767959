#include "shard/preprocessor/primitive_body.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "shard/preprocessor/case_vector.hpp"
#include "shard/preprocessor/lattice_fill.hpp"
#include "shard/preprocessor/polar_fill.hpp"
#include "shard/preprocessor/relaxed_fill.hpp"
#include "shard/preprocessor/staggered_fill.hpp"

namespace shard {

namespace {

[[noreturn]] void refuse_fill(FillMethod fill, const std::string& shape) {
  throw std::invalid_argument("fill method '" + std::string(kFillMethodNames.name(fill)) +
                              "' does not fill a " + shape);
}

/// A box: whole cells of fill_box for "lattice", the hcp lattice for "hcp" (2D and 3D).
template <int Dim>
PrimitiveFill<Dim> fill_box_shape(const BoxShape<Dim>& box, FillMethod fill, double spacing,
                                  const std::array<bool, 3>& even_count) {
  if (fill == FillMethod::lattice) {
    const LatticeFill<Dim> cells = fill_box<Dim>(box.min, box.max, spacing, even_count);
    PrimitiveFill<Dim> result;
    result.x = cells.x;
    result.volume.assign(cells.x.size(), cells.particle_volume);
    result.shape_volume = box.volume();
    result.raw_volume = result.shape_volume;  // whole cells: exact
    return result;
  }
  if constexpr (Dim > 1) {
    if (fill == FillMethod::hcp) return fill_primitive_lattice(box, LatticeType::hcp, spacing);
  }
  refuse_fill(fill, box.describe());
}

/// A round shape on the cubic lattice with its pitch fitted to the bounding box (the end layers
/// and the outermost points on the axes half a pitch inside the surface, LatticeLayout), on the
/// hcp lattice, on rings (and shells), or relaxed (a sphere, cylinder, disc or annulus).
template <class Shape>
PrimitiveFill<Shape::dimension> fill_round_shape(const Shape& shape, FillMethod fill,
                                                 double spacing,
                                                 const std::array<bool, 3>& even_count) {
  switch (fill) {
    case FillMethod::lattice:
      return fill_primitive_lattice(shape, LatticeType::cubic, spacing,
                                    LatticeLayout{true, even_count});
    case FillMethod::hcp:
      return fill_primitive_lattice(shape, LatticeType::hcp, spacing);
    case FillMethod::polar:
      return fill_polar(shape, spacing);
    case FillMethod::relaxed:
      if constexpr (std::is_same_v<Shape, SphereShape> || std::is_same_v<Shape, CylinderShape> ||
                    std::is_same_v<Shape, DiscShape>)
        return fill_relaxed(shape, spacing);
      break;
    case FillMethod::mesh:
      break;
  }
  refuse_fill(fill, shape.describe());
}

[[noreturn]] void refuse_dimension(ShapeType type, int dimension) {
  throw std::invalid_argument("shape type '" + std::string(kShapeTypeNames.name(type)) +
                              "' does not fill " + std::to_string(dimension) + "D bodies");
}

/// Calls f with the primitive shape of `shape` (BoxShape<Dim>, DiscShape, CylinderShape or
/// SphereShape) and returns what it returns. Throws std::invalid_argument for a type this
/// dimension does not take.
template <int Dim, class F>
auto visit_shape_spec(const ShapeSpec& shape, F&& f) {
  const Vec<Dim> centre = first_components<Dim>(shape.centre);
  switch (shape.type) {
    case ShapeType::box:
      return f(BoxShape<Dim>(first_components<Dim>(shape.min), first_components<Dim>(shape.max)));
    case ShapeType::plate:
      if constexpr (Dim == 2) {
        const Vec<2> half = 0.5 * first_components<2>(shape.size);
        return f(BoxShape<2>(centre - half, centre + half));
      } else if constexpr (Dim == 3) {
        const Vec<3> axis = first_components<3>(shape.axis);
        int normal = 0;
        axis.cwiseAbs().maxCoeff(&normal);
        return f(plate_box(centre, normal, Vec<2>(shape.size[0], shape.size[1]), shape.size[2]));
      }
      break;
    case ShapeType::disc:
    case ShapeType::annulus:
      if constexpr (Dim == 2) return f(DiscShape(centre, shape.radius, shape.inner_radius));
      break;
    case ShapeType::cylinder:
      if constexpr (Dim == 3) {
        const Vec<3> axis = first_components<3>(shape.axis);
        const Vec<3> base =
            shape.centre_at_base ? centre : Vec<3>(centre - 0.5 * shape.length * axis);
        return f(CylinderShape(base, axis, shape.radius, shape.length, shape.inner_radius));
      }
      break;
    case ShapeType::sphere:
      if constexpr (Dim == 3) return f(SphereShape(centre, shape.radius, shape.inner_radius));
      break;
    case ShapeType::file:
    case ShapeType::particles:
      break;
  }
  refuse_dimension(shape.type, Dim);
}

template <int Dim>
PrimitiveFill<Dim> fill_shape_spec(const ShapeSpec& shape, double spacing,
                                   const std::array<bool, 3>& even_count) {
  return visit_shape_spec<Dim>(shape, [&](const auto& primitive) -> PrimitiveFill<Dim> {
    using Shape = std::decay_t<decltype(primitive)>;
    if constexpr (std::is_same_v<Shape, BoxShape<Dim>>) {
      return fill_box_shape(primitive, shape.fill, spacing, even_count);
    } else {
      return fill_round_shape(primitive, shape.fill, spacing, even_count);
    }
  });
}

}  // namespace

bool is_primitive_shape(ShapeType type) {
  switch (type) {
    case ShapeType::box:
    case ShapeType::plate:
    case ShapeType::cylinder:
    case ShapeType::sphere:
    case ShapeType::disc:
    case ShapeType::annulus:
      return true;
    case ShapeType::file:
    case ShapeType::particles:
      return false;
  }
  return false;
}

template <int Dim>
PrimitiveFill<Dim> fill_primitive_body(const BodySpec& body,
                                       const std::array<bool, 3>& even_count) {
  try {
    return fill_shape_spec<Dim>(body.shape, body.spacing, even_count);
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument("body '" + body.name + "': " + error.what());
  }
}

template <int Dim>
PrimitiveExtent<Dim> primitive_body_extent(const BodySpec& body) {
  try {
    return visit_shape_spec<Dim>(body.shape, [](const auto& primitive) {
      const auto bounds = primitive.bounds();
      return PrimitiveExtent<Dim>{primitive.volume(), bounds.min, bounds.max};
    });
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument("body '" + body.name + "': " + error.what());
  }
}

template PrimitiveExtent<1> primitive_body_extent(const BodySpec&);
template PrimitiveExtent<2> primitive_body_extent(const BodySpec&);
template PrimitiveExtent<3> primitive_body_extent(const BodySpec&);

template <int Dim>
std::array<const BoundarySpec*, 3> lattice_symmetry_planes(const BodySpec& body,
                                                           const CaseSpec& spec) {
  std::array<const BoundarySpec*, 3> planes{nullptr, nullptr, nullptr};
  if (body.shape.fill != FillMethod::lattice || !is_primitive_shape(body.shape.type)) return planes;
  const PrimitiveExtent<Dim> extent = primitive_body_extent<Dim>(body);
  for (const BoundarySpec& boundary : spec.boundaries) {
    if (boundary.type != BoundaryType::symmetry_plane) continue;
    const Vec<Dim> normal = first_components<Dim>(boundary.normal).normalized();
    int d = 0;
    if (normal.cwiseAbs().maxCoeff(&d) < 1.0 - 1e-12) continue;
    const double length = extent.max[d] - extent.min[d];
    const double centre = 0.5 * (extent.max[d] + extent.min[d]);
    if (std::abs(centre - boundary.point[static_cast<std::size_t>(d)]) > 1e-9 * length) continue;
    planes[static_cast<std::size_t>(d)] = &boundary;
  }
  return planes;
}

template std::array<const BoundarySpec*, 3> lattice_symmetry_planes<1>(const BodySpec&,
                                                                       const CaseSpec&);
template std::array<const BoundarySpec*, 3> lattice_symmetry_planes<2>(const BodySpec&,
                                                                       const CaseSpec&);
template std::array<const BoundarySpec*, 3> lattice_symmetry_planes<3>(const BodySpec&,
                                                                       const CaseSpec&);

template <int Dim>
StaggeredFill<Dim> stagger_primitive_body(const BodySpec& body, int points_per_direction) {
  try {
    return visit_shape_spec<Dim>(body.shape, [&](const auto& primitive) {
      const auto bounds = primitive.bounds();
      return stagger_cells<Dim>([&](const Vec<Dim>& x) { return primitive.contains(x); },
                                bounds.min, bounds.max, body.spacing, points_per_direction);
    });
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument("body '" + body.name + "': " + error.what());
  }
}

template StaggeredFill<1> stagger_primitive_body(const BodySpec&, int);
template StaggeredFill<2> stagger_primitive_body(const BodySpec&, int);
template StaggeredFill<3> stagger_primitive_body(const BodySpec&, int);

template PrimitiveFill<1> fill_primitive_body(const BodySpec&, const std::array<bool, 3>&);
template PrimitiveFill<2> fill_primitive_body(const BodySpec&, const std::array<bool, 3>&);
template PrimitiveFill<3> fill_primitive_body(const BodySpec&, const std::array<bool, 3>&);

}  // namespace shard
