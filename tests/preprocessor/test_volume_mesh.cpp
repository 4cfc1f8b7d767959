// Volume-mesh cells, mesh boundaries, triangle surfaces, placements and lattice points: the exact
// geometry the fills are built on, checked against hand-computed values.

#include "shard/preprocessor/volume_mesh.hpp"

#include "shard/preprocessor/area_mesh.hpp"
#include "shard/preprocessor/planar_inside_test.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry_test_support.hpp"
#include "shard/preprocessor/lattice_points.hpp"
#include "shard/preprocessor/placement.hpp"
#include "shard/preprocessor/triangle_surface.hpp"

namespace shard {
namespace {

TEST(VolumeMesh, TetrahedronVolumeAndCentroid) {
  const auto m = tetrahedron_moments({0, 0, 0}, {2, 0, 0}, {0, 3, 0}, {0, 0, 4});
  EXPECT_DOUBLE_EQ(m.volume, 2.0 * 3.0 * 4.0 / 6.0);
  EXPECT_TRUE(m.centroid.isApprox(Vec<3>(0.5, 0.75, 1.0)));
  // Swapping two nodes inverts the cell.
  EXPECT_DOUBLE_EQ(tetrahedron_moments({0, 0, 0}, {0, 3, 0}, {2, 0, 0}, {0, 0, 4}).volume, -4.0);
}

TEST(VolumeMesh, HexahedronOfABrickIsExact) {
  std::array<Vec<3>, 8> x;
  const int corner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                            {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (int n = 0; n < 8; ++n)
    x[n] = Vec<3>(1.0 + 2.0 * corner[n][0], 3.0 * corner[n][1], -1.0 + 0.5 * corner[n][2]);
  const auto m = hexahedron_moments(x);
  EXPECT_NEAR(m.volume, 3.0, 1e-14);
  EXPECT_TRUE(m.centroid.isApprox(Vec<3>(2.0, 1.5, -0.75), 1e-14));
}

TEST(VolumeMesh, WarpedHexahedronMatchesItsTetrahedraInTheLimit) {
  // A hexahedron with one corner pulled out (warped faces): its trilinear volume equals the
  // volume under the bilinear top face, int_0^1 int_0^1 (1 + a u v) du dv = 1 + a / 4.
  std::array<Vec<3>, 8> x = {Vec<3>(0, 0, 0), Vec<3>(1, 0, 0), Vec<3>(1, 1, 0), Vec<3>(0, 1, 0),
                             Vec<3>(0, 0, 1), Vec<3>(1, 0, 1), Vec<3>(1, 1, 1), Vec<3>(0, 1, 1)};
  const double a = 0.6;
  x[6][2] += a;
  const auto m = hexahedron_moments(x);
  EXPECT_NEAR(m.volume, 1.0 + a / 4.0, 1e-14);
  // Centroid z: int int (1 + a u v)^2 / 2 du dv / V = (1 + a / 2 + a^2 / 9) / 2 / V.
  EXPECT_NEAR(m.centroid[2], (1.0 + a / 2.0 + a * a / 9.0) / 2.0 / m.volume, 1e-14);
}

/// A block of n^3 unit hexahedra and the same block as 6 tetrahedra per cube.
VolumeMesh block(int n, bool tetrahedra) {
  VolumeMesh mesh;
  const auto node = [n](int i, int j, int k) { return i + (n + 1) * (j + (n + 1) * k); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        mesh.nodes.emplace_back(i, j, k);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const std::array<int, 8> h = {node(i, j, k),
                                      node(i + 1, j, k),
                                      node(i + 1, j + 1, k),
                                      node(i, j + 1, k),
                                      node(i, j, k + 1),
                                      node(i + 1, j, k + 1),
                                      node(i + 1, j + 1, k + 1),
                                      node(i, j + 1, k + 1)};
        if (!tetrahedra) {
          mesh.hexahedra.push_back(h);
          continue;
        }
        // Six tetrahedra around the diagonal 0-6 (Kuhn's subdivision).
        const int paths[6][2] = {{1, 2}, {2, 3}, {3, 7}, {7, 4}, {4, 5}, {5, 1}};
        for (const auto& p : paths)
          mesh.tetrahedra.push_back({h[0], h[p[0]], h[p[1]], h[6]});
      }
  return mesh;
}

TEST(VolumeMesh, BoundaryOfABlockIsClosedAndEnclosesItsVolume) {
  for (const bool tetrahedra : {false, true}) {
    const VolumeMesh mesh = block(3, tetrahedra);
    EXPECT_NEAR(std::abs(mesh_volume(mesh)), 27.0, 1e-12);
    const TriangleSurface surface = boundary_surface(mesh);
    EXPECT_EQ(surface.triangles.size(), 6u * 9u * 2u) << "tetrahedra: " << tetrahedra;
    EXPECT_EQ(surface.vertices.size(), 4u * 4u * 4u - 2u * 2u * 2u);
    EXPECT_NEAR(enclosed_volume(surface), 27.0, 1e-12) << "outward orientation";
  }
}

TEST(AreaMesh, TriangleAndQuadrangleMoments) {
  const auto t = triangle_moments({0, 0}, {3, 0}, {0, 2});
  EXPECT_DOUBLE_EQ(t.area, 3.0);
  EXPECT_TRUE(t.centroid.isApprox(Vec<2>(1.0, 2.0 / 3.0)));
  EXPECT_DOUBLE_EQ(triangle_moments({0, 0}, {0, 2}, {3, 0}).area, -3.0);
  // A trapezoid with parallel sides 4 (y = 0) and 2 (y = 1): area 3, centroid y = (4 + 2 * 2) /
  // (3 * (4 + 2)) = 4 / 9.
  const auto q = quadrangle_moments({Vec<2>(0, 0), Vec<2>(4, 0), Vec<2>(3, 1), Vec<2>(1, 1)});
  EXPECT_NEAR(q.area, 3.0, 1e-14);
  EXPECT_TRUE(q.centroid.isApprox(Vec<2>(2.0, 4.0 / 9.0), 1e-14)) << q.centroid.transpose();
}

TEST(PlanarInsideTest, SquareWithAHoleAndRowsThroughVertices) {
  // A 4 x 4 square of unit quadrangles without the middle 2 x 2: rows at integer y run through
  // vertices and along horizontal edges, and must still count each boundary once.
  AreaMesh mesh;
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i)
      mesh.nodes.emplace_back(i, j);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i)
      if (!(i >= 1 && i <= 2 && j >= 1 && j <= 2))
        mesh.quadrangles.push_back(
            {i + 5 * j, i + 1 + 5 * j, i + 1 + 5 * (j + 1), i + 5 * (j + 1)});
  const auto edges = boundary_edges(mesh);
  EXPECT_EQ(edges.size(), 16u + 8u);
  const std::vector<Vec<2>> points = {{0.5, 0.5}, {2.0, 2.0},  {3.5, 2.0}, {0.5, 1.0},
                                      {5.0, 2.0}, {-1.0, 1.0}, {2.0, 0.5}, {1.5, 3.5}};
  const std::vector<std::uint8_t> expected = {1, 0, 1, 1, 0, 0, 1, 1};
  EXPECT_EQ(classify_inside(edges, points), expected);
  const auto lattice = lattice_points_2d(LatticeType::cubic, {0, 0}, {4, 4}, 0.5);
  const auto inside = classify_inside(edges, lattice);
  EXPECT_EQ(std::count(inside.begin(), inside.end(), 1), 64 - 16);
}

TEST(TriangleSurface, EnclosedVolumeAndOrientation) {
  TriangleSurface box = test::box_surface({1, 2, 3}, {2, 4, 7});
  EXPECT_NEAR(enclosed_volume(box), 8.0, 1e-13);
  reverse_orientation(box);
  EXPECT_NEAR(enclosed_volume(box), -8.0, 1e-13);
  const auto [min, max] = bounding_box(box);
  EXPECT_EQ(min, Vec<3>(1, 2, 3));
  EXPECT_EQ(max, Vec<3>(2, 4, 7));
}

TEST(Placement, ScalesRotatesThenTranslates) {
  Placement placement;
  placement.scale = 0.001;
  placement.rotate_deg = {0.0, 0.0, 90.0};
  placement.translate = {1.0, 0.0, 0.0};
  const Vec<3> x = placement.apply(Vec<3>(1000.0, 0.0, 0.0));  // 1 m along x, turned to +y
  EXPECT_TRUE(x.isApprox(Vec<3>(1.0, 1.0, 0.0), 1e-12)) << x.transpose();
  // Rotations about fixed axes x, then y: x -> (about x) x -> (about y by 90) -z.
  placement = {};
  placement.rotate_deg = {90.0, 90.0, 0.0};
  EXPECT_TRUE(placement.apply(Vec<3>(1, 0, 0)).isApprox(Vec<3>(0, 0, -1), 1e-12));
  EXPECT_TRUE(placement.apply(Vec<3>(0, 1, 0)).isApprox(Vec<3>(1, 0, 0), 1e-12));
  // Volumes scale by scale^3 and do not change with rotation.
  TriangleSurface box = test::box_surface({0, 0, 0}, {10, 20, 30});
  place(box, {0.1, {10.0, 20.0, 30.0}, {5.0, 5.0, 5.0}});
  EXPECT_NEAR(enclosed_volume(box), 6.0, 1e-12);
}

TEST(LatticePoints, CubicLatticeFillsABoxExactly) {
  const auto points = lattice_points(LatticeType::cubic, {0, 0, 0}, {1.0, 0.5, 0.3}, 0.1);
  EXPECT_EQ(points.size(), 10u * 5u * 3u);
  EXPECT_TRUE(points.front().isApprox(Vec<3>(0.05, 0.05, 0.05)));
  EXPECT_NEAR(points.size() * lattice_point_volume(LatticeType::cubic, 0.1), 0.15, 1e-12);
}

TEST(LatticePoints, HcpHasTwelveNeighboursAtTheSpacing) {
  const double s = 0.1;
  const auto points = lattice_points(LatticeType::hcp, {0, 0, 0}, {1, 1, 1}, s);
  // Density: one point per s^3 / sqrt(2), up to the surface layer.
  const double expected = 1.0 / lattice_point_volume(LatticeType::hcp, s);
  EXPECT_NEAR(static_cast<double>(points.size()) / expected, 1.0, 0.15);
  // An interior point has exactly 12 neighbours at distance s and none closer.
  const Vec<3> centre(0.5, 0.5, 0.5);
  std::size_t middle = 0;
  for (std::size_t i = 1; i < points.size(); ++i)
    if ((points[i] - centre).norm() < (points[middle] - centre).norm()) middle = i;
  int neighbours = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i == middle) continue;
    const double r = (points[i] - points[middle]).norm();
    EXPECT_GT(r, s * (1.0 - 1e-9));
    if (r < s * (1.0 + 1e-9)) ++neighbours;
  }
  EXPECT_EQ(neighbours, 12);
}

}  // namespace
}  // namespace shard
