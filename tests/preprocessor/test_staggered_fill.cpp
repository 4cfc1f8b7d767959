// The staggered sets of the stress-point formulation beyond boxes (staggered_fill.hpp,
// stagger_cells): a box gives stagger_box's sets; a disc gives the lattice cells inside it, with
// each node's lumped volume a quarter cell per kept cell around it; and a stress-point disc built
// from a case breathes with momentum to round-off and energy within 1 %. A periodic cell
// (stagger_periodic_box) has the box's nodes less those of its upper faces, each with a whole
// cell's volume.
#include "shard/preprocessor/staggered_fill.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <set>

#include "shard/case/case_reader.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard {
namespace {

std::set<std::pair<long, long>> keys(const std::vector<Vec<2>>& x, double unit) {
  std::set<std::pair<long, long>> set;
  for (const Vec<2>& p : x)
    set.emplace(std::lround(p[0] / unit), std::lround(p[1] / unit));
  return set;
}

TEST(StaggerCells, ABoxGivesTheBoxSets) {
  const Vec<2> min(0.0, 0.0), max(0.012, 0.006);
  const auto box = stagger_box<2>(min, max, 0.001, 2);
  const auto cells = stagger_cells<2>([](const Vec<2>&) { return true; }, min, max, 0.001, 2);
  EXPECT_EQ(keys(cells.velocity_x, 1e-6), keys(box.velocity_x, 1e-6));
  EXPECT_EQ(keys(cells.stress_x, 1e-7), keys(box.stress_x, 1e-7));
  EXPECT_DOUBLE_EQ(cells.stress_volume, box.stress_volume);
  const double total =
      std::accumulate(cells.velocity_volume.begin(), cells.velocity_volume.end(), 0.0);
  EXPECT_NEAR(total, 0.012 * 0.006, 1e-18);
}

TEST(StaggerPeriodicBox, LeavesTheUpperFacesNodesToTheImages) {
  const Vec<2> min(-0.002, 0.0), max(0.010, 0.006);  // 12 x 6 cells of 1 mm
  const auto box = stagger_box<2>(min, max, 0.001, 2);
  const auto cell = stagger_periodic_box<2>(min, max, 0.001, 2);
  EXPECT_EQ(box.velocity_x.size(), 13u * 7u);
  ASSERT_EQ(cell.velocity_x.size(), 12u * 6u);  // one node per cell
  for (const Vec<2>& x : cell.velocity_x) {
    EXPECT_LT(x[0], max[0] - 0.5e-3);
    EXPECT_LT(x[1], max[1] - 0.5e-3);
  }
  for (const double volume : cell.velocity_volume)
    EXPECT_DOUBLE_EQ(volume, 1e-6);
  EXPECT_EQ(keys(cell.stress_x, 1e-7), keys(box.stress_x, 1e-7));
  EXPECT_DOUBLE_EQ(cell.stress_volume, box.stress_volume);
}

TEST(StaggerCells, ADiscIsTheLatticeCellsInsideIt) {
  constexpr double dx = 0.001, R = 0.0105;
  const auto inside = [](const Vec<2>& x) { return x.norm() <= R; };
  const auto fill = stagger_cells<2>(inside, Vec<2>::Constant(-R), Vec<2>::Constant(R), dx, 2);
  // 21 x 21 cells of 1 mm over the bounds; the kept ones are those with centres in the disc.
  std::size_t cells = 0;
  for (int i = 0; i < 21; ++i)
    for (int j = 0; j < 21; ++j)
      cells += inside(Vec<2>(-R + (i + 0.5) * dx, -R + (j + 0.5) * dx)) ? 1 : 0;
  ASSERT_EQ(fill.stress_x.size(), 4 * cells);
  EXPECT_DOUBLE_EQ(fill.stress_volume, 0.25 * dx * dx);
  const double velocity_total =
      std::accumulate(fill.velocity_volume.begin(), fill.velocity_volume.end(), 0.0);
  EXPECT_NEAR(velocity_total, static_cast<double>(cells) * dx * dx, 1e-15);
  // Each node carries a quarter cell per kept cell it is a corner of (1 to 4).
  for (std::size_t n = 0; n < fill.velocity_x.size(); ++n) {
    const double quarters = fill.velocity_volume[n] / (0.25 * dx * dx);
    EXPECT_NEAR(quarters, std::round(quarters), 1e-9);
    EXPECT_GE(quarters, 0.999);
    EXPECT_LE(quarters, 4.001);
  }
  EXPECT_THROW(stagger_cells<2>([](const Vec<2>&) { return false; }, Vec<2>::Zero(),
                                Vec<2>::Constant(0.01), dx, 2),
               std::invalid_argument);
}

TEST(StaggerCells, AStressPointDiscBreathesWithMomentumAndEnergyKept) {
  const CaseSpec spec = read_case_string(R"([run]
dimension = 2
end_time = 2.0e-5
formulation = "stress-point"
[artificial_viscosity]
type = "von-neumann-richtmyer"
[[materials]]
name = "steel"
eos = "linear"
strength = "elastic"
parameters = { density = 7850, linear.bulk_modulus = 1.6e11, elastic.shear_modulus = 8.0e10 }
[[bodies]]
name = "disc"
material = "steel"
shape = { type = "disc", centre = [0, 0], radius = 0.01, fill = "lattice" }
spacing = 0.001
velocity_profile = { type = "radial", centre = [0, 0], amplitude = 10.0 }
)",
                                         "disc.toml");
  Simulation<2> simulation(build_model<2>(spec));
  const Diagnostics start = simulation.diagnostics();
  while (!simulation.finished())
    simulation.step();
  const Diagnostics end = simulation.diagnostics();
  const double energy = (end.total_energy() - start.total_energy()) / start.total_energy();
  std::printf("stress-point disc: %ld steps, energy change %.2e, momentum %.2e of sum m|v|\n",
              simulation.step_index(), energy,
              std::hypot(end.momentum[0], end.momentum[1]) / start.momentum_scale);
  EXPECT_GT(end.internal_energy, 0.1 * start.kinetic_energy) << "the disc must have breathed";
  EXPECT_LT(std::abs(energy), 1e-2);
  EXPECT_LT(std::hypot(end.momentum[0], end.momentum[1]), 1e-12 * start.momentum_scale);
}

}  // namespace
}  // namespace shard
