// Primitive shapes and their fills: exact inside tests on either side of every surface; lattice
// fills whose raw volume converges to the exact volume and whose particle volumes add up to it to
// round-off; polar fills with arc spacings close to the requested spacing, the analytic particle
// counts and smooth round surfaces; fills symmetric about the shape's centre.

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <numbers>
#include <tuple>

#include "shard/preprocessor/compensated_sum.hpp"
#include "shard/preprocessor/polar_fill.hpp"
#include "shard/preprocessor/primitive_fill.hpp"

namespace shard {
namespace {

using std::numbers::pi;

template <int Dim>
Vec<Dim> centroid(const std::vector<Vec<Dim>>& x) {
  Vec<Dim> c = Vec<Dim>::Zero();
  for (const Vec<Dim>& p : x)
    c += p;
  return c / static_cast<double>(x.size());
}

/// Checks that the particle volumes add up to the shape's exact volume to 1e-12 and returns the
/// raw volume's relative error.
template <int Dim>
double checked_raw_error(const PrimitiveFill<Dim>& fill, double exact) {
  EXPECT_EQ(fill.x.size(), fill.volume.size());
  EXPECT_DOUBLE_EQ(fill.shape_volume, exact);
  EXPECT_NEAR(compensated_sum(fill.volume), exact, 1e-12 * exact);
  return fill.raw_volume / exact - 1.0;
}

const Vec<3> tilted_axis = Vec<3>(1.0, 2.0, 2.0) / 3.0;  // a unit vector

// ---- inside tests ---------------------------------------------------------------------------

TEST(PrimitiveShape, CylinderInsideOnEitherSideOfEachSurface) {
  for (const Vec<3>& axis : {Vec<3>(0, 0, 1), Vec<3>(1, 0, 0), tilted_axis}) {
    const Vec<3> base(1.0, 2.0, 3.0);
    const CylinderShape tube(base, 3.0 * axis, 0.5, 2.0, 0.2);  // the axis is normalised
    EXPECT_NEAR(tube.axis.norm(), 1.0, 1e-15);
    // A unit vector across the axis.
    const Vec<3> across = axis.unitOrthogonal();
    const double e = 1e-9;
    const Vec<3> mid = base + 1.0 * axis;
    EXPECT_TRUE(tube.contains(mid + (0.5 - e) * across));
    EXPECT_FALSE(tube.contains(mid + (0.5 + e) * across));
    EXPECT_TRUE(tube.contains(mid + (0.2 + e) * across));
    EXPECT_FALSE(tube.contains(mid + (0.2 - e) * across));
    EXPECT_FALSE(tube.contains(mid)) << "the bore";
    const Vec<3> wall = 0.35 * across;
    EXPECT_TRUE(tube.contains(base + e * axis + wall));
    EXPECT_FALSE(tube.contains(base - e * axis + wall));
    EXPECT_TRUE(tube.contains(base + (2.0 - e) * axis + wall));
    EXPECT_FALSE(tube.contains(base + (2.0 + e) * axis + wall));
    EXPECT_NEAR(tube.volume(), pi * (0.25 - 0.04) * 2.0, 1e-15);
    EXPECT_TRUE(tube.centre().isApprox(mid, 1e-15));
  }
}

TEST(PrimitiveShape, CylinderBoundsAreTheTightestBox) {
  const CylinderShape along_z(Vec<3>(0, 0, -1), Vec<3>(0, 0, 1), 0.5, 2.0);
  EXPECT_TRUE(along_z.bounds().min.isApprox(Vec<3>(-0.5, -0.5, -1.0), 1e-15));
  EXPECT_TRUE(along_z.bounds().max.isApprox(Vec<3>(0.5, 0.5, 1.0), 1e-15));
  // Tilted: the point of the top rim furthest in +x lies on the box's +x face.
  const CylinderShape tilted(Vec<3>::Zero(), tilted_axis, 0.5, 2.0);
  const BoxShape<3> box = tilted.bounds();
  const Vec<3> radial_x = (Vec<3>::UnitX() - tilted_axis[0] * tilted_axis).normalized();
  const Vec<3> extreme = 2.0 * tilted_axis + 0.5 * radial_x;  // the rim of the top, furthest in x
  EXPECT_TRUE(tilted.contains(extreme - 1e-12 * (radial_x + tilted_axis)));
  EXPECT_NEAR(box.max[0], extreme[0], 1e-14);
  EXPECT_LE(box.min[0], -0.5 * std::sqrt(1.0 - tilted_axis[0] * tilted_axis[0]) + 1e-14);
}

TEST(PrimitiveShape, SphereAndShellInsideOnEitherSideOfEachSurface) {
  const Vec<3> centre(0.1, -0.2, 0.3);
  const SphereShape shell(centre, 1.0, 0.6);
  const double e = 1e-9;
  for (const Vec<3>& direction : {Vec<3>(1, 0, 0), Vec<3>(0, -1, 0), tilted_axis}) {
    EXPECT_TRUE(shell.contains(centre + (1.0 - e) * direction));
    EXPECT_FALSE(shell.contains(centre + (1.0 + e) * direction));
    EXPECT_TRUE(shell.contains(centre + (0.6 + e) * direction));
    EXPECT_FALSE(shell.contains(centre + (0.6 - e) * direction));
  }
  EXPECT_FALSE(shell.contains(centre));
  EXPECT_TRUE(SphereShape(centre, 1.0).contains(centre));
  EXPECT_NEAR(shell.volume(), 4.0 / 3.0 * pi * (1.0 - 0.216), 1e-15);
}

TEST(PrimitiveShape, DiscAndAnnulusInsideOnEitherSideOfEachSurface) {
  const Vec<2> centre(-1.0, 2.0);
  const DiscShape ring(centre, 0.04, 0.03);
  const double e = 1e-12;
  for (const Vec<2>& direction : {Vec<2>(1, 0), Vec<2>(0.6, -0.8)}) {
    EXPECT_TRUE(ring.contains(centre + (0.04 - e) * direction));
    EXPECT_FALSE(ring.contains(centre + (0.04 + e) * direction));
    EXPECT_TRUE(ring.contains(centre + (0.03 + e) * direction));
    EXPECT_FALSE(ring.contains(centre + (0.03 - e) * direction));
  }
  EXPECT_TRUE(DiscShape(centre, 0.04).contains(centre));
  EXPECT_NEAR(ring.volume(), pi * (0.0016 - 0.0009), 1e-18);
}

TEST(PrimitiveShape, PlateIsTheBoxOfItsLengthsAndThickness) {
  // Normal y: lengths along x then z.
  const BoxShape<3> plate = plate_box(Vec<3>(1, 2, 3), 1, Vec<2>(0.4, 0.2), 0.01);
  EXPECT_TRUE(plate.min.isApprox(Vec<3>(0.8, 1.995, 2.9), 1e-15));
  EXPECT_TRUE(plate.max.isApprox(Vec<3>(1.2, 2.005, 3.1), 1e-15));
  EXPECT_TRUE(plate.contains(Vec<3>(1.2 - 1e-12, 2.005 - 1e-12, 2.9 + 1e-12)));
  EXPECT_FALSE(plate.contains(Vec<3>(1.0, 2.005 + 1e-12, 3.0)));
  EXPECT_FALSE(plate.contains(Vec<3>(1.2 + 1e-12, 2.0, 3.0)));
  EXPECT_NEAR(plate.volume(), 0.4 * 0.2 * 0.01, 1e-12 * 0.4 * 0.2 * 0.01);
  // Normal x: lengths along y then z.
  const BoxShape<3> wall = plate_box(Vec<3>::Zero(), 0, Vec<2>(2.0, 3.0), 0.5);
  EXPECT_TRUE(wall.max.isApprox(Vec<3>(0.25, 1.0, 1.5), 1e-15));
  EXPECT_THROW(plate_box(Vec<3>::Zero(), 3, Vec<2>(1, 1), 1), std::invalid_argument);
  EXPECT_THROW(plate_box(Vec<3>::Zero(), 2, Vec<2>(1, 0), 1), std::invalid_argument);
}

TEST(PrimitiveShape, RefusesShapesWithoutVolume) {
  EXPECT_THROW(CylinderShape(Vec<3>::Zero(), Vec<3>::Zero(), 1, 1), std::invalid_argument);
  EXPECT_THROW(CylinderShape(Vec<3>::Zero(), Vec<3>::UnitZ(), 0, 1), std::invalid_argument);
  EXPECT_THROW(CylinderShape(Vec<3>::Zero(), Vec<3>::UnitZ(), 1, 0), std::invalid_argument);
  EXPECT_THROW(CylinderShape(Vec<3>::Zero(), Vec<3>::UnitZ(), 1, 1, 1), std::invalid_argument);
  EXPECT_THROW(SphereShape(Vec<3>::Zero(), 1, 1.5), std::invalid_argument);
  EXPECT_THROW(SphereShape(Vec<3>::Zero(), -1), std::invalid_argument);
  EXPECT_THROW(DiscShape(Vec<2>::Zero(), 1, -0.1), std::invalid_argument);
  EXPECT_THROW(BoxShape<2>(Vec<2>(0, 0), Vec<2>(1, 0)), std::invalid_argument);
}

// ---- lattice fills --------------------------------------------------------------------------

TEST(PrimitiveLatticeFill, VolumesAddUpAndTheRawVolumeConverges) {
  const CylinderShape cylinder(Vec<3>(0.1, 0.2, 0.3), tilted_axis, 0.5, 2.0);
  const CylinderShape tube(Vec<3>::Zero(), Vec<3>::UnitZ(), 0.5, 1.0, 0.3);
  const SphereShape sphere(Vec<3>(1, 1, 1), 1.0);
  const SphereShape shell(Vec<3>::Zero(), 1.0, 0.7);
  const DiscShape disc(Vec<2>(0.3, 0.1), 1.0);
  const DiscShape annulus(Vec<2>::Zero(), 1.0, 0.75);
  for (const LatticeType type : {LatticeType::cubic, LatticeType::hcp}) {
    const char* lattice = type == LatticeType::cubic ? "cubic" : "hcp";
    const auto errors = [&](const auto& shape, double coarse, double fine) {
      const double e_coarse =
          checked_raw_error(fill_primitive_lattice(shape, type, coarse), shape.volume());
      const double e_fine =
          checked_raw_error(fill_primitive_lattice(shape, type, fine), shape.volume());
      std::cout << "[ info ] " << shape.describe() << " " << lattice << ": raw volume error "
                << e_coarse << " at " << coarse << ", " << e_fine << " at " << fine << "\n";
      EXPECT_LT(std::abs(e_fine), 0.02) << shape.describe() << " " << lattice;
      EXPECT_LT(std::abs(e_fine), std::abs(e_coarse)) << shape.describe() << " " << lattice;
    };
    errors(cylinder, 0.2, 0.025);
    errors(tube, 0.1, 0.01);
    errors(sphere, 0.25, 0.03);
    errors(shell, 0.15, 0.02);
    errors(disc, 0.2, 0.005);
    errors(annulus, 0.1, 0.002);
  }
}

TEST(PrimitiveLatticeFill, ParticlesLieInsideTheShape) {
  const CylinderShape tube(Vec<3>(1, 0, 0), tilted_axis, 0.5, 2.0, 0.25);
  const PrimitiveFill<3> fill = fill_primitive_lattice(tube, LatticeType::hcp, 0.05);
  for (const Vec<3>& x : fill.x)
    ASSERT_TRUE(tube.contains(x)) << x.transpose();
  EXPECT_GT(fill.x.size(), 1000u);
}

TEST(PrimitiveLatticeFill, CubicFillIsSymmetricAboutTheCentre) {
  const auto expect_centred = [](const auto& fill, const auto& centre, double radius) {
    EXPECT_LT((centroid(fill.x) - centre).norm(), 1e-12 * radius)
        << (centroid(fill.x) - centre).transpose();
  };
  const CylinderShape cylinder(Vec<3>(0.1, 0.2, 0.3), Vec<3>::UnitY(), 0.5, 2.0, 0.2);
  expect_centred(fill_primitive_lattice(cylinder, LatticeType::cubic, 0.03), cylinder.centre(),
                 0.5);
  const CylinderShape tilted(Vec<3>(0.1, 0.2, 0.3), tilted_axis, 0.5, 2.0);
  expect_centred(fill_primitive_lattice(tilted, LatticeType::cubic, 0.03), tilted.centre(), 0.5);
  const SphereShape sphere(Vec<3>(1, -1, 2), 1.0, 0.5);
  expect_centred(fill_primitive_lattice(sphere, LatticeType::cubic, 0.04), sphere.centre, 1.0);
  const DiscShape annulus(Vec<2>(0.05, 0.0), 0.04, 0.03);
  expect_centred(fill_primitive_lattice(annulus, LatticeType::cubic, 0.0007), annulus.centre, 0.04);
}

TEST(PrimitiveLatticeFill, BoxOnTheHcpLattice) {
  const BoxShape<3> box(Vec<3>(0, 0, 0), Vec<3>(1, 0.5, 0.25));
  const PrimitiveFill<3> fill = fill_primitive_lattice(box, LatticeType::hcp, 0.05);
  EXPECT_LT(std::abs(checked_raw_error(fill, 0.125)), 0.05);
  const BoxShape<2> rectangle(Vec<2>(0, 0), Vec<2>(1, 0.5));
  const PrimitiveFill<2> area = fill_primitive_lattice(rectangle, LatticeType::hcp, 0.02);
  EXPECT_LT(std::abs(checked_raw_error(area, 0.5)), 0.05);
}

TEST(PrimitiveLatticeFill, RefusesASpacingThatDoesNotResolveTheShape) {
  // A sphere of radius 10 mm at a spacing of 12 mm (a spacing in the wrong unit would do the
  // same): 2 x 2 x 2 lattice points at (+-6, +-6, +-6) mm, 10.4 mm from the centre, none inside.
  const SphereShape sphere(Vec<3>::Zero(), 0.01);
  try {
    fill_primitive_lattice(sphere, LatticeType::cubic, 0.012);
    FAIL() << "a lattice with no point in the sphere was accepted";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("sphere (radius 0.01 m): no lattice point"), std::string::npos)
        << message;
  }
  // At 19 mm the one point is the centre, standing for 6.9e-6 m^3 of the 4.2e-6: 64 % over.
  try {
    fill_primitive_lattice(sphere, LatticeType::cubic, 0.019);
    FAIL() << "a lattice volume 64 % off was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("does not resolve the shape: 1 particles"),
              std::string::npos)
        << error.what();
  }
  EXPECT_THROW(fill_primitive_lattice(sphere, LatticeType::cubic, 0.0), std::invalid_argument);
  EXPECT_NO_THROW(fill_primitive_lattice(sphere, LatticeType::cubic, 0.002));
}

