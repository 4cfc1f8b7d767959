// F3 (docs/validation.md): expanding-ring fragmentation, the Mott ring, from the sample's own case
// (samples/expanding-ring): an aluminium ring given 300 m/s outwards fails at bonds of Weibull-
// scattered strength and flies apart. Checked: the mass across the fragments is the total to
// round-off; the ring breaks into many fragments (at least 8 of 3 particles or more, so that the
// distribution has a shape); every such fragment moves outwards, at less than the initial speed
// (plastic work); momentum stays zero; the run does not collapse its time step. Reported: the
// fragment count and the Mott fit at the sample's spacing and at twice it.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>

#include "shard/case/case_reader.hpp"
#include "shard/damage/fragments.hpp"
#include "shard/damage/mott_fit.hpp"
#include "shard/damage/pair_damage.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/simulation/simulation.hpp"
#include "support/sample_path.hpp"

namespace shard {
namespace {

void check_ring(double spacing_factor) {
  CaseSpec spec = read_case_file(testing::sample_path("expanding-ring/expanding-ring.toml"));
  spec.bodies.at(0).spacing *= spacing_factor;
  const double V = spec.bodies.at(0).velocity_profile->amplitude;
  Simulation<2> simulation(build_model<2>(spec));
  const double total =
      std::accumulate(simulation.particles().m.begin(), simulation.particles().m.end(), 0.0);
  double smallest_dt = std::numeric_limits<double>::infinity();  // the end-time cut aside
  while (!simulation.finished()) {
    simulation.step();
    if (simulation.last_vote().limit != TimeStepLimit::end_time)
      smallest_dt = std::min(smallest_dt, simulation.last_vote().dt);
  }
  const auto& p = simulation.particles();
  const FragmentTable<2> table =
      find_fragments(p, simulation.package<PairDamage<2>>().bonds(),
                     simulation.package<PairDamage<2>>().bond_damage(), Kernel<2>::support());
  double mass = 0.0;
  std::vector<double> masses;
  for (const Fragment<2>& f : table.fragments) {
    mass += f.mass;
    if (f.particle_count < 3) continue;
    masses.push_back(f.mass);
    const double radial = f.velocity.dot(f.centroid) / f.centroid.norm();
    EXPECT_GT(radial, 0.3 * V) << "fragment of " << f.particle_count << " particles";
    EXPECT_LT(f.velocity.norm(), V);
  }
  const MottFit fit = fit_mott_distribution(masses);
  const Diagnostics d = simulation.diagnostics();
  std::printf(
      "F3 ring, spacing %.3g mm, %zu particles, %ld steps (smallest dt %.3g s): %zu fragments, %zu "
      "of "
      ">= 3 particles, Mott m0 = %.4g kg/m (r = %.3f), mean mass %.4g kg/m, mass error %.2e, "
      "momentum %.2e of sum m|v|\n",
      spec.bodies[0].spacing * 1e3, p.size(), simulation.step_index(), smallest_dt,
      table.fragments.size(), masses.size(), fit.m0, fit.correlation, fit.mean_mass,
      (mass - total) / total, std::hypot(d.momentum[0], d.momentum[1]) / d.momentum_scale);
  EXPECT_NEAR(mass, total, 1e-13 * total);
  EXPECT_GE(masses.size(), 8u);
  EXPECT_TRUE(fit.valid);
  EXPECT_LT(std::hypot(d.momentum[0], d.momentum[1]), 1e-12 * d.momentum_scale);
  // No time-step collapse: the step stays within 20 times the initial Courant step's order.
  EXPECT_GT(smallest_dt, 0.05 * 0.3 * p.h[0] / 6500.0);
}

TEST(ExpandingRing, FragmentsConserveMassAndFlyOutwardsAtTheSampleSpacing) {
  check_ring(1.0);
}
TEST(ExpandingRing, FragmentsConserveMassAndFlyOutwardsAtTwiceTheSpacing) {
  check_ring(2.0);
}

}  // namespace
}  // namespace shard
