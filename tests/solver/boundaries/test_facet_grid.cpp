// The facets' bucket grid (boundaries/facet_grid.hpp) and the rigid surface's nearest point
// (rigid_surface.hpp) against brute force: every facet within r of a point is visited, for radii
// below and above the grid's reach, and a surface's nearest point is the nearest over all facets.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "shard/boundaries/closest_point.hpp"
#include "shard/boundaries/facet_grid.hpp"
#include "shard/boundaries/rigid_surface.hpp"

namespace shard {
namespace {

/// n random triangles of size about `size` in the cube [0, 1]^3.
RigidSurface<3> random_triangles(int n, double size, double reach, std::mt19937& random) {
  std::uniform_real_distribution<double> unit(0.0, 1.0), spread(-size, size);
  std::vector<Vec<3>> vertices;
  std::vector<std::array<int, 3>> triangles;
  while (static_cast<int>(triangles.size()) < n) {
    const Vec<3> centre(unit(random), unit(random), unit(random));
    std::array<Vec<3>, 3> corners;
    for (Vec<3>& corner : corners)
      corner = centre + Vec<3>(spread(random), spread(random), spread(random));
    if (facet_is_degenerate<3>(corners)) continue;
    const int first = static_cast<int>(vertices.size());
    vertices.insert(vertices.end(), corners.begin(), corners.end());
    triangles.push_back({first, first + 1, first + 2});
  }
  return RigidSurface<3>(std::move(vertices), std::move(triangles), reach);
}

double distance_to_facet(const RigidSurface<3>& surface, std::size_t k, const Vec<3>& y) {
  return (y - closest_point_on_facet<3>(y, surface.corners(k))).norm();
}

TEST(FacetGrid, VisitsEveryFacetWithinTheRadius) {
  std::mt19937 random(3);
  const RigidSurface<3> surface = random_triangles(400, 0.05, 0.03, random);
  EXPECT_GT(surface.grid().cell_count(), 1000u);
  std::uniform_real_distribution<double> around(-0.2, 1.2);
  for (const double r : {0.01, 0.03, 0.08, 0.3}) {  // below, at and above the reach
    for (int query = 0; query < 300; ++query) {
      const Vec<3> y(around(random), around(random), around(random));
      std::multiset<std::size_t> visited;
      surface.grid().for_each_near(y, r, [&](std::size_t k) { visited.insert(k); });
      for (std::size_t k = 0; k < surface.facets().size(); ++k) {
        if (distance_to_facet(surface, k, y) <= r) {
          ASSERT_TRUE(visited.count(k) > 0) << "facet " << k << " missed at r = " << r;
        }
        if (r <= surface.grid().reach()) {
          ASSERT_LE(visited.count(k), 1u);
        }
      }
    }
  }
}

TEST(FacetGrid, NearestPointIsTheNearestOverAllFacets) {
  std::mt19937 random(5);
  const RigidSurface<3> surface = random_triangles(300, 0.08, 0.02, random);
  std::uniform_real_distribution<double> around(-0.1, 1.1);
  int found = 0;
  for (int query = 0; query < 2000; ++query) {
    const Vec<3> y(around(random), around(random), around(random));
    double brute = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < surface.facets().size(); ++k)
      brute = std::min(brute, distance_to_facet(surface, k, y));
    for (const double r : {0.01, 0.05, 0.2}) {
      const auto nearest = surface.nearest(y, r);
      if (brute <= r) {
        ASSERT_TRUE(nearest.has_value());
        EXPECT_DOUBLE_EQ(nearest->distance, brute);
        EXPECT_DOUBLE_EQ((y - nearest->point).norm(), brute);
        ++found;
      } else {
        EXPECT_FALSE(nearest.has_value()) << "nothing is within " << r;
      }
    }
  }
  EXPECT_GT(found, 1000) << "the queries must find something";
}

TEST(FacetGrid, CapsItsCellsAndFindsTheSameFacets) {
  // A 100 m sheet of two triangles with a 1 mm reach would need 1e10 cells: the cells widen to
  // stay within the cap, and the facets are still found.
  const std::vector<Vec<3>> vertices{{0, 0, 0}, {100, 0, 0}, {100, 100, 0}, {0, 100, 0}};
  const RigidSurface<3> sheet(vertices, {{0, 1, 2}, {0, 2, 3}}, 1e-3);
  EXPECT_LE(sheet.grid().cell_count(), 4096u);
  EXPECT_GT(sheet.grid().cell_size(), 1e-3);
  const auto nearest = sheet.nearest(Vec<3>(37.0, 61.0, 5e-4), 1e-3);
  ASSERT_TRUE(nearest.has_value());
  EXPECT_NEAR(nearest->distance, 5e-4, 1e-15);
  EXPECT_FALSE(sheet.nearest(Vec<3>(37.0, 61.0, 2e-3), 1e-3).has_value());
  EXPECT_FALSE(sheet.nearest(Vec<3>(-1.0, 61.0, 0.0), 1e-3).has_value()) << "off the sheet";
}

TEST(FacetGrid, RefusesANonPositiveReach) {
  const std::vector<FacetGrid<2>::Box> boxes{{Vec<2>(0, 0), Vec<2>(1, 1)}};
  EXPECT_THROW(FacetGrid<2>(boxes, 0.0, 100), std::invalid_argument);
  EXPECT_THROW(FacetGrid<2>(boxes, std::nan(""), 100), std::invalid_argument);
}

}  // namespace
}  // namespace shard