// ---- polar fills ----------------------------------------------------------------------------

/// The particles of a polar fill about centre, by ring radius (to 1e-9 of the outer radius).
std::map<long, long> ring_counts(const std::vector<Vec<2>>& x, const Vec<2>& centre, double outer) {
  std::map<long, long> counts;
  for (const Vec<2>& p : x)
    ++counts[std::lround((p - centre).norm() / outer * 1e9)];
  return counts;
}

TEST(PolarFill, ArcSpacingWithin10PercentOfTheSpacing) {
  for (const auto& [inner, outer, spacing] :
       {std::tuple{0.0, 1.0, 0.1}, std::tuple{0.03, 0.04, 0.001}, std::tuple{0.2, 1.0, 0.05}}) {
    const DiscShape disc(Vec<2>(0.5, -0.5), outer, inner);
    const PrimitiveFill<2> fill = fill_polar(disc, spacing);
    const std::map<long, long> counts = ring_counts(fill.x, disc.centre, outer);
    const long rings = std::lround((outer - inner) / spacing);
    ASSERT_EQ(counts.size(), static_cast<std::size_t>(rings)) << disc.describe();
    double previous = inner;
    for (const auto& [key, count] : counts) {
      const double radius = static_cast<double>(key) * 1e-9 * outer;
      const double arc = 2.0 * pi * radius / static_cast<double>(count);
      EXPECT_NEAR(arc / spacing, 1.0, 0.1) << disc.describe() << ", ring at " << radius;
      // Rings spacing apart, the first and last half a spacing in from the edges.
      EXPECT_NEAR(radius - previous, previous == inner ? 0.5 * spacing : spacing, 1e-9 * outer);
      previous = radius;
    }
    EXPECT_NEAR(outer - previous, 0.5 * spacing, 1e-9 * outer);
  }
}

