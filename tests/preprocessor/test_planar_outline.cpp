// A planar shape's outline (planar_outline.hpp) and its signed distance (outline_distance.hpp):
// the boundary edges of a 2D mesh chained into closed loops with the region on their left
// (whatever the orientation of the cells), its enclosed area equal to the mesh's, touching
// outlines refused; the signed distance equal to a brute-force one (the closest of all edges, the
// sign from the even-odd rule, planar_inside_test.hpp) at random points around a non-convex shape
// with a hole; and the area on the modelled side of mirror lines (clipped_volume.hpp) exact for
// a polygon.

#include "shard/preprocessor/planar_outline.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "geometry_test_support.hpp"
#include "shard/preprocessor/clipped_volume.hpp"
#include "shard/preprocessor/geometry.hpp"
#include "shard/preprocessor/outline_distance.hpp"
#include "shard/preprocessor/planar_inside_test.hpp"

namespace shard {
namespace {

using test::ScratchDirectory;

/// Twice the signed area of a loop (positive counter-clockwise).
double twice_signed_area(const std::vector<Vec<2>>& loop) {
  double a = 0.0;
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const Vec<2>& p = loop[k];
    const Vec<2>& q = loop[(k + 1) % loop.size()];
    a += p[0] * q[1] - p[1] * q[0];
  }
  return a;
}

// A 40 x 20 plate with a hole of radius 5, meshed by Gmsh: two loops, the outer one counter-
// clockwise and enclosing 800, the hole's clockwise; together they enclose the mesh's area.
TEST(PlanarOutline, APlateWithAHoleHasTwoLoopsOrientedWithTheRegionOnTheirLeft) {
  ScratchDirectory dir;
  test::write_with_gmsh(
      dir / "plate.msh",
      [] {
        test::add_plate_with_hole(40, 20, 20, 10, 5);
        gmsh::option::setNumber("Mesh.MeshSizeMax", 1.0);
      },
      2);
  const PlanarShape shape = load_planar_shape(dir / "plate.msh", {});
  const PlanarOutline outline = outline_of(shape.mesh);
  ASSERT_EQ(outline.loops.size(), 2u);
  const bool outer_first = twice_signed_area(outline.loops[0]) > 0.0;
  const auto& outer = outline.loops[outer_first ? 0 : 1];
  const auto& hole = outline.loops[outer_first ? 1 : 0];
  EXPECT_NEAR(0.5 * twice_signed_area(outer), 800.0, 1e-9);
  EXPECT_LT(twice_signed_area(hole), 0.0) << "the hole's loop runs clockwise";
  EXPECT_NEAR(enclosed_area(outline), shape.area, 1e-12 * shape.area);
  EXPECT_EQ(outer.size() + hole.size(), boundary_edges(shape.mesh).size());
}

// The unit square as two triangles, one of them clockwise: the boundary still runs counter-
// clockwise around it (each edge taken as its cell runs when that is counter-clockwise).
TEST(PlanarOutline, AClockwiseCellIsTakenWithTheRegionOnTheLeft) {
  AreaMesh mesh;
  mesh.nodes = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  mesh.triangles[1] = {0, 3, 2};  // clockwise
  const PlanarOutline outline = outline_of(mesh);
  ASSERT_EQ(outline.loops.size(), 1u);
  EXPECT_EQ(outline.loops[0].size(), 4u);
  EXPECT_NEAR(enclosed_area(outline), 1.0, 1e-15);
}

// Two triangles touching at one node: not a set of separate loops, refused naming the node.
TEST(PlanarOutline, OutlinesTouchingAtANodeAreRefused) {
  AreaMesh mesh;
  mesh.nodes = {{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}};
  mesh.triangles = {{0, 1, 2}, {2, 3, 4}};
  try {
    outline_of(mesh);
    FAIL() << "a bow tie was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("the node at (1.000000, 1.000000) m"),
              std::string::npos)
        << error.what();
  }
}

