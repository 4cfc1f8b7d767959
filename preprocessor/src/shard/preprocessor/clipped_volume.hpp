#pragma once
// The volume a closed triangle surface encloses on the modelled side of mirror planes (the side
// a relaxed fill on symmetry planes keeps, relaxed_fill.hpp): by the divergence theorem over the
// triangles clipped to that side, with the apex at a point common to the planes, so that the cut
// faces on the planes, whose points x have (x - apex) . n = 0, add nothing. In 2D the same for the
// area a planar outline encloses on the modelled side of mirror lines, by Green's theorem.

#include <span>

#include "shard/preprocessor/particle_relaxation.hpp"
#include "shard/preprocessor/planar_outline.hpp"
#include "shard/preprocessor/triangle_surface.hpp"

namespace shard {

/// The enclosed volume on the side (x - point) . normal > 0 of every plane, m^3: (1/6) sum over
/// the clipped polygons (fanned into triangles a, b, c) of (a - o) . ((b - o) x (c - o)), o a
/// point on all planes. Exact for a closed, consistently oriented polyhedral surface (negative
/// when it is oriented inwards, as enclosed_volume is); with no planes, enclosed_volume. The
/// planes must be perpendicular (at most three; particle_relaxation.hpp's mirrors); throws
/// std::invalid_argument otherwise.
double clipped_volume(const TriangleSurface& surface, std::span<const MirrorPlane> planes);

/// The enclosed area on the side (x - point) . normal > 0 of every line (a MirrorPlane's first two
/// components, its normal in the plane: z = 0), m^2: (1/2) sum over the outline's edges clipped to
/// that side (a, b) of (a - o) x (b - o), o a point on all lines, so that the cut along a line adds
/// nothing. Exact for the polygon (enclosed_area with no lines). The lines must be perpendicular
/// (at most two); throws std::invalid_argument otherwise, or for a normal out of the plane.
double clipped_area(const PlanarOutline& outline, std::span<const MirrorPlane> lines);

/// The point common to the perpendicular planes that is nearest to x.
Vec<3> common_point(std::span<const MirrorPlane> planes, const Vec<3>& x);

}  // namespace shard
