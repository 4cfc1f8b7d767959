#include "shard/preprocessor/primitive_body.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "shard/preprocessor/case_vector.hpp"
#include "shard/preprocessor/lattice_fill.hpp"
#include "shard/preprocessor/polar_fill.hpp"
#include "shard/preprocessor/staggered_fill.hpp"

namespace shard {

namespace {

constexpr std::string_view primitive_types[] = {"box",    "plate", "cylinder",
                                                "sphere", "disc",  "annulus"};

[[noreturn]] void refuse_fill(const std::string& fill, const std::string& shape) {
  throw std::invalid_argument("fill method '" + fill + "' does not fill a " + shape);
}

/// A box: whole cells of fill_box for "lattice", the hcp lattice for "hcp" (2D and 3D).
template <int Dim>
PrimitiveFill<Dim> fill_box_shape(const BoxShape<Dim>& box, const std::string& fill,
                                  double spacing) {
  if (fill == "lattice") {
    const LatticeFill<Dim> cells = fill_box<Dim>(box.min, box.max, spacing);
    PrimitiveFill<Dim> result;
    result.x = cells.x;
    result.volume.assign(cells.x.size(), cells.particle_volume);
    result.shape_volume = box.volume();
    result.raw_volume = result.shape_volume;  // whole cells: exact
    return result;
  }
  if constexpr (Dim > 1) {
    if (fill == "hcp") return fill_primitive_lattice(box, LatticeType::hcp, spacing);
  }
  refuse_fill(fill, box.describe());
}

/// A round shape on the cubic or hcp lattice, or (Polar) on rings.
template <bool Polar, class Shape>
PrimitiveFill<Shape::dimension> fill_round_shape(const Shape& shape, const std::string& fill,
                                                 double spacing) {
  if (fill == "lattice") return fill_primitive_lattice(shape, LatticeType::cubic, spacing);
  if (fill == "hcp") return fill_primitive_lattice(shape, LatticeType::hcp, spacing);
  if constexpr (Polar) {
    if (fill == "polar") return fill_polar(shape, spacing);
  }
  refuse_fill(fill, shape.describe());
}

/// Calls f with the primitive shape of `shape` (BoxShape<Dim>, DiscShape, CylinderShape or
/// SphereShape) and returns what it returns. Throws std::invalid_argument for a type this
/// dimension does not take.
template <int Dim, class F>
auto visit_shape_spec(const ShapeSpec& shape, F&& f) {
  const std::string& type = shape.type;
  if (type == "box")
    return f(BoxShape<Dim>(first_components<Dim>(shape.min), first_components<Dim>(shape.max)));
  const Vec<Dim> centre = first_components<Dim>(shape.centre);
  if constexpr (Dim == 2) {
    if (type == "plate") {
      const Vec<2> half = 0.5 * first_components<2>(shape.size);
      return f(BoxShape<2>(centre - half, centre + half));
    }
    if (type == "disc" || type == "annulus")
      return f(DiscShape(centre, shape.radius, shape.inner_radius));
  }
  if constexpr (Dim == 3) {
    const Vec<3> axis = first_components<3>(shape.axis);
    if (type == "plate") {
      int normal = 0;
      axis.cwiseAbs().maxCoeff(&normal);
      return f(plate_box(centre, normal, Vec<2>(shape.size[0], shape.size[1]), shape.size[2]));
    }
    if (type == "cylinder") {
      const Vec<3> base =
          shape.centre_at_base ? centre : Vec<3>(centre - 0.5 * shape.length * axis);
      return f(CylinderShape(base, axis, shape.radius, shape.length, shape.inner_radius));
    }
    if (type == "sphere") return f(SphereShape(centre, shape.radius, shape.inner_radius));
  }
  throw std::invalid_argument("shape type '" + type + "' does not fill " + std::to_string(Dim) +
                              "D bodies");
}

template <int Dim>
PrimitiveFill<Dim> fill_shape_spec(const ShapeSpec& shape, double spacing) {
  return visit_shape_spec<Dim>(shape, [&](const auto& primitive) -> PrimitiveFill<Dim> {
    using Shape = std::decay_t<decltype(primitive)>;
    if constexpr (std::is_same_v<Shape, BoxShape<Dim>>) {
      return fill_box_shape(primitive, shape.fill, spacing);
    } else {
      return fill_round_shape<!std::is_same_v<Shape, SphereShape>>(primitive, shape.fill, spacing);
    }
  });
}

}  // namespace

bool is_primitive_shape(std::string_view type) {
  return std::find(std::begin(primitive_types), std::end(primitive_types), type) !=
         std::end(primitive_types);
}

template <int Dim>
PrimitiveFill<Dim> fill_primitive_body(const BodySpec& body) {
  try {
    return fill_shape_spec<Dim>(body.shape, body.spacing);
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument("body '" + body.name + "': " + error.what());
  }
}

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

template PrimitiveFill<1> fill_primitive_body(const BodySpec&);
template PrimitiveFill<2> fill_primitive_body(const BodySpec&);
template PrimitiveFill<3> fill_primitive_body(const BodySpec&);

}  // namespace shard
