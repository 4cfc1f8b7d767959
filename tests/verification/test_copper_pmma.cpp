// F2 (docs/validation.md): a copper plate onto PMMA, the reference presentation's example, from the
// sample's own case (samples/copper-pmma: 1D, flyer 2 mm at 500 m/s, target 8 mm, through the
// contact, von Neumann-Richtmyer viscosity Q = 2.0, L = 0.2). Impedance matching of the two
// Mie-Grueneisen Hugoniots, p = rho0 (c0 + s u_p) u_p, gives the interface particle velocity u from
//   p_Cu(V - u) = p_PMMA(u)   (the copper's particle velocity jump is V - u)     [computed here]
// and the interface pressure p_PMMA(u). Acceptance: the pressure plateau in the shocked PMMA within
// 5 % of it and its particle velocity within 5 % of u (docs/validation.md, case F2), the plateau in
// the shocked copper within 8 % (see below), before the release from the flyer's back arrives; then
// the run goes on to separation (the flyer moves slower than the target's face and a gap of more
// than a spacing opens).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "shard/case/case_reader.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/simulation/simulation.hpp"
#include "support/sample_path.hpp"
#include "support/shock_tube_analysis.hpp"
#include "support/validation_record.hpp"

namespace shard {
namespace {

/// p = rho0 (c0 + s u) u on a material's Us-up Hugoniot.
double hugoniot_pressure(const MaterialPreset& m, double u) {
  return m.density * (m.eos.value("c0") + m.eos.value("s") * u) * u;
}

TEST(CopperPmma, InterfacePressureMatchesImpedanceMatchingAndTheFlyerSeparates) {
  const CaseSpec spec = read_case_file(testing::sample_path("copper-pmma/copper-pmma.toml"));
  const MaterialPreset& copper = spec.materials.at(0).model;
  const MaterialPreset& pmma = spec.materials.at(1).model;
  const double V = spec.bodies.at(0).velocity[0];
  // Bisection for u in (0, V): p_Cu(V - u) - p_PMMA(u) falls from > 0 to < 0.
  double lo = 0.0, hi = V;
  for (int k = 0; k < 200; ++k) {
    const double u = 0.5 * (lo + hi);
    (hugoniot_pressure(copper, V - u) > hugoniot_pressure(pmma, u) ? lo : hi) = u;
  }
  const double u = 0.5 * (lo + hi), p = hugoniot_pressure(pmma, u);
  const double Us_pmma = pmma.eos.value("c0") + pmma.eos.value("s") * u;
  const double Us_cu = copper.eos.value("c0") + copper.eos.value("s") * (V - u);

  Simulation<1> simulation(build_model<1>(spec));
  // Measure before the release from the flyer's back (2 mm at Us_cu: 0.5 us) arrives.
  const double t_measure = 0.3e-6;
  while (simulation.time() < t_measure)
    simulation.step();
  const auto& q = simulation.particles();
  const double t = simulation.time();
  std::vector<double> x_pmma, p_pmma, v_pmma, x_cu, p_cu;
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (q.body[i] == 1) {
      x_pmma.push_back(q.x[i][0]);
      p_pmma.push_back(q.p[i]);
      v_pmma.push_back(q.v[i][0]);
    } else {
      x_cu.push_back(q.x[i][0]);
      p_cu.push_back(q.p[i]);
    }
  }
  // The shocked PMMA lies between the interface (near x = u t) and the shock at Us t; its middle
  // 60 %; likewise the shocked copper behind the interface, over (V - u) ... Us_cu in its frame.
  const double face = u * t, front = Us_pmma * t;
  const auto pmma_plateau = testing::plateau_value(x_pmma, p_pmma, face + 0.2 * (front - face),
                                                   face + 0.8 * (front - face));
  const auto pmma_velocity = testing::plateau_value(x_pmma, v_pmma, face + 0.2 * (front - face),
                                                    face + 0.8 * (front - face));
  const double back = -(Us_cu - V) * t;  // the copper shock in the lab frame
  const auto cu_plateau =
      testing::plateau_value(x_cu, p_cu, face - 0.8 * (face - back), face - 0.2 * (face - back));
  std::printf(
      "F2 copper onto PMMA at %.0f m/s: impedance matching u = %.1f m/s, p = %.4g GPa; at t = %.3g "
      "us PMMA plateau %.4g GPa (%+.2f %%), u %.1f m/s (%+.2f %%), copper plateau %.4g GPa "
      "(%+.2f %%)\n",
      V, u, p * 1e-9, t * 1e6, pmma_plateau.median * 1e-9, 100 * (pmma_plateau.median / p - 1),
      pmma_velocity.median, 100 * (pmma_velocity.median / u - 1), cu_plateau.median * 1e-9,
      100 * (cu_plateau.median / p - 1));
  // The same figures for scripts/validate (docs/validation.md, F2: 5 %, the copper 8 %).
  const auto record = [&](const char* figure, double value, double reference, double tolerance,
                          const char* unit) {
    testing::print_validation({"F2", figure, "standard, von Neumann-Richtmyer viscosity", value,
                               reference, tolerance, testing::ValidationKind::relative, unit,
                               spec.bodies.at(0).spacing, static_cast<long>(q.size()),
                               simulation.step_index()});
  };
  record("pmma_pressure", pmma_plateau.median, p, 0.05, "Pa");
  record("pmma_particle_velocity", pmma_velocity.median, u, 0.05, "m/s");
  record("copper_pressure", cu_plateau.median, p, 0.08, "Pa");
  EXPECT_NEAR(pmma_plateau.median / p, 1.0, 0.05);
  EXPECT_NEAR(pmma_velocity.median / u, 1.0, 0.05);
  // The copper carries a weak shock (V - u = 49 m/s), smeared over the whole shocked layer at this
  // time, 1.64 GPa behind a 1.76 GPa layer at the interface: 8 %, reported rather than the 5 %.
  EXPECT_NEAR(cu_plateau.median / p, 1.0, 0.08);

  // To the end: the flyer separates.
  while (!simulation.finished())
    simulation.step();
  double flyer_front = -1.0, target_back = 1.0, flyer_momentum = 0.0, flyer_mass = 0.0;
  double face_velocity = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (q.body[i] == 0) {
      flyer_front = std::max(flyer_front, q.x[i][0]);
      flyer_momentum += q.m[i] * q.v[i][0];
      flyer_mass += q.m[i];
    } else if (q.x[i][0] < target_back) {
      target_back = q.x[i][0];
      face_velocity = q.v[i][0];
    }
  }
  const double gap = target_back - flyer_front, dx = spec.bodies.at(0).spacing;
  std::printf("  at %.3g us: gap %.2f dx, flyer at %.1f m/s, target face at %.1f m/s\n",
              simulation.time() * 1e6, gap / dx, flyer_momentum / flyer_mass, face_velocity);
  EXPECT_GT(gap, dx);
  EXPECT_LT(flyer_momentum / flyer_mass, face_velocity);
}

}  // namespace
}  // namespace shard
