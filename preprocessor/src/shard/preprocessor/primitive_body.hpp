#pragma once
// The case builder's filling of a body whose shape is a primitive of the case file (box, plate,
// cylinder, sphere, disc, annulus; docs/case-file.md): the shape from the body's ShapeSpec, filled
// at the body's spacing by its fill method.

#include <array>

#include "shard/case/case_spec.hpp"
#include "shard/preprocessor/primitive_fill.hpp"
#include "shard/preprocessor/staggered_fill.hpp"

namespace shard {

/// Whether a shape type is one of the primitives fill_primitive_body fills.
bool is_primitive_shape(ShapeType type);

/// The particles of a body with a primitive shape. "lattice" fills a box or plate with fill_box
/// (lattice_fill.hpp: the spacing adjusted in each direction so that whole cells fill it) and the
/// round shapes with fill_primitive_lattice on the cubic lattice, its pitch fitted to the shape's
/// bounding box in the same way (LatticeLayout::fit_pitch); `even_count` makes the lattice's
/// point count even along the directions it names (LatticeLayout::even_count: a symmetry plane
/// through the shape's centre then lies between two layers); "hcp" uses the hcp lattice
/// (fill_primitive_lattice); "polar" the rings of polar_fill.hpp (cylinder, disc, annulus);
/// "relaxed" the relaxed lattice of relaxed_fill.hpp (sphere, cylinder, disc, annulus). The
/// volumes add up to the shape's exact volume. Throws std::invalid_argument, naming the body, for a
/// shape or fill method this dimension does not take, a shape without volume, or a spacing that
/// does not resolve the shape.
template <int Dim>
PrimitiveFill<Dim> fill_primitive_body(const BodySpec& body,
                                       const std::array<bool, 3>& even_count = {false, false,
                                                                                false});

/// For each coordinate direction, the case's symmetry plane normal to it through the centre of
/// the body's bounding box, or nullptr: where a "lattice" fill (cubic lattice or a box's whole
/// cells, centred) of an odd count would lay a layer on the plane, which the case builder
/// refuses (a particle within a quarter spacing of a plane), so fill_primitive_body is given an
/// even count there. Other fills, and planes not along a coordinate axis or off the centre, give
/// nullptr. Dim entries are used.
template <int Dim>
std::array<const BoundarySpec*, 3> lattice_symmetry_planes(const BodySpec& body,
                                                           const CaseSpec& spec);

/// A primitive shape's exact volume (m^Dim) and the box that bounds it, without filling it: what
/// the run estimate (run_estimate.hpp) counts particles from.
template <int Dim>
struct PrimitiveExtent {
  double volume = 0.0;
  Vec<Dim> min;
  Vec<Dim> max;
};

/// The extent of a body with a primitive shape. Throws std::invalid_argument, naming the body, as
/// fill_primitive_body does for a shape this dimension does not take or one without volume.
template <int Dim>
PrimitiveExtent<Dim> primitive_body_extent(const BodySpec& body);

/// The staggered sets of the stress-point formulation for a body with a primitive shape: the
/// cubic lattice's cells inside the shape (stagger_cells, staggered_fill.hpp), laid over the
/// shape's bounds at the body's spacing. Throws std::invalid_argument naming the body as
/// fill_primitive_body does.
template <int Dim>
StaggeredFill<Dim> stagger_primitive_body(const BodySpec& body, int points_per_direction);

}  // namespace shard