TEST(PolarFill, AnnulusAndDiscHoldTheAnalyticCount) {
  // The rubber ring of case C3 (docs/validation.md) at 1 mm: 10 rings at 30.5, ..., 39.5 mm with 2
  // pi r / 1 mm = 191.6, 197.9, 204.2, 210.5 (210.487), 216.8, 223.1, 229.3, 235.6, 241.9, 248.2
  // particles, rounded to the count whose arc spacing is closest to 1 mm: 192 + 198 + 204 + 210 +
  // 217 + 223 + 229 + 236 + 242 + 248.
  const DiscShape ring(Vec<2>(0.05, 0.0), 0.04, 0.03);
  const PrimitiveFill<2> fill = fill_polar(ring, 0.001);
  EXPECT_EQ(fill.x.size(), 2199u);
  EXPECT_NEAR(compensated_sum(fill.volume), ring.volume(), 1e-12 * ring.volume());
  // A disc of 10 spacings: rings at (k + 1/2) s with 2 pi r / s = pi (2k + 1): 3 + 9 + 16 + 22 +
  // 28 + 35 + 41 + 47 + 53 + 60.
  EXPECT_EQ(fill_polar(DiscShape(Vec<2>::Zero(), 1.0), 0.1).x.size(), 314u);
  const std::vector<PolarRing> rings = polar_rings(0.0, 1.0, 0.1);
  ASSERT_EQ(rings.size(), 10u);
  EXPECT_EQ(rings[0].count, 3);
  EXPECT_EQ(rings[9].count, 60);
  EXPECT_NEAR(rings[1].phase, pi / 9.0, 1e-15) << "odd rings turned by half a step";
}

