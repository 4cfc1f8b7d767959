#pragma once
// The case builder's boundary conditions: [[boundaries]] entries of a case become the model's
// rigid planes, rigid surfaces (a triangle mesh file read as an open surface in 3D, a polyline in
// 2D) and prescribed-velocity sets, whose particles (a body's, inside the optional region at
// t = 0) are marked in Particles::constraint. Walls touch particles at half the spacing of the
// bodies they act on (the smallest, with several). On FE bodies (fe/fe_body.hpp) the entries
// become the bodies' walls (named "plane(K)" as the plane's interface force), prescribed node sets
// ("prescribed(K)", K counting the case's "fixed" and "prescribed-velocity" entries) and the
// symmetry planes' normal components of the nodes on them.

#include "shard/case/case_spec.hpp"
#include "shard/simulation/model.hpp"

namespace shard {

/// Adds the boundaries of spec to model, whose particles and body_names are already built.
/// Throws std::invalid_argument naming the entry when a region selects no particle of its body or
/// a particle falls in two prescribed-velocity sets, and CaseError located at a surface's file or
/// points when its file cannot be read as a triangle mesh or a facet is degenerate
/// ("case.toml:12:8: boundaries[0].file: wall.stl: triangle 3 has no area ...").
template <int Dim>
void build_boundaries(const CaseSpec& spec, Model<Dim>& model);

}  // namespace shard
