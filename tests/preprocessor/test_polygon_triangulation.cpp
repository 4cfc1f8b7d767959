// The triangulation of a mesh file's polygons (polygon_triangulation.hpp): ear clipping of the
// polygon projected across its Newell normal's dominant axis. Convex and non-convex polygons in
// tilted planes are cut into n - 2 triangles inside the polygon, whose areas sum to the polygon's
// and whose normals are the polygon's; polygons that cannot be triangulated are refused naming
// the face and the reason.

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "shard/preprocessor/polygon_triangulation.hpp"

namespace shard {
namespace {

/// The plane polygon of 2D corners (x, y) placed in 3D: rotated about a skew axis (so that no
/// coordinate plane is its own) and moved away from the origin.
std::vector<Vec<3>> tilted(const std::vector<std::array<double, 2>>& plane) {
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(0.7, Vec<3>(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
  std::vector<Vec<3>> corners;
  for (const auto& [x, y] : plane)
    corners.push_back(rotation * Vec<3>(x, y, 0.0) + Vec<3>(10.0, -3.0, 7.0));
  return corners;
}

/// The polygon's normal direction as tilted() turns the plane's +z.
Vec<3> tilted_normal() {
  return Eigen::AngleAxisd(0.7, Vec<3>(1.0, 2.0, 3.0).normalized()).toRotationMatrix() *
         Vec<3>::UnitZ();
}

/// Checks that the triangles of the polygon are n - 2, use each corner, have positive area along
/// `normal`, and that their areas sum to `area`; returns their vector area.
Vec<3> check_triangles(const std::vector<Vec<3>>& corners, const Vec<3>& normal, double area) {
  const auto triangles = triangulate_polygon(corners, 0);
  EXPECT_EQ(triangles.size(), corners.size() - 2);
  double sum = 0.0;
  Vec<3> vector_area = Vec<3>::Zero();
  std::vector<int> used(corners.size(), 0);
  for (const auto& t : triangles) {
    const Vec<3> n = 0.5 * (corners[t[1]] - corners[t[0]]).cross(corners[t[2]] - corners[t[0]]);
    EXPECT_GT(n.dot(normal), 0.0) << "a triangle turns against the polygon";
    EXPECT_NEAR(n.normalized().dot(normal.normalized()), 1.0, 1e-12);
    sum += n.norm();
    vector_area += n;
    for (const std::size_t k : t)
      used[k] = 1;
  }
  EXPECT_NEAR(sum, area, 1e-12) << "the triangles cover the polygon once, none outside it";
  EXPECT_EQ(std::count(used.begin(), used.end(), 1), static_cast<long>(corners.size()));
  return vector_area;
}

TEST(PolygonTriangulation, ConvexHexagonInATiltedPlane) {
  std::vector<std::array<double, 2>> hexagon;
  for (int k = 0; k < 6; ++k)
    hexagon.push_back(
        {2.0 * std::cos(k * std::numbers::pi / 3), 2.0 * std::sin(k * std::numbers::pi / 3)});
  const auto corners = tilted(hexagon);
  const double area = 1.5 * std::sqrt(3.0) * 4.0;
  const Vec<3> vector_area = check_triangles(corners, tilted_normal(), area);
  EXPECT_LT((vector_area - 0.5 * newell_normal(corners)).norm(), 1e-12);
  EXPECT_NEAR(newell_normal(corners).norm(), 2.0 * area, 1e-12);
}

TEST(PolygonTriangulation, LShapeKeepsItsAreaAndEitherOrientation) {
  const std::vector<std::array<double, 2>> ell{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  auto corners = tilted(ell);
  check_triangles(corners, tilted_normal(), 3.0);
  // The same L the other way round: its triangles turn the other way.
  std::reverse(corners.begin(), corners.end());
  check_triangles(corners, -tilted_normal(), 3.0);
}

TEST(PolygonTriangulation, FivePointedStarStartingAtAReflexCorner) {
  // Ten corners alternating between radii 3 and 1: area 5 R r sin(pi/5); the first corner is an
  // inner (reflex) one.
  std::vector<std::array<double, 2>> star;
  for (int k = 0; k < 10; ++k) {
    const double radius = k % 2 == 0 ? 1.0 : 3.0;
    star.push_back(
        {radius * std::cos(k * std::numbers::pi / 5), radius * std::sin(k * std::numbers::pi / 5)});
  }
  check_triangles(tilted(star), tilted_normal(), 5.0 * 3.0 * 1.0 * std::sin(std::numbers::pi / 5));
}

TEST(PolygonTriangulation, CollinearCornersOnAnEdgeGiveNoFlatTriangle) {
  // A square with two extra corners on its bottom edge (a T-junction of a mesh).
  const std::vector<std::array<double, 2>> square{{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 3}, {0, 3}};
  check_triangles(tilted(square), tilted_normal(), 9.0);
}

/// The reason triangulate_polygon refuses the corners with (face 7), "" if it does not.
std::string refusal(const std::vector<Vec<3>>& corners) {
  try {
    (void)triangulate_polygon(corners, 7);
  } catch (const PolygonTriangulationError& error) {
    EXPECT_EQ(error.face(), 7u);
    EXPECT_EQ(std::string(error.what()), "face 7 cannot be triangulated: " + error.reason());
    return error.reason();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(PolygonTriangulation, RefusesFewerThanThreeCorners) {
  EXPECT_EQ(refusal({Vec<3>(0, 0, 0), Vec<3>(1, 0, 0)}), "it has 2 corners, fewer than three");
}

TEST(PolygonTriangulation, RefusesAZeroNormal) {
  // Collinear corners, and a bow tie whose two lobes cancel.
  EXPECT_TRUE(
      contains(refusal({Vec<3>(0, 0, 0), Vec<3>(1, 1, 1), Vec<3>(2, 2, 2), Vec<3>(3, 3, 3)}),
               "its normal is zero"));
  EXPECT_TRUE(
      contains(refusal({Vec<3>(0, 0, 0), Vec<3>(1, 1, 0), Vec<3>(1, 0, 0), Vec<3>(0, 1, 0)}),
               "its normal is zero"));
  EXPECT_TRUE(contains(refusal({Vec<3>(0, 0, 0), Vec<3>(1e300, 0, 0), Vec<3>(1e300, 1e300, 0),
                                Vec<3>(-1e300, 1e300, 0)}),
                       "not finite"));
}

TEST(PolygonTriangulation, RefusesCornersThatCoincideInTheProjection) {
  // A repeated corner, and two corners that differ only across the plane (along the normal's
  // dominant axis): CGAL's triangulation failed `vaa != vbb` on these.
  EXPECT_EQ(refusal({Vec<3>(0, 0, 0), Vec<3>(1, 0, 0), Vec<3>(1, 1, 0), Vec<3>(0, 0, 0),
                     Vec<3>(0, 1, 0)}),
            "its corners 0 and 3 (0-based) coincide once projected on its plane");
  EXPECT_EQ(refusal({Vec<3>(0, 0, 0), Vec<3>(1, 0, 0), Vec<3>(1, 1, 0), Vec<3>(0, 0, 0.1)}),
            "its corners 0 and 3 (0-based) coincide once projected on its plane");
}

TEST(PolygonTriangulation, RefusesAPolygonThatIsNotSimple) {
  // Edges 0 and 2 cross (a bow tie of unequal lobes, so its normal is not zero).
  EXPECT_EQ(refusal({Vec<3>(0, 0, 0), Vec<3>(2, 2, 0), Vec<3>(2, 0, 0), Vec<3>(0, 1, 0)}),
            "its edges 0 and 2 (0-based, edge k from corner k) cross or overlap once projected on "
            "its plane: not a simple polygon");
  // A spike: edge 2 runs back along edge 1.
  EXPECT_TRUE(contains(refusal({Vec<3>(0, 0, 0), Vec<3>(2, 0, 0), Vec<3>(2, 2, 0), Vec<3>(2, 1, 0),
                                Vec<3>(0, 2, 0)}),
                       "its edges 1 and 2"));
  // A corner touching another edge.
  EXPECT_TRUE(contains(refusal({Vec<3>(0, 0, 0), Vec<3>(4, 0, 0), Vec<3>(4, 4, 0), Vec<3>(2, 0, 0),
                                Vec<3>(0, 4, 0)}),
                       "not a simple polygon"));
}

TEST(PolygonTriangulation, RefusesAPolygonPinchedWithinRounding) {
  // Corner 1 lies on edge 2 up to rounding (found by a random search): the simplicity test, on
  // doubles, sees no touch in the default x86-64 build, and then no corner is an ear. Where other
  // rounding (fused multiply-adds) shows the touch, it is refused as not simple.
  const std::string reason =
      refusal({Vec<3>(0, 0.30000000000000004, 0),
               Vec<3>(0.20000000000000001, 0.10000000000000001, -3.0000000000000001e-17),
               Vec<3>(0.30000000000000004, 0.20000000000000001, 2.0000000000000001e-17),
               Vec<3>(0.10000000000000001, 0, 2.0000000000000001e-17)});
  EXPECT_TRUE(contains(reason, "no ear is found") || contains(reason, "not a simple polygon"))
      << reason;
}

}  // namespace
}  // namespace shard