/// An L-shape (the square [0, 2]^2 without [1, 2]^2) with a triangular hole, its loops given
/// directly (outer counter-clockwise, hole clockwise).
PlanarOutline l_shape_with_a_hole() {
  PlanarOutline outline;
  outline.loops.push_back({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  outline.loops.push_back({{0.3, 0.3}, {0.4, 0.7}, {0.7, 0.3}});
  return outline;
}

double segment_distance(const Vec<2>& x, const Vec<2>& a, const Vec<2>& b) {
  const double t = std::clamp((x - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (x - (a + t * (b - a))).norm();
}

// At 20 000 random points over the L-shape's box and around it (and at the reflex corner's and
// the hole's vertices' neighbourhoods, where the sign comes from a vertex's pseudonormal), the
// signed distance equals the brute-force one: the closest of all edges, negative where the
// even-odd rule finds the point inside. The normal is a unit vector, and x - phi n lies on the
// outline.
TEST(OutlineDistance, EqualsTheClosestEdgeWithTheEvenOddSign) {
  const PlanarOutline outline = l_shape_with_a_hole();
  std::vector<std::array<Vec<2>, 2>> edges;
  for (const auto& loop : outline.loops)
    for (std::size_t k = 0; k < loop.size(); ++k)
      edges.push_back({loop[k], loop[(k + 1) % loop.size()]});
  std::mt19937 random(29);
  std::uniform_real_distribution<double> coordinate(-0.5, 2.5), near(-0.05, 0.05);
  std::vector<Vec<2>> points;
  for (int i = 0; i < 20000; ++i)
    points.emplace_back(coordinate(random), coordinate(random));
  for (const Vec<2> corner : {Vec<2>(1, 1), Vec<2>(0.4, 0.7), Vec<2>(0.3, 0.3), Vec<2>(2, 1)})
    for (int i = 0; i < 500; ++i)
      points.push_back(corner + Vec<2>(near(random), near(random)));
  const std::vector<std::uint8_t> inside = classify_inside(edges, points);
  const OutlineDistance distance(outline);
  for (std::size_t i = 0; i < points.size(); ++i) {
    double closest = std::numeric_limits<double>::infinity();
    for (const auto& [a, b] : edges)
      closest = std::min(closest, segment_distance(points[i], a, b));
    Vec<2> normal;
    const double phi = distance(points[i], normal);
    ASSERT_NEAR(phi, inside[i] ? -closest : closest, 1e-12) << points[i].transpose();
    ASSERT_NEAR(normal.norm(), 1.0, 1e-12);
    Vec<2> ignored;
    ASSERT_NEAR(distance(points[i] - phi * normal, ignored), 0.0, 1e-12) << points[i].transpose();
  }
}

// The L-shape with its hole (area 3 - 0.08) on the modelled side of x = 0.5: the L's part there
// (1.5 x 1 + 0.5 x 1 = 2) less the hole's part right of the line; on x > 0.5 and y > 1.2 the
// strip 0.5 x 0.8; a line off the shape keeps nothing. Tilted perpendicular lines: the four
// quadrants they cut add up to the whole.
TEST(ClippedArea, OfAPolygonOnMirrorLinesIsExact) {
  const PlanarOutline outline = l_shape_with_a_hole();
  EXPECT_NEAR(clipped_area(outline, {}), 3.0 - 0.08, 1e-14);
  // The hole's part left of x = 0.5, where its edge (0.4, 0.7) -> (0.7, 0.3) crosses the line at
  // y = 0.7 - 0.4 / 3.
  const double hole_left =
      0.5 *
      std::abs(twice_signed_area({{0.3, 0.3}, {0.4, 0.7}, {0.5, 0.7 - 0.4 / 3.0}, {0.5, 0.3}}));
  const std::vector<MirrorPlane> x_line = {{Vec<3>(0.5, 0, 0), Vec<3>::UnitX()}};
  EXPECT_NEAR(clipped_area(outline, x_line), 2.0 - (0.08 - hole_left), 1e-14);
  const std::vector<MirrorPlane> corner = {{Vec<3>(0.5, 0, 0), Vec<3>::UnitX()},
                                           {Vec<3>(0, 1.2, 0), Vec<3>::UnitY()}};
  EXPECT_NEAR(clipped_area(outline, corner), 0.5 * 0.8, 1e-14);
  const std::vector<MirrorPlane> beyond = {{Vec<3>(-1, 0, 0), -Vec<3>::UnitX()}};
  EXPECT_EQ(clipped_area(outline, beyond), 0.0);
  double quadrants = 0.0;
  for (const double a : {1.0, -1.0})
    for (const double b : {1.0, -1.0}) {
      const std::vector<MirrorPlane> lines = {{Vec<3>(0.9, 0.8, 0), a * Vec<3>(0.6, 0.8, 0.0)},
                                              {Vec<3>(0.9, 0.8, 0), b * Vec<3>(0.8, -0.6, 0.0)}};
      const double part = clipped_area(outline, lines);
      EXPECT_GT(part, 0.0);
      quadrants += part;
    }
  EXPECT_NEAR(quadrants, 3.0 - 0.08, 1e-14);
  const std::vector<MirrorPlane> out_of_plane = {{Vec<3>::Zero(), Vec<3>(0.6, 0.0, 0.8)}};
  EXPECT_THROW(clipped_area(outline, out_of_plane), std::invalid_argument);
}

}  // namespace
}  // namespace shard
