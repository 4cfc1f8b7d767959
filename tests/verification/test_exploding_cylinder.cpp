// F5 (docs/validation.md), its second half: the explosive-driven cylinder of
// samples/exploding-cylinder (4340 steel tube around Comp B, plane strain, programmed burn; the
// wall's bonds fail at a Weibull-scattered stretch) breaks up. The acceleration to the Gurney
// velocity is test_gurney_cylinder's; here, at the sample's spacing and at twice it: the wall's
// fragments conserve its mass to round-off, there are at least 8 of 3 particles or more, they fly
// outwards near the Gurney velocity (within 15 %: they are still accelerating at 12 us and the
// debris is slower), and the run keeps a sound time step. Reported: fragment count and Mott fit.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "shard/case/case_reader.hpp"
#include "shard/damage/fragments.hpp"
#include "shard/damage/mott_fit.hpp"
#include "shard/damage/pair_damage.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/simulation/simulation.hpp"
#include "support/sample_path.hpp"

namespace shard {
namespace {

constexpr double gurney_velocity = 1705.4;  // m/s, test_gurney_cylinder (M/C = 2.01)

void check_cylinder(double spacing_factor) {
  CaseSpec spec =
      read_case_file(testing::sample_path("exploding-cylinder/exploding-cylinder.toml"));
  for (BodySpec& body : spec.bodies)
    body.spacing *= spacing_factor;
  Simulation<2> simulation(build_model<2>(spec));
  const auto& p = simulation.particles();
  double wall_mass = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.body[i] == 1) wall_mass += p.m[i];
  const double initial_dt = simulation.last_vote().dt;
  double smallest_dt = std::numeric_limits<double>::infinity();  // the end-time cut aside
  while (!simulation.finished()) {
    simulation.step();
    if (simulation.last_vote().limit != TimeStepLimit::end_time)
      smallest_dt = std::min(smallest_dt, simulation.last_vote().dt);
  }
  const FragmentTable<2> table =
      find_fragments(p, simulation.package<PairDamage<2>>().bonds(),
                     simulation.package<PairDamage<2>>().bond_damage(), Kernel<2>::support());
  double mass = 0.0, momentum = 0.0, heavy_mass = 0.0;
  std::vector<double> masses;
  for (const Fragment<2>& f : table.fragments) {
    if (f.body != 1) continue;
    mass += f.mass;
    if (f.particle_count < 3) continue;
    masses.push_back(f.mass);
    const double radial = f.velocity.dot(f.centroid) / f.centroid.norm();
    EXPECT_NEAR(radial / gurney_velocity, 1.0, 0.15) << f.particle_count << " particles";
    momentum += f.mass * radial;
    heavy_mass += f.mass;
  }
  const MottFit fit = fit_mott_distribution(masses);
  std::printf(
      "F5 cylinder, spacing %.3g mm, %zu particles, %ld steps: %zu wall fragments of >= 3 "
      "particles, mean radial velocity %.0f m/s (Gurney %.0f), Mott m0 = %.4g kg/m (r = %.3f), "
      "mean mass %.4g kg/m, wall mass error %.2e, smallest dt %.3g s (initial %.3g s)\n",
      spec.bodies[1].spacing * 1e3, p.size(), simulation.step_index(), masses.size(),
      momentum / heavy_mass, gurney_velocity, fit.m0, fit.correlation, fit.mean_mass,
      (mass - wall_mass) / wall_mass, smallest_dt, initial_dt);
  EXPECT_NEAR(mass, wall_mass, 1e-13 * wall_mass);
  EXPECT_GE(masses.size(), 8u);
  EXPECT_TRUE(fit.valid);
  EXPECT_GT(smallest_dt, 0.1 * initial_dt);
}

TEST(ExplodingCylinder, TheWallBreaksIntoFragmentsAtTheSampleSpacing) {
  check_cylinder(1.0);
}
TEST(ExplodingCylinder, TheWallBreaksIntoFragmentsAtTwiceTheSpacing) {
  check_cylinder(2.0);
}

}  // namespace
}  // namespace shard
