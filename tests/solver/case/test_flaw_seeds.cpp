// The seeds of a case's random draws (case/flaw_seeds.hpp): every failure and damage model with a
// seed is moved by the offset (each draw of an ensemble is then another draw of the flaws), the
// models without one are left alone, and a seed that would leave the integers >= 0 is refused.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "case_reader_test_support.hpp"
#include "shard/case/flaw_seeds.hpp"

namespace shard {
namespace {

using namespace case_testing;

/// The minimal case with a steel (pair damage, seed 4) and a rock (Grady-Kipp, seed 9) and a
/// Johnson-Cook failure on a third material, which draws nothing.
std::string case_with_draws() {
  return std::string(minimal_case) +
         "\n[[materials]]\nname = \"steel\"\npreset = \"4340-steel\"\n[materials.damage]\n"
         "criterion = \"strain\"\nstrain = 0.2\nweibull_modulus = 8\nseed = 4\n"
         "\n[[materials]]\nname = \"rock\"\npreset = \"basalt\"\n[materials.failure]\n"
         "model = \"grady-kipp\"\nweibull_k = 4e35\nweibull_m = 9\nseed = 9\n"
         "\n[[materials]]\nname = \"copper\"\npreset = \"ofhc-copper\"\n[materials.failure]\n"
         "D1 = 0.54\nD2 = 4.89\nD3 = -3.03\nD4 = 0.014\nD5 = 1.12\n";
}

TEST(FlawSeeds, EveryModelWithASeedIsMovedByTheOffset) {
  CaseSpec spec = read_case_string(case_with_draws(), "case.toml");
  EXPECT_EQ(count_flaw_seeds(spec), 2u);
  EXPECT_EQ(offset_flaw_seeds(spec, 5), 2u);
  const Material steel = make_material(spec.materials[1].model, "steel");
  const Material rock = make_material(spec.materials[2].model, "rock");
  ASSERT_TRUE(steel.pair_damage.has_value());
  ASSERT_TRUE(rock.tensile_damage.has_value());
  EXPECT_EQ(steel.pair_damage->seed, 9u);
  EXPECT_EQ(rock.tensile_damage->seed, 14u);
  // The other parameters are untouched.
  EXPECT_EQ(steel.pair_damage->strain, 0.2);
  EXPECT_EQ(steel.pair_damage->weibull_modulus, 8.0);
  EXPECT_EQ(rock.tensile_damage->weibull_m, 9.0);
  const Material copper = make_material(spec.materials[3].model, "copper");
  ASSERT_TRUE(copper.failure.has_value());
  EXPECT_EQ(copper.failure->D1, 0.54);
}

TEST(FlawSeeds, ACaseWithoutADrawHasNoSeedToMove) {
  CaseSpec spec = read_case_string(minimal_case, "case.toml");
  EXPECT_EQ(count_flaw_seeds(spec), 0u);
  EXPECT_EQ(offset_flaw_seeds(spec, 3), 0u);
}

TEST(FlawSeeds, RefusesASeedOutsideTheIntegersASeedTakes) {
  CaseSpec spec = read_case_string(case_with_draws(), "case.toml");
  EXPECT_THROW(offset_flaw_seeds(spec, -5), std::invalid_argument);  // 4 - 5 < 0
  // Refused before any seed moved: the rock's 9 - 5 = 4 was not applied either.
  EXPECT_EQ(make_material(spec.materials[1].model, "steel").pair_damage->seed, 4u);
  EXPECT_EQ(make_material(spec.materials[2].model, "rock").tensile_damage->seed, 9u);
  CaseSpec large = read_case_string(case_with_draws(), "case.toml");
  try {
    offset_flaw_seeds(large, std::numeric_limits<std::int64_t>::max());
    FAIL() << "an offset past the largest seed was taken";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("material 'steel': seed 4 moved by"),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace shard
