// Case files with primitive shapes built into models: the particle counts the fills give, masses
// that add up to density times the exact volume, the shapes where the case puts them, and a
// spacing that does not resolve a shape refused with the body's name.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "shard/case/case_reader.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/preprocessor/compensated_sum.hpp"
#include "shard/preprocessor/primitive_fill.hpp"

namespace shard {
namespace {

using std::numbers::pi;

std::string case_text(int dimension, const std::string& bodies) {
  return "[run]\ndimension = " + std::to_string(dimension) +
         "\nend_time = 1e-6\n\n[[materials]]\nname = \"solid\"\n\n" + bodies;
}

std::string body(const std::string& name, const std::string& shape, double spacing,
                 double density) {
  return "[[bodies]]\nname = \"" + name +
         "\"\nmaterial = \"solid\"\nspacing = " + std::to_string(spacing) +
         "\ndensity = " + std::to_string(density) +
         "\nspecific_internal_energy = 0\nshape = " + shape + "\n\n";
}

template <int Dim>
Model<Dim> build(const std::string& text) {
  return build_model<Dim>(read_case_string(text, "case.toml"));
}

template <int Dim>
double total_mass(const Model<Dim>& model) {
  return compensated_sum(model.particles.m);
}

TEST(PrimitiveShapeCase, TaylorBarCylinderOnRings) {
  // docs/validation.md, case D1: a copper bar of radius 3.2 mm and length 32.4 mm standing on z =
  // 0, at 0.4 mm: 81 layers of 8 rings at (k + 1/2) 0.4 mm holding 3, 9, 16, 22, 28, 35, 41 and 47
  // particles (the counts whose arc spacing is closest to 0.4 mm: 2 pi (k + 1/2) = 3.1, 9.4,
  // ..., 47.1).
  const Model<3> model = build<3>(case_text(
      3, body("bar",
              "{ type = \"cylinder\", base_centre = [0, 0, 0], axis = \"z\", radius = 0.0032, "
              "length = 0.0324, fill = \"polar\" }",
              0.0004, 8930.0)));
  EXPECT_EQ(model.particles.size(), 81u * (3 + 9 + 16 + 22 + 28 + 35 + 41 + 47));
  const double volume = pi * 0.0032 * 0.0032 * 0.0324;
  EXPECT_NEAR(total_mass(model), 8930.0 * volume, 1e-12 * 8930.0 * volume);
  for (const Vec<3>& x : model.particles.x) {
    ASSERT_GT(x[2], 0.0);
    ASSERT_LT(x[2], 0.0324);
    ASSERT_LT(std::hypot(x[0], x[1]), 0.0032);
  }
}

// The quarter Taylor bar D1 (samples/taylor-bar/taylor-bar-quarter-ci.toml) with fill = "relaxed":
// the builder keeps x > 0, y > 0 of the whole relaxed bar, which is mirror-symmetric about those
// planes (relaxed_fill.hpp), so the quarter is a quarter of it: 520 of its 2080 particles, a
// quarter of its mass, and every kept particle one of the whole fill's.
TEST(PrimitiveShapeCase, QuarterTaylorBarTakesTheRelaxedFill) {
  const std::string bar =
      "{ type = \"cylinder\", base_centre = [0, 0, 0], axis = \"z\", radius = 0.0032, "
      "length = 0.0324, fill = \"relaxed\" }";
  const std::string planes =
      "[[boundaries]]\ntype = \"symmetry-plane\"\npoint = [0, 0, 0]\nnormal = [1, 0, 0]\n\n"
      "[[boundaries]]\ntype = \"symmetry-plane\"\npoint = [0, 0, 0]\nnormal = [0, 1, 0]\n";
  const Model<3> whole = build<3>(case_text(3, body("bar", bar, 0.0008, 8930.0)));
  const Model<3> quarter = build<3>(case_text(3, body("bar", bar, 0.0008, 8930.0) + planes));
  ASSERT_EQ(whole.particles.size(), 2080u);
  EXPECT_EQ(quarter.particles.size(), 520u);
  EXPECT_NEAR(total_mass(quarter), 0.25 * total_mass(whole), 1e-12 * total_mass(whole));
  for (const Vec<3>& x : quarter.particles.x) {
    EXPECT_GT(x[0], 0.0);
    EXPECT_GT(x[1], 0.0);
    double nearest = 1.0;
    for (const Vec<3>& y : whole.particles.x)
      nearest = std::min(nearest, (x - y).norm());
    EXPECT_LT(nearest, 1e-12 * 0.0008) << "a quarter particle that the whole bar lacks";
  }
}

TEST(PrimitiveShapeCase, CylinderByItsCentreAlongADirection) {
  const Vec<3> centre(0.1, 0.2, 0.3);
  const Vec<3> axis = Vec<3>(0, 3, 4) / 5.0;
  const Model<3> model = build<3>(case_text(
      3, body("tube",
              "{ type = \"cylinder\", centre = [0.1, 0.2, 0.3], axis = [0, 3, 4], radius = 0.01, "
              "inner_radius = 0.005, length = 0.04 }",
              0.001, 2700.0)));
  const CylinderShape tube(centre - 0.02 * axis, axis, 0.01, 0.04, 0.005);
  EXPECT_EQ(
      model.particles.size(),
      fill_primitive_lattice(tube, LatticeType::cubic, 0.001, LatticeLayout{true, {}}).x.size());
  EXPECT_NEAR(total_mass(model), 2700.0 * tube.volume(), 1e-12 * 2700.0 * tube.volume());
  for (const Vec<3>& x : model.particles.x)
    ASSERT_TRUE(tube.contains(x)) << x.transpose();
}

TEST(PrimitiveShapeCase, CollidingRubberRingsAsAnnuli) {
  // docs/validation.md, case C3: two rings of radii 30 and 40 mm centred at x = +-50 mm, on rings 1
  // mm apart: 192 + 198 + 204 + 210 + 217 + 223 + 229 + 236 + 242 + 248 = 2199 particles each
  // (test_primitive_shapes.cpp, PolarFill.AnnulusAndDiscHoldTheAnalyticCount).
  const std::string ring = ", inner_radius = 0.03, outer_radius = 0.04, fill = \"polar\" }";
  const Model<2> model = build<2>(case_text(
      2, body("left", "{ type = \"annulus\", centre = [-0.05, 0]" + ring, 0.001, 1010.0) +
             body("right", "{ type = \"annulus\", centre = [0.05, 0]" + ring, 0.001, 1010.0)));
  ASSERT_EQ(model.body_names.size(), 2u);
  EXPECT_EQ(model.particles.size(), 2u * 2199u);
  const double area = pi * (0.04 * 0.04 - 0.03 * 0.03);
  EXPECT_NEAR(total_mass(model), 2.0 * 1010.0 * area, 1e-12 * 1010.0 * area);
  for (std::size_t i = 0; i < model.particles.size(); ++i) {
    const Vec<2> centre(model.particles.body[i] == 0 ? -0.05 : 0.05, 0.0);
    const double r = (model.particles.x[i] - centre).norm();
    ASSERT_GT(r, 0.03);
    ASSERT_LT(r, 0.04);
  }
}

TEST(PrimitiveShapeCase, PlateOnWholeCellsAndSphereOnHcp) {
  // A 200 x 100 x 10 mm plate with its normal along y, at 2.5 mm: 80 x 4 x 40 whole cells.
  const Model<3> model = build<3>(case_text(
      3, body("plate",
              "{ type = \"plate\", centre = [0, -0.005, 0], normal = \"y\", lengths = [0.2, 0.1], "
              "thickness = 0.01 }",
              0.0025, 7850.0) +
             body("ball",
                  "{ type = \"sphere\", centre = [0, 0.02, 0], radius = 0.01, fill = "
                  "\"hcp\" }",
                  0.001, 1000.0)));
  std::size_t plate = 0;
  double plate_mass = 0.0, ball_mass = 0.0;
  for (std::size_t i = 0; i < model.particles.size(); ++i) {
    if (model.particles.body[i] == 0) {
      ++plate;
      plate_mass += model.particles.m[i];
      ASSERT_LT(std::abs(model.particles.x[i][1] + 0.005), 0.005);
      ASSERT_LT(std::abs(model.particles.x[i][0]), 0.1);
      ASSERT_LT(std::abs(model.particles.x[i][2]), 0.05);
    } else {
      ball_mass += model.particles.m[i];
    }
  }
  EXPECT_EQ(plate, 80u * 4u * 40u);
  EXPECT_NEAR(plate_mass, 7850.0 * 0.2 * 0.1 * 0.01, 1e-12 * 7850.0 * 2e-4);
  const double ball_volume = 4.0 / 3.0 * pi * 1e-6;
  EXPECT_NEAR(ball_mass, 1000.0 * ball_volume, 1e-12 * 1000.0 * ball_volume);
}

TEST(PrimitiveShapeCase, DiscAndRectangleIn2D) {
  const Model<2> model = build<2>(case_text(
      2, body("disc", "{ type = \"disc\", centre = [0, 0], radius = 0.01 }", 0.0005, 2.0) +
             body("floor", "{ type = \"plate\", centre = [0, -0.02], size = [0.04, 0.01] }", 0.0005,
                  3.0)));
  const double disc = 2.0 * pi * 1e-4, floor = 3.0 * 0.04 * 0.01;
  EXPECT_NEAR(total_mass(model), disc + floor, 1e-12 * (disc + floor));
}

// A relaxed disc in 2D (relaxed_fill.hpp), whole and as a quarter model on the symmetry lines
// through its centre: the quarter is a quarter of the whole (the fill is mirror-symmetric about
// them), its mass a quarter of density times pi R^2.
TEST(PrimitiveShapeCase, RelaxedDiscIn2DWholeAndAsAQuarter) {
  const std::string disc = body(
      "disc", "{ type = \"disc\", centre = [0.001, 0.002], radius = 0.01, fill = \"relaxed\" }",
      0.001, 2.0);
  const std::string planes =
      "[[boundaries]]\ntype = \"symmetry-plane\"\npoint = [0.001, 0.002]\nnormal = [1, 0]\n\n"
      "[[boundaries]]\ntype = \"symmetry-plane\"\npoint = [0.001, 0.002]\nnormal = [0, 1]\n";
  const Model<2> whole = build<2>(case_text(2, disc));
  const Model<2> quarter = build<2>(case_text(2, disc + planes));
  const double mass = 2.0 * pi * 1e-4;
  EXPECT_NEAR(total_mass(whole), mass, 1e-12 * mass);
  EXPECT_NEAR(total_mass(quarter), 0.25 * mass, 1e-12 * mass);
  EXPECT_EQ(4 * quarter.particles.size(), whole.particles.size());
}

TEST(PrimitiveShapeCase, RefusesASpacingThatDoesNotResolveTheShapeNamingTheBody) {
  // A spacing in millimetres where metres are meant.
  const std::string text = case_text(
      3, body("ball", "{ type = \"sphere\", centre = [0, 0, 0], radius = 0.01 }", 1.0, 1000.0));
  try {
    build<3>(text);
    FAIL() << "a sphere of radius 1 cm at a spacing of 1 m was filled";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()).rfind("body 'ball': sphere (radius 0.01 m): ", 0), 0u)
        << error.what();
  }
}

