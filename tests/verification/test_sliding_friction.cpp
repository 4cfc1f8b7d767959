// A block sliding under gravity decelerates at mu g (Coulomb friction, kinetic regime), on an SPH
// slab through the contact's friction (contact/coulomb_friction.hpp) and on a rigid plane
// (boundaries/rigid_plane.hpp). 2D, an elastic steel block 10 x 4 mm (1 mm spacing) sliding at 5
// m/s along x on a fixed slab (or the plane y = 0). Gravity is 5e3 m/s^2 so that the block
// slides 7 mm (7 spacings) and loses 3 m/s in 2 ms (30 000 steps); mu g does not depend on g (the
// block stays elastic: its weight is 0.16 MPa). Over a window of sliding the momentum balance gives
// exactly
//   dv_x = -mu (g dt + dv_y)
// (the friction of a pair at any angle has a horizontal part mu times the vertical part of its
// normal force), and dv_y averages out over the window, so the mean deceleration is mu g.
// Acceptance (issue 4): within 2 % of mu g. The energy guard runs at its default: the contact's
// friction heats the bodies, and the rigid plane's is its work in the balance (docs/solver.md,
// "Guards").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "shard/case/case_reader.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard {
namespace {

constexpr double g = 5.0e3, mu = 0.3;

const std::string common = R"(
title = "block sliding under gravity"
[run]
dimension = 2
end_time = 2.2e-3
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
)";

struct Sliding {
  double deceleration = 0.0;          ///< m/s^2, -dv_x / dt of the block over the window
  double balance_deceleration = 0.0;  ///< m/s^2, mu (g + dv_y / dt) over the same window
  double final_speed = 0.0;           ///< m/s
};

/// The block of both tests, its bottom face at y = bottom (m), sliding at 5 m/s along x.
std::string block_at(double bottom) {
  return "[[bodies]]\nname = \"block\"\nmaterial = \"steel\"\nshape = { type = \"box\", min = "
         "[0.0, " +
         std::to_string(bottom) + "], max = [0.01, " + std::to_string(bottom + 0.004) +
         "] }\nspacing = 1.0e-3\nvelocity = [5.0, 0.0]\n";
}

/// Runs the case and prints what it measured (where: "on an SPH slab", ...).
Sliding slide(const std::string& case_text, const char* where) {
  Simulation<2> simulation(build_model<2>(read_case_string(case_text, "sliding.toml")));
  const auto block_velocity = [&] {
    const auto& p = simulation.particles();
    Vec<2> momentum = Vec<2>::Zero();
    double mass = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.body[i] != 0) continue;
      momentum += p.m[i] * p.v[i];
      mass += p.m[i];
    }
    return Vec<2>(momentum / mass);
  };
  const double t1 = 2.0e-4;
  Vec<2> v1 = Vec<2>::Zero();
  double at_t1 = -1.0;
  while (!simulation.finished()) {
    simulation.step();
    if (at_t1 < 0.0 && simulation.time() >= t1) {
      at_t1 = simulation.time();
      v1 = block_velocity();
    }
  }
  const Vec<2> v2 = block_velocity();
  const double dt = simulation.time() - at_t1;
  Sliding s;
  s.deceleration = -(v2[0] - v1[0]) / dt;
  s.balance_deceleration = mu * (g + (v2[1] - v1[1]) / dt);
  s.final_speed = v2[0];
  std::printf("%s: deceleration %.5g m/s^2, mu g = %.5g, mu (g + dv_y/dt) = %.5g, speed %.4g m/s\n",
              where, s.deceleration, mu * g, s.balance_deceleration, s.final_speed);
  return s;
}

TEST(SlidingFriction, ABlockOnAnSphSlabDeceleratesAtMuG) {
  const std::string text = common + block_at(0.001) + R"(
[[bodies]]
name = "slab"
material = "steel"
shape = { type = "box", min = [-0.005, -0.003], max = [0.03, 0.0] }
spacing = 1.0e-3
[[boundaries]]
type = "fixed"
body = "slab"
[[contacts]]
bodies = ["block", "slab"]
static_friction = 0.3
)";
  const Sliding s = slide(text, "on an SPH slab");
  EXPECT_GT(s.final_speed, 0.0) << "still sliding: the kinetic regime throughout";
  EXPECT_NEAR(s.deceleration, mu * g, 0.02 * mu * g);
  // The momentum balance to 1 %: what remains is the corrugation of the discrete interface (the
  // normal forces' horizontal parts cancel only on average over a spacing of sliding).
  EXPECT_NEAR(s.deceleration, s.balance_deceleration, 0.01 * mu * g);
}

TEST(SlidingFriction, ABlockOnARigidPlaneDeceleratesAtMuG) {
  const std::string text = common + block_at(0.0) + R"(
[[boundaries]]
type = "rigid-plane"
point = [0.0, 0.0]
normal = [0.0, 1.0]
friction = 0.3
)";
  const Sliding s = slide(text, "on a rigid plane");
  EXPECT_GT(s.final_speed, 0.0);
  EXPECT_NEAR(s.deceleration, mu * g, 0.02 * mu * g);
}

}  // namespace
}  // namespace shard
