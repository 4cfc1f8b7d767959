// The case reader's bodies[].velocity_profile (a cantilever mode): its values, defaults and
// located refusals (docs/case-file.md, "velocity_profile").
#include <gtest/gtest.h>

#include "case_reader_test_support.hpp"

namespace shard {
namespace {

using namespace case_testing;

/// The minimal 2D case with `profile` as the block's velocity_profile.
std::string with_profile(std::string_view profile) {
  return replace(minimal_case, "spacing = 0.1\n",
                 "spacing = 0.1\nvelocity_profile = " + std::string(profile) + "\n");
}

TEST(CaseReaderVelocityProfile, TakesACantileverModeWithEveryKey) {
  const CaseSpec spec = read_case_string(
      with_profile("{ type = \"cantilever-mode\", root = -0.5, length = 2, axis = \"y\", "
                   "direction = \"x\", amplitude = -0.25 }"),
      "case.toml");
  ASSERT_TRUE(spec.bodies.at(0).velocity_profile.has_value());
  const VelocityProfileSpec& p = *spec.bodies[0].velocity_profile;
  EXPECT_EQ(p.type, VelocityProfileType::cantilever_mode);
  EXPECT_EQ(p.root, -0.5);
  EXPECT_EQ(p.length, 2.0);
  EXPECT_EQ(p.axis, 1);
  EXPECT_EQ(p.direction, 0);
  EXPECT_EQ(p.amplitude, -0.25);
}

TEST(CaseReaderVelocityProfile, DefaultsToRootZeroAlongXMovingInY) {
  const CaseSpec spec = read_case_string(
      with_profile("{ type = \"cantilever-mode\", length = 0.2, amplitude = 0.5 }"), "case.toml");
  const VelocityProfileSpec& p = spec.bodies.at(0).velocity_profile.value();
  EXPECT_EQ(p.root, 0.0);
  EXPECT_EQ(p.axis, 0);
  EXPECT_EQ(p.direction, 1);
  EXPECT_FALSE(read_case_string(minimal_case, "case.toml").bodies[0].velocity_profile)
      << "absent: no profile";
}

TEST(CaseReaderVelocityProfile, TakesASubTable) {
  std::string text(minimal_case);
  text += "[bodies.velocity_profile]\ntype = \"cantilever-mode\"\nlength = 1\namplitude = 2\n";
  const CaseSpec spec = read_case_string(text, "case.toml");
  EXPECT_EQ(spec.bodies.at(0).velocity_profile.value().amplitude, 2.0);
}

TEST(CaseReaderVelocityProfile, RefusesMissingTypeLengthAndAmplitude) {
  const std::string no_type = with_profile("{ length = 0.2, amplitude = 0.5 }");
  expect_refused_at(no_type, "velocity_profile", "bodies[0].velocity_profile.type",
                    "missing required value");
  const std::string no_length = with_profile("{ type = \"cantilever-mode\", amplitude = 0.5 }");
  expect_refused_at(no_length, "velocity_profile", "bodies[0].velocity_profile.length",
                    "missing required value");
  const std::string no_amplitude = with_profile("{ type = \"cantilever-mode\", length = 0.2 }");
  expect_refused_at(no_amplitude, "velocity_profile", "bodies[0].velocity_profile.amplitude",
                    "missing required value");
}

TEST(CaseReaderVelocityProfile, RefusesBadValuesWhereTheyAre) {
  expect_refused_at(with_profile("{ type = \"cantilever\", length = 0.2, amplitude = 1 }"),
                    "velocity_profile", "bodies[0].velocity_profile.type",
                    "unknown velocity profile type 'cantilever'; did you mean 'cantilever-mode'?");
  expect_refused_at(with_profile("{ type = \"cantilever-mode\", length = 0, amplitude = 1 }"),
                    "velocity_profile", "bodies[0].velocity_profile.length", "must be > 0 (got 0)");
  expect_refused_at(with_profile("{ type = \"cantilever-mode\", length = 1, amplitude = \"1\" }"),
                    "velocity_profile", "bodies[0].velocity_profile.amplitude",
                    "expected a number, got a string");
  expect_refused_at(
      with_profile("{ type = \"cantilever-mode\", length = 1, amplitude = 1, axis = \"z\" }"),
      "velocity_profile", "bodies[0].velocity_profile.axis", "unknown axis 'z'");
  expect_refused_at(
      with_profile("{ type = \"cantilever-mode\", length = 1, amplitude = 1, direction = \"x\" }"),
      "velocity_profile", "bodies[0].velocity_profile.direction",
      "the direction must be across the axis (both are 'x')");
  expect_refused_at(
      with_profile("{ type = \"cantilever-mode\", length = 1, amplitude = 1, axis = \"y\" }"),
      "velocity_profile", "bodies[0].velocity_profile.axis",
      "the direction must be across the axis (both are 'y')");
  expect_refused_at(
      with_profile("{ type = \"cantilever-mode\", length = 1, amplitude = 1, speed = 2 }"),
      "velocity_profile", "bodies[0].velocity_profile.speed", "unknown key");
  expect_refused_at(with_profile("0.5"), "velocity_profile", "bodies[0].velocity_profile",
                    "expected a table");
}

TEST(CaseReaderVelocityProfile, RefusesAProfileIn1D) {
  const std::string text = replace(
      sod_case, "velocity = [0.0]\n",
      "velocity = [0.0]\nvelocity_profile = { type = \"cantilever-mode\", length = 1, amplitude "
      "= 1 }\n");
  expect_refused_at(text, "velocity_profile", "bodies[0].velocity_profile",
                    "needs a transverse direction (run.dimension = 1)");
}

TEST(CaseReaderVelocityProfile, TakesARadialProfileAndRefusesTheModesKeys) {
  const CaseSpec spec = read_case_string(
      with_profile("{ type = \"radial\", centre = [0.5, 1.0], amplitude = 150 }"), "case.toml");
  const VelocityProfileSpec& profile = *spec.bodies[0].velocity_profile;
  EXPECT_EQ(profile.type, VelocityProfileType::radial);
  EXPECT_EQ(profile.centre, (std::array<double, 3>{0.5, 1.0, 0.0}));
  EXPECT_EQ(profile.amplitude, 150.0);
  expect_refused_at(with_profile("{ type = \"radial\", amplitude = 1 }"), "velocity_profile",
                    "bodies[0].velocity_profile.centre", "missing the centre");
  expect_refused_at(
      with_profile("{ type = \"radial\", centre = [0, 0], amplitude = 1, length = 2 }"),
      "velocity_profile", "bodies[0].velocity_profile.length", "not a key of type = 'radial'");
  expect_refused_at(
      with_profile("{ type = \"radial\", centre = [0, 0], amplitude = 1, axis = \"x\" }"),
      "velocity_profile", "bodies[0].velocity_profile.axis", "about a point");
}

}  // namespace
}  // namespace shard
