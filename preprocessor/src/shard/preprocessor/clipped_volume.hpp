#pragma once
// The volume a closed triangle surface encloses on the modelled side of mirror planes (the side
// a relaxed fill on symmetry planes keeps, relaxed_fill.hpp): by the divergence theorem over the
// triangles clipped to that side, with the apex at a point common to the planes, so that the cut
// faces on the planes, whose points x have (x - apex) . n = 0, add nothing.

#include <span>

#include "shard/preprocessor/particle_relaxation.hpp"
#include "shard/preprocessor/triangle_surface.hpp"

namespace shard {

/// The enclosed volume on the side (x - point) . normal > 0 of every plane, m^3: (1/6) sum over
/// the clipped polygons (fanned into triangles a, b, c) of (a - o) . ((b - o) x (c - o)), o a
/// point on all planes. Exact for a closed, consistently oriented polyhedral surface (negative
/// when it is oriented inwards, as enclosed_volume is); with no planes, enclosed_volume. The
/// planes must be perpendicular (at most three; particle_relaxation.hpp's mirrors); throws
/// std::invalid_argument otherwise.
double clipped_volume(const TriangleSurface& surface, std::span<const MirrorPlane> planes);

/// The point common to the perpendicular planes that is nearest to x.
Vec<3> common_point(std::span<const MirrorPlane> planes, const Vec<3>& x);

}  // namespace shard