TEST(PrimitiveShapeCase, LatticeCylinderHasItsEndLayersHalfAPitchInsideForAnySpacing) {
  // Issue 29: D2's bar, 25.4 mm long, at 0.381 mm (66.7 spacings). round(L / s) = 67 layers, the
  // pitch fitted to L / 67, so the first layer stands half a pitch (0.1896 mm) above the base and
  // the last half a pitch below the top, where the centred lattice of pitch s had them 0.127 mm
  // in (the margins (L - 66 s) / 2). Across the diameter, 20 points (7.62 / 0.381 exactly).
  const double length = 0.0254, radius = 0.00381, spacing = 0.000381;
  const Model<3> model = build<3>(case_text(
      3, body("bar",
              "{ type = \"cylinder\", base_centre = [0, 0, 0], axis = \"z\", radius = 0.00381, "
              "length = 0.0254, fill = \"lattice\" }",
              spacing, 8960.0)));
  double lowest = 1.0, highest = -1.0, widest = 0.0;
  for (const Vec<3>& x : model.particles.x) {
    lowest = std::min(lowest, x[2]);
    highest = std::max(highest, x[2]);
    widest = std::max(widest, std::abs(x[0]));
  }
  const double pitch = length / 67.0;
  EXPECT_NEAR(lowest, 0.5 * pitch, 1e-12);
  EXPECT_NEAR(highest, length - 0.5 * pitch, 1e-12);
  EXPECT_NEAR(widest, radius - 0.5 * spacing, 1e-12) << "the outermost point on the x axis";
  const double volume = pi * radius * radius * length;
  EXPECT_NEAR(total_mass(model), 8960.0 * volume, 1e-12 * 8960.0 * volume);
}

