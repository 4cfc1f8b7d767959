// The smoothing-length factor a case gets when it gives none, and the warning for a biased one
// (case/smoothing_length_choice.hpp; docs/case-file.md, [run]).
#include <gtest/gtest.h>

#include <string>

#include "case_reader_test_support.hpp"
#include "shard/case/smoothing_length_choice.hpp"

namespace shard {
namespace {

using namespace case_testing;

std::string one_d_case(const std::string& run_extra) {
  return "[run]\ndimension = 1\nend_time = 1e-3\n" + run_extra +
         "\n[[materials]]\nname = \"gas\"\n\n[[bodies]]\nname = \"tube\"\nmaterial = \"gas\"\n"
         "shape = { min = [0], max = [1] }\nspacing = 0.01\ndensity = 1\n"
         "specific_internal_energy = 2.5\n";
}

TEST(SmoothingLengthChoice, TheDefaultDependsOnTheDimension) {
  EXPECT_EQ(read_case_string(one_d_case(""), "case.toml").run.smoothing_length_factor, 2.0);
  EXPECT_EQ(read_case_string(minimal_case, "case.toml").run.smoothing_length_factor, 1.3);  // 2D
  EXPECT_EQ(read_case_string(one_d_case("smoothing_length_factor = 1.5"), "case.toml")
                .run.smoothing_length_factor,
            1.5);
}

TEST(SmoothingLengthChoice, WarnsWhereTheUncorrectedGradientIsBiased) {
  // 1D, cubic spline, eta = 1.3: +2.2 %.
  const auto warning = smoothing_length_warning(
      read_case_string(one_d_case("smoothing_length_factor = 1.3"), "case.toml").run);
  ASSERT_TRUE(warning.has_value());
  EXPECT_NE(warning->find("run.smoothing_length_factor = 1.3 in 1D with the cubic-spline kernel"),
            std::string::npos)
      << *warning;
  EXPECT_NE(warning->find("+2.2 % off"), std::string::npos) << *warning;
  EXPECT_NE(warning->find("waves run about 2.2 % fast"), std::string::npos) << *warning;
  // The defaults do not warn; a corrected formulation does not either.
  EXPECT_FALSE(smoothing_length_warning(read_case_string(one_d_case(""), "case.toml").run));
  EXPECT_FALSE(smoothing_length_warning(read_case_string(minimal_case, "case.toml").run));
  EXPECT_FALSE(smoothing_length_warning(
      read_case_string(one_d_case("smoothing_length_factor = 1.3\nformulation = \"cnsph\""),
                       "case.toml")
          .run));
  // The Wendland C2 in 2D at 1.3 is 2.6 % low: waves slow.
  RunSpec wendland = read_case_string(minimal_case, "case.toml").run;
  wendland.kernel = KernelType::wendland_c2;
  const auto slow = smoothing_length_warning(wendland);
  ASSERT_TRUE(slow.has_value());
  EXPECT_NE(slow->find("waves run about 2.6 % slow"), std::string::npos) << *slow;
}

}  // namespace
}  // namespace shard