TEST(PolarFill, EachParticleHoldsItsShareOfItsRing) {
  const DiscShape disc(Vec<2>::Zero(), 1.0);
  const PrimitiveFill<2> fill = fill_polar(disc, 0.1);
  const double dr = 0.1;
  for (std::size_t i = 0; i < fill.x.size(); ++i) {
    const double r = fill.x[i].norm();
    const long count = polar_rings(0.0, 1.0, 0.1)[static_cast<std::size_t>(r / dr)].count;
    ASSERT_NEAR(fill.volume[i], 2.0 * pi * r * dr / static_cast<double>(count), 1e-14) << r;
  }
}

TEST(PolarFill, CylinderIsLayersOfRingsAlongItsAxis) {
  // Taylor bar (docs/validation.md, case D1): radius 3.2 mm, length 32.4 mm, at 0.4 mm: 8 rings, 81
  // layers.
  const Vec<3> base(0.0, 0.0, 0.001);
  for (const Vec<3>& axis : {Vec<3>(0, 0, 1), tilted_axis}) {
    const CylinderShape bar(base, axis, 0.0032, 0.0324);
    const PrimitiveFill<3> fill = fill_polar(bar, 0.0004);
    const PrimitiveFill<2> section = fill_polar(DiscShape(Vec<2>::Zero(), 0.0032), 0.0004);
    EXPECT_EQ(fill.x.size(), 81u * section.x.size());
    EXPECT_NEAR(compensated_sum(fill.volume), bar.volume(), 1e-12 * bar.volume());
    EXPECT_LT((centroid(fill.x) - bar.centre()).norm(), 1e-12 * 0.0032);
    for (const Vec<3>& x : fill.x) {
      ASSERT_TRUE(bar.contains(x)) << x.transpose();
      // Layers at (j + 1/2) 0.4 mm from the base.
      const double z = (x - base).dot(axis) / 0.0004 - 0.5;
      ASSERT_NEAR(z, std::round(z), 1e-9) << x.transpose();
    }
  }
  // The outermost ring lies half a spacing in from the mantle: a smooth round surface.
  const CylinderShape tube(Vec<3>::Zero(), Vec<3>::UnitX(), 0.04, 0.01, 0.03);
  const PrimitiveFill<3> fill = fill_polar(tube, 0.001);
  EXPECT_EQ(fill.x.size(), 10u * 2199u);
  double outermost = 0.0;
  for (const Vec<3>& x : fill.x)
    outermost = std::max(outermost, std::hypot(x[1], x[2]));
  EXPECT_NEAR(outermost, 0.0395, 1e-15);
}