TEST(PrimitiveShapeCase, LatticeOnSymmetryPlanesThroughTheCentreIsShiftedOffThemAndSaysSo) {
  // A bar of radius 3.81 mm at 0.357 mm (10.67 spacings across the radius): 21 points across x
  // and y, centred, put a row on x = 0 and y = 0, which the builder refused before. It now lays
  // 22 (an even count, the lattice shifted by half a pitch), keeps the quarter, and reports both
  // planes; the quarter's mass is a quarter of the bar's.
  const std::string bodies =
      body("bar",
           "{ type = \"cylinder\", base_centre = [0, 0, 0], axis = \"z\", radius = 0.00381, "
           "length = 0.0254, fill = \"lattice\" }",
           0.0003571875, 7830.0) +
      "[[boundaries]]\ntype = \"symmetry-plane\"\npoint = [0, 0, 0]\nnormal = [1, 0, 0]\n\n"
      "[[boundaries]]\ntype = \"symmetry-plane\"\npoint = [0, 0, 0]\nnormal = [0, 1, 0]\n";
  const std::string text = case_text(3, bodies);
  BuildReport report;
  const Model<3> model = build_model<3>(read_case_string(text, "case.toml"), &report);
  double nearest = 1.0;
  for (const Vec<3>& x : model.particles.x) {
    ASSERT_GT(x[0], 0.0);
    ASSERT_GT(x[1], 0.0);
    nearest = std::min({nearest, x[0], x[1]});
  }
  EXPECT_NEAR(nearest, 0.5 * 0.00762 / 22.0, 1e-12) << "half the fitted pitch off each plane";
  const double volume = pi * 0.00381 * 0.00381 * 0.0254;
  EXPECT_NEAR(total_mass(model), 7830.0 * volume / 4.0, 1e-12 * 7830.0 * volume);
  ASSERT_EQ(report.notes.size(), 2u);
  // The plane's entry is named by its [[boundaries]] header line.
  const auto header = static_cast<long>(text.find("[[boundaries]]"));
  const long line = 1 + std::count(text.begin(), text.begin() + header, '\n');
  EXPECT_EQ(report.notes[0],
            "body 'bar': 21 lattice points across x would put a layer on the symmetry plane of "
            "case.toml line " +
                std::to_string(line) + "; 22 are used, the lattice shifted by half a spacing");
  EXPECT_NE(report.notes[1].find("across y"), std::string::npos) << report.notes[1];
}

