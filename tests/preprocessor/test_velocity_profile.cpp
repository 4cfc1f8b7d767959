// The cantilever-mode velocity profile (preprocessor/velocity_profile.hpp): the mode shape against
// the textbook Euler-Bernoulli mode and its boundary conditions, and the case builder applying it
// on the free span only (docs/case-file.md, "velocity_profile").
#include <gtest/gtest.h>

#include <cmath>

#include "shard/case/case_reader.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/preprocessor/velocity_profile.hpp"

namespace shard {
namespace {

TEST(VelocityProfile, FirstModeRootSolvesTheCantileverFrequencyEquation) {
  const double kl = cantilever_first_mode_kl;
  EXPECT_NEAR(1.0 + std::cos(kl) * std::cosh(kl), 0.0, 1e-15);
}

TEST(VelocityProfile, ModeShapeIsZeroAtTheRootAndOneAtTheTip) {
  EXPECT_NEAR(cantilever_mode_shape(0.0), 0.0, 1e-15);
  EXPECT_NEAR(cantilever_mode_shape(1.0), 1.0, 1e-14);
}

// The textbook form (e.g. Timoshenko, Young & Weaver): phi = (cosh kx - cos kx) - sigma (sinh kx
// - sin kx), sigma = (cosh kL + cos kL) / (sinh kL + sin kL), divided by its tip value; the values
// at xi = 1/4, 1/2, 3/4 were evaluated from it separately (python3, double precision).
TEST(VelocityProfile, ModeShapeMatchesTheTextbookModeAtInteriorPoints) {
  const double kl = cantilever_first_mode_kl;
  const double sigma = (std::cosh(kl) + std::cos(kl)) / (std::sinh(kl) + std::sin(kl));
  const auto textbook = [&](double xi) {
    const double kx = kl * xi;
    return (std::cosh(kx) - std::cos(kx)) - sigma * (std::sinh(kx) - std::sin(kx));
  };
  for (const double xi : {0.1, 0.25, 0.5, 0.75, 0.9}) {
    EXPECT_NEAR(cantilever_mode_shape(xi), textbook(xi) / textbook(1.0), 1e-13) << xi;
  }
  EXPECT_NEAR(cantilever_mode_shape(0.25), 0.0972858083537, 1e-12);
  EXPECT_NEAR(cantilever_mode_shape(0.5), 0.3395231128653, 1e-12);
  EXPECT_NEAR(cantilever_mode_shape(0.75), 0.6577473043009, 1e-12);
}

// Clamped root: phi'(0) = 0; free tip: no moment, phi''(1) = 0, and no shear, phi'''(1) = 0
// (central differences; the scale of each derivative is kL^n ~ 1.9^n).
TEST(VelocityProfile, ModeShapeMeetsTheClampedAndFreeEndConditions) {
  const double d = 1e-3;
  const auto f = cantilever_mode_shape;
  EXPECT_NEAR((f(d) - f(-d)) / (2 * d), 0.0, 1e-5);  // phiprime(1) = 1.38: 1e-5 of it
  EXPECT_NEAR((f(1 + d) - 2 * f(1) + f(1 - d)) / (d * d), 0.0, 1e-5);
  EXPECT_NEAR((f(1 + 2 * d) - 2 * f(1 + d) + 2 * f(1 - d) - f(1 - 2 * d)) / (2 * d * d * d), 0.0,
              1e-4);
  EXPECT_GT((f(d) - 2 * f(0) + f(-d)) / (d * d), 1.0) << "the root is bent (a cantilever)";
}

TEST(VelocityProfile, ValueIsScaledOnTheSpanAndZeroOutsideIt) {
  VelocityProfileSpec profile;
  profile.root = -0.1;
  profile.length = 0.4;
  profile.amplitude = 3.0;
  EXPECT_EQ(velocity_profile_value(profile, -0.2), 0.0) << "the clamp";
  EXPECT_NEAR(velocity_profile_value(profile, -0.1), 0.0, 1e-15);
  EXPECT_NEAR(velocity_profile_value(profile, 0.1), 3.0 * cantilever_mode_shape(0.5), 1e-14);
  EXPECT_NEAR(velocity_profile_value(profile, 0.3), 3.0, 1e-13);
  EXPECT_EQ(velocity_profile_value(profile, 0.31), 0.0) << "beyond the tip";
  profile.length = 0.0;
  EXPECT_THROW(velocity_profile_value(profile, 0.0), std::invalid_argument);
}

constexpr const char* kPlate = R"([run]
dimension = 2
end_time = 1e-3

[[materials]]
name = "gel"
preset = "rubber"

[[bodies]]
name = "plate"
material = "gel"
shape = { min = [-0.02, -0.005], max = [0.1, 0.005] }
spacing = 0.005
velocity = [0.5, 0.25]
velocity_profile = { type = "cantilever-mode", root = 0.0, length = 0.1, amplitude = 2.0 }
)";

TEST(VelocityProfile, TheBuilderAddsItOnTheFreeSpanOnly) {
  const Model<2> model = build_model<2>(read_case_string(kPlate, "case.toml"));
  const auto& p = model.particles;
  ASSERT_EQ(p.size(), 24u * 2u);
  int on_span = 0, at_tip = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x = p.x[i][0];
    EXPECT_EQ(p.v[i][0], 0.5) << "the profile moves y only";
    const double expected = 0.25 + (x >= 0.0 ? 2.0 * cantilever_mode_shape(x / 0.1) : 0.0);
    EXPECT_NEAR(p.v[i][1], expected, 1e-14) << x;
    if (x >= 0.0) ++on_span;
    if (x > 0.097) {
      ++at_tip;
      EXPECT_GT(p.v[i][1], 0.25 + 1.9) << "the last column (x = 0.0975) is near the tip";
    }
  }
  EXPECT_EQ(on_span, 20 * 2);
  EXPECT_EQ(at_tip, 2);
}

TEST(VelocityProfile, RadialIsOutwardAtTheGivenSpeedAboutThePointOrTheAxis) {
  VelocityProfileSpec radial;
  radial.type = VelocityProfileType::radial;
  radial.centre = {1.0, 2.0, 3.0};
  radial.amplitude = 150.0;
  Vec<2> v2(1.0, 0.0);
  add_velocity_profile<2>(radial, Vec<2>(4.0, 6.0), v2);  // e_r = (3, 4) / 5
  EXPECT_NEAR((v2 - Vec<2>(1.0 + 90.0, 120.0)).norm(), 0.0, 1e-12);
  Vec<2> at_centre = Vec<2>::Zero();
  add_velocity_profile<2>(radial, Vec<2>(1.0, 2.0), at_centre);
  EXPECT_EQ(at_centre, Vec<2>::Zero());
  radial.axis = 2;  // about the line x = 1, y = 2 along z: no z component
  Vec<3> v3 = Vec<3>::Zero();
  add_velocity_profile<3>(radial, Vec<3>(1.0, 5.0, -7.0), v3);
  EXPECT_NEAR((v3 - Vec<3>(0.0, 150.0, 0.0)).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace shard
