// The one image mechanism (boundaries/boundary_images.hpp): which points get images across
// symmetry planes and periodic boundaries, and the composed maps x' = Q x + t of each, against
// the planes' own reflections applied one after the other.
#include "shard/boundaries/boundary_images.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <vector>

namespace shard {
namespace {

/// Two perpendicular oblique planes through points off the origin, and a period along the
/// direction perpendicular to both: every kind of composed map occurs.
BoundaryImages<3> oblique_boundaries() {
  const Vec<3> n0 = Vec<3>(1.0, 1.0, 0.0).normalized(), n1 = Vec<3>(-1.0, 1.0, 0.0).normalized();
  return BoundaryImages<3>({{Vec<3>(0.1, -0.2, 0.3), n0}, {Vec<3>(0.05, 0.15, -0.1), n1}},
                           {{Vec<3>(0.0, 0.0, -0.4), Vec<3>::UnitZ(), 0.8}});
}

/// Points on a lattice in the modelled quarter (on the positive side of both planes) of the
/// periodic cell, spacing 0.05.
std::vector<Vec<3>> quarter_points(const BoundaryImages<3>& boundaries) {
  std::vector<Vec<3>> points;
  for (int i = -20; i <= 20; ++i)
    for (int j = -20; j <= 20; ++j)
      for (int k = 0; k < 16; ++k) {
        const Vec<3> x(0.05 * i + 0.013, 0.05 * j + 0.007, -0.4 + 0.05 * k + 0.025);
        bool inside = true;
        for (const auto& plane : boundaries.planes())
          inside = inside && plane.distance(x) > 0.0;
        if (inside) points.push_back(x);
      }
  return points;
}

TEST(BoundaryImages, ComposedMapsAreTheBoundariesAppliedInTurn) {
  const auto boundaries = oblique_boundaries();
  const auto points = quarter_points(boundaries);
  const double layer = 0.12;
  ImageSet<3> images;
  boundaries.select(points, layer, images);
  ASSERT_GT(images.size(), 0u);
  const auto& plane0 = boundaries.planes()[0];
  const auto& plane1 = boundaries.planes()[1];
  const auto& period = boundaries.periodic()[0];
  // By brute force: a point near plane 0 and/or plane 1 has 1, 1 or 3 mirror images (the corner
  // one too), and each of those and the point itself one translated image per face it is near.
  std::size_t expected = 0;
  for (const Vec<3>& x : points) {
    std::vector<Vec<3>> mirrored{x};
    const bool near0 = plane0.distance(x) < layer, near1 = plane1.distance(x) < layer;
    if (near0) mirrored.push_back(plane0.mirror_point(x));
    if (near1) mirrored.push_back(plane1.mirror_point(x));
    if (near0 && near1) mirrored.push_back(plane1.mirror_point(plane0.mirror_point(x)));
    expected += mirrored.size() - 1;
    for (const Vec<3>& y : mirrored) {
      if (period.coordinate(y) < layer) ++expected;
      if (period.coordinate(y) > period.period - layer) ++expected;
    }
  }
  EXPECT_EQ(images.size(), expected);

  for (std::size_t g = 0; g < images.size(); ++g) {
    ASSERT_LT(images.source[g], points.size());
    const ImageMap<3>& map = images.map_of(g);
    const Vec<3>& x = points[images.source[g]];
    EXPECT_NEAR((map.Q * map.Q.transpose() - Mat<3>::Identity()).norm(), 0.0, 1e-14)
        << "Q is orthogonal";
    EXPECT_NEAR((map.point(x) - images.position[g]).norm(), 0.0, 0.0);
    // The image is the source under some chain of the boundaries' own operations.
    bool found = false;
    for (int mirrors = 0; mirrors < 4 && !found; ++mirrors) {
      Vec<3> y = x, u = Vec<3>(0.3, -0.7, 0.2);
      if (mirrors & 1) y = plane0.mirror_point(y), u = plane0.mirror_vector(u);
      if (mirrors & 2) y = plane1.mirror_point(y), u = plane1.mirror_vector(u);
      for (const double shift : {0.0, period.period, -period.period}) {
        const Vec<3> z = y + shift * period.normal;
        if ((z - images.position[g]).norm() < 1e-13 && !(mirrors == 0 && shift == 0.0)) {
          found = true;
          EXPECT_NEAR((map.vector(Vec<3>(0.3, -0.7, 0.2)) - u).norm(), 0.0, 1e-14);
          EXPECT_NEAR(map.Q.determinant(), (mirrors == 1 || mirrors == 2) ? -1.0 : 1.0, 1e-14);
        }
      }
    }
    EXPECT_TRUE(found) << "image " << g << " at " << images.position[g].transpose();
  }
  // Few distinct maps: 2 mirrors and their corner, times up and down: at most 3 + 3 x 3.
  EXPECT_LE(images.maps.size(), 12u);
}

TEST(BoundaryImages, TensorsMapAsQAQTranspose) {
  const auto boundaries = oblique_boundaries();
  const auto& plane = boundaries.planes()[0];
  const auto points = quarter_points(boundaries);
  ImageSet<3> images;
  boundaries.select(points, 0.12, images);
  Mat<3> a;
  a << 1.0, 2.0, 3.0, 0.5, -1.0, 4.0, 2.5, 0.1, 7.0;
  // The first images are plane 0's: a single reflection, as SymmetryPlane mirrors a tensor.
  ASSERT_GT(images.size(), 0u);
  EXPECT_NEAR((images.map_of(0).tensor(a) - plane.mirror_tensor(a)).norm(), 0.0, 1e-13);
  for (std::size_t g = 0; g < images.size(); ++g) {
    const Mat<3> b = images.map_of(g).tensor(a);
    EXPECT_NEAR(b.trace(), a.trace(), 1e-12);
    EXPECT_NEAR(b.determinant(), a.determinant(), 1e-10);
  }
}

TEST(BoundaryImages, PointsOnOrBehindAPlaneAndFarFromEveryBoundaryGetNone) {
  const BoundaryImages<2> boundaries({{Vec<2>::Zero(), Vec<2>::UnitX()}}, {});
  ImageSet<2> images;
  const std::vector<Vec<2>> points{Vec<2>(0.0, 0.0), Vec<2>(-0.1, 0.0), Vec<2>(0.5, 0.0),
                                   Vec<2>(0.05, 0.3)};
  boundaries.select(points, 0.2, images);
  ASSERT_EQ(images.size(), 1u);
  EXPECT_EQ(images.source[0], 3u);
  EXPECT_EQ(images.position[0], Vec<2>(-0.05, 0.3));
  // A second selection replaces the first.
  boundaries.select(std::vector<Vec<2>>{Vec<2>(0.1, 0.0)}, 0.2, images);
  ASSERT_EQ(images.size(), 1u);
  EXPECT_EQ(images.source[0], 0u);
  EXPECT_EQ(images.maps.size(), 1u);
}

TEST(BoundaryImages, RefusesALayerWiderThanTheGapOrThePeriod) {
  const BoundaryImages<2> facing(
      {{Vec<2>::Zero(), Vec<2>::UnitX()}, {Vec<2>(1.0, 0.0), Vec<2>(-1.0, 0.0)}}, {});
  EXPECT_NO_THROW(facing.check_layer(0.9));
  EXPECT_THROW(facing.check_layer(1.1), std::runtime_error);
  const BoundaryImages<2> periodic({}, {{Vec<2>::Zero(), Vec<2>::UnitY(), 0.5}});
  EXPECT_NO_THROW(periodic.check_layer(0.4));
  EXPECT_THROW(periodic.check_layer(0.5), std::runtime_error);
}

}  // namespace
}  // namespace shard
