// D1 (docs/validation.md): the Taylor bar of the sample samples/taylor-bar, run from its own CI
// case file (spacing 0.8 mm, 2000 particles): a copper cylinder (L0 = 32.4 mm, R0 = 3.2 mm,
// bilinear plasticity) strikes a rigid frictionless wall at 227 m/s. Checked: the initial kinetic
// energy 239.8 J [computed] to 1e-3 (the polar fill's volumes add up to the cylinder's), momentum
// normal to the wall unchanged (the wall is frictionless), the bar at rest on the wall at 80 us,
// and the final length and mushroom radius against the reference computations (21.5 mm and
// 7.1 mm; accepted within 3 % at converged resolution: test_taylor_bar_converged). The length
// and radius are measured as samples/taylor-bar/measure.sh does (taylor_bar_run.hpp).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <tuple>

#include "support/validation_record.hpp"
#include "taylor_bar_run.hpp"

namespace shard {
namespace {

using testing::run_taylor_bar;
using testing::TaylorBarResult;

TEST(TaylorBar, StandardSphAtCiResolution) {
  const TaylorBarResult bar = run_taylor_bar("taylor-bar-ci.toml", "standard");
  EXPECT_NEAR(bar.initial_kinetic_energy, 239.8, 0.24);  // docs/validation.md, case D1, 1e-3
  EXPECT_LT(bar.final_kinetic_energy, 0.01 * bar.initial_kinetic_energy) << "at rest at 80 us";
  EXPECT_LT(bar.lateral_momentum, 1e-9) << "axisymmetric, frictionless wall";
  EXPECT_GT(bar.lowest_gap, -1e-12) << "no particle through the wall";
  // At 4 particles across the radius the length is within 3 % of 21.5 mm and the radius within
  // 10 % of 7.1 mm (measured 21.52 mm and 6.52 mm; the sample's README gives the finer
  // resolutions; test_taylor_bar_converged checks both within 3 % at 0.267 mm with
  // total-Lagrangian SPH).
  EXPECT_NEAR(bar.length / 0.0215, 1.0, 0.03);
  EXPECT_NEAR(bar.radius / 0.0071, 1.0, 0.10);
}

// D1 on an unstructured fill (samples/taylor-bar/taylor-bar-mesh-ci.toml): the bar is Gmsh's
// tetrahedral mesh of taylor-bar.geo at 1.6 mm, one particle per cell (1537 particles). Cell
// centroids start nearer the wall than half a spacing (the wall's offset); the wall must hold them
// where they are. Before it did, it threw them off at about the offset over the time step and the
// run ended with 29 % more energy than it started with (290 % at cfl 0.1). Measured now: -2.3 %
// (the wall's inelastic stops, as the polar bar's -2.9 %), length 21.56 mm, radius 6.03 mm
// (-15 %: a faceted bar 1.5 % thinner than the cylinder, at 0.88 mm mean spacing; the README
// gives the finer mesh fills). The initial kinetic energy is the faceted volume's: 232.9 J.
TEST(TaylorBar, AnUnstructuredMeshFillKeepsItsEnergyOnTheWall) {
  const TaylorBarResult bar = run_taylor_bar("taylor-bar-mesh-ci.toml", "standard");
  EXPECT_NEAR(bar.initial_kinetic_energy / 239.8, 1.0, 0.035);  // faceting: measured -2.9 %
  EXPECT_LT(bar.energy_change, 0.0) << "the wall only takes energy";
  EXPECT_GT(bar.energy_change, -0.05);
  EXPECT_LT(bar.final_kinetic_energy, 0.01 * bar.initial_kinetic_energy) << "at rest at 80 us";
  EXPECT_LT(bar.lowest_initial_gap, 0.0) << "the case must start with centroids inside the offset";
  EXPECT_GT(bar.lowest_gap, bar.lowest_initial_gap - 1e-12) << "held, none pushed deeper";
  EXPECT_NEAR(bar.length / 0.0215, 1.0, 0.03);
  EXPECT_NEAR(bar.radius / 0.0071, 1.0, 0.20);
}

// D1 as a quarter model (samples/taylor-bar/taylor-bar-quarter-ci.toml): symmetry planes x = 0
// and y = 0 (boundaries/image_particles.hpp) and the rigid wall. The quarter must give the whole
// lattice bar's length and radius (measured: 20.99 mm and 7.09 mm for both, to round-off), with
// a quarter of its kinetic energy.
TEST(TaylorBar, AQuarterModelWithSymmetryPlanesGivesTheWholeBar) {
  const TaylorBarResult quarter = run_taylor_bar("taylor-bar-quarter-ci.toml", "standard");
  const TaylorBarResult whole = run_taylor_bar("taylor-bar-quarter-ci.toml", "standard", true);
  EXPECT_NEAR(quarter.length, whole.length, 1e-9);
  EXPECT_NEAR(quarter.radius, whole.radius, 1e-9);
  EXPECT_NEAR(4.0 * quarter.initial_kinetic_energy / whole.initial_kinetic_energy, 1.0, 1e-12);
  EXPECT_NEAR(4.0 * quarter.final_kinetic_energy, whole.final_kinetic_energy,
              1e-6 * whole.initial_kinetic_energy);
  EXPECT_GT(quarter.lowest_gap, -1e-12) << "no particle through the wall";
  EXPECT_NEAR(whole.length / 0.0215, 1.0, 0.03);
  EXPECT_NEAR(whole.radius / 0.0071, 1.0, 0.10);
}

// The same quarter with total-lagrangian SPH, which mirrors its own reference bonds across the
// planes (formulations/total_lagrangian.hpp, "Symmetry planes"): again the whole lattice bar's
// figures to round-off (measured: 21.54 mm and 5.12 mm for both, 11 761 steps; the lattice bar,
// total-lagrangian without reference updates, its radius too small: samples/taylor-bar).
TEST(TaylorBar, ATotalLagrangianQuarterModelGivesTheWholeBar) {
  const TaylorBarResult quarter = run_taylor_bar("taylor-bar-quarter-ci.toml", "total-lagrangian");
  const TaylorBarResult whole =
      run_taylor_bar("taylor-bar-quarter-ci.toml", "total-lagrangian", true);
  EXPECT_NEAR(quarter.length, whole.length, 1e-9);
  EXPECT_NEAR(quarter.radius, whole.radius, 1e-9);
  EXPECT_NEAR(4.0 * quarter.initial_kinetic_energy / whole.initial_kinetic_energy, 1.0, 1e-12);
  EXPECT_NEAR(4.0 * quarter.final_kinetic_energy, whole.final_kinetic_energy,
              1e-6 * whole.initial_kinetic_energy);
  EXPECT_NEAR(4.0 * quarter.energy_change * quarter.initial_kinetic_energy,
              whole.energy_change * whole.initial_kinetic_energy,
              1e-6 * whole.initial_kinetic_energy);
  EXPECT_GT(quarter.lowest_gap, -1e-12) << "no particle through the wall";
  EXPECT_LT(whole.final_kinetic_energy, 0.01 * whole.initial_kinetic_energy) << "at rest";
}

// D1 with moving-referential SPH (formulations/moving_referential.hpp), 3D solid with strength:
// the same acceptance as standard at this resolution (measured 21.53 mm and 6.48 mm, against
// standard's 21.52 and 6.50).
TEST(TaylorBar, MovingReferentialAtCiResolution) {
  const TaylorBarResult bar = run_taylor_bar("taylor-bar-ci.toml", "moving-referential");
  EXPECT_LT(bar.final_kinetic_energy, 0.01 * bar.initial_kinetic_energy) << "at rest at 80 us";
  // The referential term is not pair-antisymmetric where the densities differ: measured 4.5e-5
  // kg m/s, 2e-5 of the impact momentum M V = 2.11 kg m/s.
  EXPECT_LT(bar.lateral_momentum, 1e-4) << "axisymmetric, frictionless wall";
  EXPECT_GT(bar.lowest_gap, -1e-12) << "no particle through the wall";
  // The figures for scripts/validate against D1's acceptance, 3 % (docs/validation.md, D1; this
  // test holds the radius to 10 % at the CI resolution). The sample runs standard SPH.
  for (const auto& [figure, value, reference] :
       {std::tuple{"final_length", bar.length, 0.0215}, {"mushroom_radius", bar.radius, 0.0071}})
    testing::print_validation({"D1", figure, "moving-referential", 1e3 * value, 1e3 * reference,
                               0.03, testing::ValidationKind::relative, "mm", 0.0008, 0,
                               bar.steps});
  EXPECT_NEAR(bar.length / 0.0215, 1.0, 0.03);
  EXPECT_NEAR(bar.radius / 0.0071, 1.0, 0.10);
}

// D2 (docs/validation.md): the Johnson & Cook (1983) OFHC copper test from the sample's CI case
// (spacing 0.95 mm, 1350 particles): Johnson-Cook strength with plastic heating, Mie-Grueneisen
// EOS. Accepted: final length in [0.62, 0.70] L0 (measured 0.638 L0; Johnson & Cook's computation
// 0.678 L0); the impact-face diameter (measured 1.78 D0) within 10 % at this resolution.
TEST(TaylorBar, JohnsonCookCopperAtCiResolution) {
  constexpr double L0 = 0.0254, D0 = 0.00762;
  const TaylorBarResult bar = run_taylor_bar("taylor-bar-johnson-cook-ci.toml", "standard");
  const double kinetic = 0.5 * 8960.0 * M_PI * 0.25 * D0 * D0 * L0 * 190.0 * 190.0;  // [computed]
  EXPECT_NEAR(bar.initial_kinetic_energy / kinetic, 1.0, 1e-3);
  EXPECT_LT(bar.final_kinetic_energy, 0.01 * bar.initial_kinetic_energy) << "at rest at 100 us";
  std::printf(
      "D2: length %.3f L0 (measured 0.638, JC computed 0.678), face diameter %.2f D0 "
      "(measured 1.78)\n",
      bar.length / L0, 2 * bar.radius / D0);
  EXPECT_GE(bar.length / L0, 0.62);
  EXPECT_LE(bar.length / L0, 0.70);
  EXPECT_NEAR(2 * bar.radius / D0 / 1.78, 1.0, 0.10);
}

}  // namespace
}  // namespace shard
