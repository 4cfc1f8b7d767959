// The case reader's [[detonations]]: the values of an entry, the bodies an absent `bodies`
// expands to, and the located refusals (docs/case-file.md, "[[detonations]]").
#include <gtest/gtest.h>

#include "case_reader_test_support.hpp"

namespace shard {
namespace {

using namespace case_testing;

/// A 2D charge of Comp B in a steel tube, a second charge and a block of gas, then detonations.
std::string with_charges(std::string_view detonations) {
  std::string text = R"([run]
dimension = 2
end_time = 1e-5

[[materials]]
name = "comp-b"
preset = "comp-b"

[[materials]]
name = "steel"
preset = "4340-steel"

[[materials]]
name = "gas"
gamma = 1.4

[[bodies]]
name = "charge"
material = "comp-b"
continuum = "cylinder"
shape = { type = "disc", centre = [0, 0], radius = 0.01, fill = "polar" }
spacing = 0.001

[[bodies]]
name = "wall"
material = "steel"
continuum = "cylinder"
shape = { type = "annulus", centre = [0, 0], inner_radius = 0.01, outer_radius = 0.012 }
spacing = 0.001

[[bodies]]
name = "booster"
material = "comp-b"
shape = { type = "disc", centre = [0.05, 0], radius = 0.005 }
spacing = 0.001

[[bodies]]
name = "air"
material = "gas"
shape = { min = [0.1, 0], max = [0.2, 0.1] }
spacing = 0.01
density = 1.2
pressure = 1e5

)";
  return text + std::string(detonations);
}

TEST(CaseReaderDetonations, ReadsThePointsTimesVelocitiesAndBodies) {
  const CaseSpec spec = read_case_string(
      with_charges("[[detonations]]\npoint = [0, 0]\n\n[[detonations]]\npoint = [0.05, -0.005]\n"
                   "time = 2e-6\nvelocity = 7900\nbodies = [\"booster\"]\n"),
      "case.toml");
  ASSERT_EQ(spec.detonations.size(), 2u);
  const DetonationSpec& first = spec.detonations[0];
  EXPECT_EQ(first.point, (std::array<double, 3>{0.0, 0.0, 0.0}));
  EXPECT_EQ(first.time, 0.0);
  EXPECT_FALSE(first.velocity.has_value()) << "the CJ velocity of each body's JWL";
  // Without bodies: every body of a JWL material, not the steel wall nor the gas.
  EXPECT_EQ(first.bodies, (std::vector<std::string>{"charge", "booster"}));
  EXPECT_EQ(first.where.line, line_of(with_charges("[[detonations]]"), "[[detonations]]"));
  const DetonationSpec& second = spec.detonations[1];
  EXPECT_EQ(second.point, (std::array<double, 3>{0.05, -0.005, 0.0}));
  EXPECT_EQ(second.time, 2e-6);
  EXPECT_EQ(second.velocity, 7900.0);
  EXPECT_EQ(second.bodies, (std::vector<std::string>{"booster"}));
}

TEST(CaseReaderDetonations, WithoutTheTableThereIsNoDetonation) {
  EXPECT_TRUE(read_case_string(with_charges(""), "case.toml").detonations.empty());
}

TEST(CaseReaderDetonations, RefusesBadValues) {
  const auto entry = [](std::string_view key_values) {
    return with_charges("[[detonations]]\n" + std::string(key_values) + "\n");
  };
  expect_refused_at(entry("point = [0, 0, 0]"), "point = [0, 0, 0]", "detonations[0].point",
                    "expected 2 numbers, one per dimension (run.dimension = 2), got 3");
  expect_refused_at(entry("point = [0]"), "point = [0]", "detonations[0].point",
                    "expected 2 numbers");
  expect_refused_at(entry("point = 0"), "point = 0", "detonations[0].point", "expected an array");
  expect_refused(entry("time = 0"), line_of(entry("time = 0"), "[[detonations]]"),
                 "detonations[0].point", "missing required value");
  expect_refused_at(entry("point = [0, 0]\nvelocity = -8000"), "velocity = -8000",
                    "detonations[0].velocity", "must be > 0 (got -8000)");
  expect_refused_at(entry("point = [0, 0]\nvelocity = 0"), "velocity = 0",
                    "detonations[0].velocity", "must be > 0");
  expect_refused_at(entry("point = [0, 0]\ntime = -1e-6"), "time = -1e-6", "detonations[0].time",
                    "must be >= 0");
  expect_refused_at(entry("point = [0, 0]\nvelocty = 8000"), "velocty", "detonations[0].velocty",
                    "did you mean 'velocity'?");
}

TEST(CaseReaderDetonations, RefusesBodiesThatDoNotDetonate) {
  const auto entry = [](std::string_view bodies) {
    return with_charges("[[detonations]]\npoint = [0, 0]\nbodies = " + std::string(bodies) + "\n");
  };
  expect_refused_at(entry("[\"charge\", \"wal\"]"), "bodies = [", "detonations[0].bodies[1]",
                    "unknown body 'wal'; did you mean 'wall'?");
  expect_refused_at(entry("[\"charge\", \"wall\"]"), "bodies = [", "detonations[0].bodies[1]",
                    "body 'wall' is of material 'steel' (eos 'mie-gruneisen'): only a body of a "
                    "JWL explosive");
  expect_refused_at(entry("[\"air\"]"), "bodies = [", "detonations[0].bodies[0]",
                    "(eos 'ideal-gas')");
  expect_refused_at(entry("[]"), "bodies = [", "detonations[0].bodies", "non-empty array");
  expect_refused_at(entry("[\"charge\", \"charge\"]"), "bodies = [", "detonations[0].bodies[1]",
                    "given twice");
  // No body of a JWL material: an entry without bodies has nothing to light.
  std::string inert(minimal_case);
  inert += "\n[[detonations]]\npoint = [0, 0]\n";
  expect_refused(inert, line_of(inert, "[[detonations]]"), "detonations[0]", "no body to detonate");
  // [[detonations]] must be an array of tables.
  const std::string scalar = "detonations = 1\n" + with_charges("");
  expect_refused_at(scalar, "detonations = 1", "detonations", "expected an array of tables");
}

// [burn]: the width of the programmed burn's ramp and the compression switch; defaults without
// the table; refused without a detonation to tune, or with a bad width.
TEST(CaseReaderDetonations, ReadsTheBurnSettings) {
  const std::string lit = with_charges("[[detonations]]\npoint = [0, 0]\n");
  CaseSpec spec = read_case_string(lit, "case.toml");
  EXPECT_EQ(spec.burn.width, 1.5);
  EXPECT_TRUE(spec.burn.compression);
  spec = read_case_string(lit + "\n[burn]\nwidth = 3\ncompression = false\n", "case.toml");
  EXPECT_EQ(spec.burn.width, 3.0);
  EXPECT_FALSE(spec.burn.compression);
  expect_refused_at(lit + "\n[burn]\nwidth = 0\n", "width = 0", "burn.width", "> 0");
  expect_refused_at(lit + "\n[burn]\nwidht = 2\n", "widht", "burn.widht", "width");
  const std::string unlit = std::string(minimal_case) + "\n[burn]\nwidth = 2\n";
  expect_refused_at(unlit, "[burn]", "burn", "the case has no detonation");
}

}  // namespace
}  // namespace shard