TEST(PrimitiveShapeCase, AnEvenLatticeCountOnASymmetryPlaneNeedsNoShiftAndNoNote) {
  // D1's bar at 0.4 mm: 16 points across (6.4 / 0.4), none on the planes; nothing to report.
  const std::string bodies =
      body("bar",
           "{ type = \"cylinder\", base_centre = [0, 0, 0], axis = \"z\", radius = 0.0032, "
           "length = 0.0324, fill = \"lattice\" }",
           0.0004, 8930.0) +
      "[[boundaries]]\ntype = \"symmetry-plane\"\npoint = [0, 0, 0]\nnormal = [1, 0, 0]\n";
  BuildReport report;
  const Model<3> model =
      build_model<3>(read_case_string(case_text(3, bodies), "case.toml"), &report);
  EXPECT_TRUE(report.notes.empty());
  // The half x > 0 of the whole lattice bar (the quarter has 4212 particles,
  // samples/taylor-bar/README.md), its nearest points half a spacing off the plane.
  EXPECT_EQ(model.particles.size(), 2u * 4212u);
  double nearest = 1.0;
  for (const Vec<3>& x : model.particles.x)
    nearest = std::min(nearest, x[0]);
  EXPECT_NEAR(nearest, 0.0002, 1e-12);
}

}  // namespace
}  // namespace shard