TEST(PolarFill, SymmetricAboutTheCentre) {
  const DiscShape annulus(Vec<2>(0.05, -0.02), 0.04, 0.03);
  EXPECT_LT((centroid(fill_polar(annulus, 0.001).x) - annulus.centre).norm(), 1e-12 * 0.04);
  const DiscShape disc(Vec<2>(-3, 2), 1.0);
  EXPECT_LT((centroid(fill_polar(disc, 0.03).x) - disc.centre).norm(), 1e-12);
}

/// The distance from each particle to its nearest neighbour, in spacings (brute force).
std::vector<double> nearest_neighbour_distances(const std::vector<Vec<3>>& x, double spacing) {
  std::vector<double> nearest(x.size(), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      const double d = (x[i] - x[j]).norm() / spacing;
      nearest[i] = std::min(nearest[i], d);
      nearest[j] = std::min(nearest[j], d);
    }
  std::sort(nearest.begin(), nearest.end());
  return nearest;
}

TEST(PolarFill, SphereIsShellsWhoseParticlesAreASpacingApart) {
  const SphereShape ball(Vec<3>(0.1, -0.2, 0.3), 1.0);
  const double spacing = 0.1;
  const PrimitiveFill<3> fill = fill_polar(ball, spacing);
  // The centre: one particle per octant of the ball of radius dr, at its centroid.
  int central = 0;
  for (const Vec<3>& x : fill.x)
    if ((x - ball.centre).norm() < spacing) {
      ++central;
      EXPECT_NEAR(((x - ball.centre).cwiseAbs() - Vec<3>::Constant(0.375 * spacing)).norm(), 0.0,
                  1e-12);
    }
  EXPECT_EQ(central, 8);
  // None within a quarter spacing of a coordinate plane through the centre (case_builder's rule
  // for symmetry planes).
  double closest = 1.0;
  for (const Vec<3>& x : fill.x)
    closest = std::min(closest, (x - ball.centre).cwiseAbs().minCoeff());
  EXPECT_GT(closest, 0.3 * spacing);
  // About 4/3 pi (R / s)^3 = 4189 particles; 4176 measured.
  EXPECT_NEAR(static_cast<double>(fill.x.size()), 4.0 / 3.0 * pi * 1000.0, 0.01 * 4189.0);
  EXPECT_NEAR(compensated_sum(fill.volume), ball.volume(), 1e-12 * ball.volume());
  // The outer shell half a shell spacing in from the surface, everywhere; 10 shells in all.
  double outermost = 0.0;
  std::map<long, int> shells;
  for (const Vec<3>& x : fill.x) {
    const double r = (x - ball.centre).norm();
    outermost = std::max(outermost, r);
    if (r > spacing) ++shells[std::lround((r / spacing - 0.5) * 1e6)];
  }
  EXPECT_NEAR(outermost, 1.0 - 0.5 * spacing, 1e-12);
  EXPECT_EQ(shells.size(), 9u) << "the shells about the central ball of 8";
  for (const auto& [shell, count] : shells)
    EXPECT_EQ(shell % 1000000, 0) << "every particle on a shell r_k = (k + 1/2) dr";
  // Neighbours about a spacing apart: 95 % within 7 % (0.940 to 1.06 measured), none nearer
  // than 0.678 s (measured).
  const std::vector<double> nearest = nearest_neighbour_distances(fill.x, spacing);
  EXPECT_GE(nearest.front(), 0.65);
  EXPECT_GE(nearest[nearest.size() / 20], 0.93);
  EXPECT_LE(nearest[nearest.size() * 19 / 20], 1.06);
  EXPECT_LE(nearest.back(), 1.07);
  // A particle's volume is its band's share: 0.52 to 1.38 s^3 (0.52: an octant of the centre).
  for (const double v : fill.volume) {
    EXPECT_GT(v, 0.5 * spacing * spacing * spacing);
    EXPECT_LT(v, 1.4 * spacing * spacing * spacing);
  }
}

