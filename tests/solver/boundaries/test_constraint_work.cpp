// The boundaries' work in the energy balance (boundaries/constraint_work.hpp): a body that a
// prescribed velocity drives against gravity, a block that a rigid plane holds under gravity, and
// a block that a frictional rigid plane brings to rest. Each keeps E - W_b to round-off or to the
// integrator's error, while E alone changes by the work; the energy guard (run.max_energy_error,
// default 5 %) lets them run. Each also keeps P - J, the momentum less the external impulse of the
// constraints and gravity (Diagnostics::external_impulse), to round-off.

#include "shard/boundaries/constraint_work.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "shard/case/case_reader.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard {
namespace {

/// A 2D elastic steel block 10 x 4 mm at 1 mm spacing, bottom face at y = bottom, under
/// gravity 5e3 m/s^2 along -y, with `boundary` appended; the energy guard at its default.
std::string block_case(double bottom, const std::string& velocity, const std::string& boundary) {
  return R"(
[run]
dimension = 2
end_time = 1.0e-3
gravity = [0.0, -5.0e3]
[artificial_viscosity]
type = "monaghan"
alpha = 1.0
beta = 0.0
[[materials]]
name = "steel"
eos = "linear"
strength = "elastic"
parameters = { density = 7850, linear.bulk_modulus = 1.75e11, elastic.shear_modulus = 8.077e10 }
[[bodies]]
name = "block"
material = "steel"
shape = { type = "box", min = [0.0, )" +
         std::to_string(bottom) + "], max = [0.01, " + std::to_string(bottom + 0.004) +
         "] }\nspacing = 1.0e-3\nvelocity = " + velocity + "\n" + boundary;
}

struct Balance {
  double energy_change = 0.0;  ///< J/m, E_end - E_0
  double work = 0.0;           ///< J/m, W_b at the end
  double largest_error = 0.0;  ///< max over the steps of |E - W_b - E0| / (K0 + |U0| + |P0|)
  double scale = 0.0;          ///< J/m
  /// max over the steps of |P - J - (P0 - J0)| / max(sum m|v|, |J|, M g t), per component
  double largest_momentum_error = 0.0;
  double impulse_y = 0.0;  ///< N s/m, J_y at the end
};

Balance run_balance(const std::string& text, const char* what) {
  Simulation<2> simulation(build_model<2>(read_case_string(text, "block.toml")));
  const Diagnostics start = simulation.diagnostics();
  Balance b;
  b.scale =
      start.kinetic_energy + std::abs(start.internal_energy) + std::abs(start.potential_energy);
  double momentum_scale = start.momentum_scale, momentum_error = 0.0;
  while (!simulation.finished()) {
    simulation.step();  // the guard (default 5 %) would throw GuardStop
    const Diagnostics d = simulation.diagnostics();
    b.largest_error =
        std::max(b.largest_error, std::abs(d.energy_balance() - start.energy_balance()) / b.scale);
    for (int k = 0; k < 2; ++k) {
      const double impulse = d.external_impulse[k] - start.external_impulse[k];
      // Gravity's and the constraints' impulses may cancel in J: the scale is their size, M g t.
      momentum_scale =
          std::max({momentum_scale, d.momentum_scale, std::abs(impulse), d.mass * 5.0e3 * d.time});
      momentum_error =
          std::max(momentum_error, std::abs(d.momentum[k] - start.momentum[k] - impulse));
    }
  }
  b.largest_momentum_error = momentum_error / momentum_scale;
  const Diagnostics end = simulation.diagnostics();
  b.energy_change = end.total_energy() - start.total_energy();
  b.work = end.boundary_work;
  b.impulse_y = end.external_impulse[1];
  std::printf(
      "%s: E - E0 = %.6g J/m, W_b = %.6g J/m, largest |E - W_b - E0| / scale = %.3g; J = (%.6g, "
      "%.6g) N s/m, largest |P - J - P0| / scale = %.3g\n",
      what, b.energy_change, b.work, b.largest_error, end.external_impulse[0], b.impulse_y,
      b.largest_momentum_error);
  return b;
}

// Driven at 2 m/s along +y against gravity g, the block moves rigidly: each step the constraint
// takes out the kicks' -g dt, so W_b = m g . v t exactly, the potential energy it gains.
TEST(ConstraintWork, APrescribedVelocityDoesThePotentialEnergyItsBodyGains) {
  const Balance b = run_balance(block_case(0.0, "[0.0, 2.0]", R"(
[[boundaries]]
type = "prescribed-velocity"
body = "block"
velocity = [0.0, 2.0]
)"),
                                "driven");
  // m = 7850 * 4e-5 per metre; m g v t = 0.314 * 5e3 * 2 * 1e-3 = 3.14 J/m.
  EXPECT_NEAR(b.energy_change, 3.14, 1e-9);
  EXPECT_NEAR(b.work, b.energy_change, 1e-12 * b.scale + 1e-12);
  EXPECT_LT(b.largest_error, 1e-11);
  // The constraint takes out gravity's impulse: J_y = -m g t + m g t = 0 (m g t = 1.57 N s/m),
  // and the momentum stays m v.
  EXPECT_NEAR(b.impulse_y, 0.0, 1e-12);
  EXPECT_LT(b.largest_momentum_error, 1e-12);
}

// Resting on a frictionless plane under gravity, the bottom row is held: the half kicks give it
// -g dt / 2 and the constraints take it out again, but it does not move, so the plane does no
// work. (Counting the kinetic energy the constraints remove as the plane's work overstates its
// loss by the kicks' part, every step.)
TEST(ConstraintWork, AHeldBodyTakesNoWork) {
  const Balance b = run_balance(block_case(0.0, "[0.0, 0.0]", R"(
[[boundaries]]
type = "rigid-plane"
point = [0.0, 0.0]
normal = [0.0, 1.0]
)"),
                                "held");
  // The block settles on the plane by its weight (0.16 MPa: elastic strain 1e-6).
  EXPECT_LT(std::abs(b.work), 1e-6 * b.scale);
  EXPECT_LT(b.largest_error, 1e-5);
  // The plane carries the weight: its impulse and gravity's cancel to the block's small
  // settling momentum.
  EXPECT_LT(b.largest_momentum_error, 1e-12);
}

// Sliding at 5 m/s on a plane of friction 0.3, the block loses mu g t = 1.5 m/s in 1 ms: the
// friction's work is most of the energy change, and the balance closes to the integrator's error.
TEST(ConstraintWork, FrictionOnARigidPlaneIsTheWorkTheBlockLoses) {
  const Balance b = run_balance(block_case(0.0, "[5.0, 0.0]", R"(
[[boundaries]]
type = "rigid-plane"
point = [0.0, 0.0]
normal = [0.0, 1.0]
friction = 0.3
)"),
                                "sliding");
  // K falls from m 25 / 2 to m 3.5^2 / 2: 3.9 - 1.92 = 1.98 J/m; no height is lost.
  EXPECT_NEAR(b.energy_change, -0.314 * (25.0 - 12.25) / 2.0, 0.02 * 2.0);
  EXPECT_NEAR(b.work, b.energy_change, 1e-4 * b.scale);
  EXPECT_LT(b.largest_error, 1e-4);
  // The friction's impulse is the block's loss of momentum, -m mu g t = -0.471 N s/m.
  EXPECT_LT(b.largest_momentum_error, 1e-12);
}

// The impulse is sum m (v' - v) over the points that are not skipped: exact for these numbers.
TEST(ConstraintImpulse, SumsTheMassesTimesTheVelocityJumps) {
  const std::vector<double> m{2.0, 3.0, 5.0};
  const std::vector<Vec<2>> before{{1.0, 0.0}, {0.0, -2.0}, {4.0, 4.0}};
  const std::vector<Vec<2>> after{{0.5, 0.0}, {0.0, 0.0}, {1.0, 1.0}};
  const Vec<2> all = constraint_impulse<2>(m, before, after);
  EXPECT_EQ(all, Vec<2>(2.0 * -0.5 + 5.0 * -3.0, 3.0 * 2.0 + 5.0 * -3.0));
  const std::vector<std::int32_t> skip{0, 0, 1};
  EXPECT_EQ(constraint_impulse<2>(m, before, after, skip), Vec<2>(-1.0, 6.0));
}

}  // namespace
}  // namespace shard