TEST(PolarFill, SphereIsMirrorSymmetricAboutTheCoordinatePlanesWithNoParticleOnThem) {
  const SphereShape shell(Vec<3>(0.5, 0.25, -1.0), 0.01, 0.004);
  const double spacing = 0.0007;
  const PrimitiveFill<3> fill = fill_polar(shell, spacing);
  EXPECT_NEAR(compensated_sum(fill.volume), shell.volume(), 1e-12 * shell.volume());
  // The particles by their offset from the centre (to 1e-6 of the spacing), with their volumes.
  std::map<std::tuple<long, long, long>, double> offsets;
  const auto key = [&](const Vec<3>& d) {
    return std::tuple{std::lround(d[0] / spacing * 1e6), std::lround(d[1] / spacing * 1e6),
                      std::lround(d[2] / spacing * 1e6)};
  };
  for (std::size_t i = 0; i < fill.x.size(); ++i) {
    const Vec<3> d = fill.x[i] - shell.centre;
    EXPECT_GT(d.cwiseAbs().minCoeff(), 0.25 * spacing) << "a particle next to a coordinate plane";
    const double r = d.norm();
    EXPECT_GT(r, shell.inner_radius);
    EXPECT_LT(r, shell.radius);
    offsets[key(d)] = fill.volume[i];
  }
  ASSERT_EQ(offsets.size(), fill.x.size()) << "no two particles at one place";
  for (const auto& [offset, volume] : offsets)
    for (const auto& flip : {Vec<3>(-1, 1, 1), Vec<3>(1, -1, 1), Vec<3>(1, 1, -1)}) {
      const Vec<3> d(std::get<0>(offset) * spacing * 1e-6, std::get<1>(offset) * spacing * 1e-6,
                     std::get<2>(offset) * spacing * 1e-6);
      const auto mirror = offsets.find(key(d.cwiseProduct(flip)));
      ASSERT_NE(mirror, offsets.end()) << "the mirror image of " << d.transpose();
      EXPECT_NEAR(mirror->second, volume, 1e-12 * volume);
    }
}

TEST(PolarFill, RefusesASpacingThatDoesNotResolveTheShape) {
  // One ring of one particle for a disc of radius 1 mm at a spacing of 1 cm.
  try {
    fill_polar(DiscShape(Vec<2>::Zero(), 0.001), 0.01);
    FAIL() << "a polar fill of one particle was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("disc (radius 0.001 m): spacing 0.01"),
              std::string::npos)
        << error.what();
  }
  EXPECT_THROW(fill_polar(CylinderShape(Vec<3>::Zero(), Vec<3>::UnitZ(), 1.0, 1.0), 0.0),
               std::invalid_argument);
  EXPECT_THROW(polar_rings(0.5, 0.5, 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace shard
