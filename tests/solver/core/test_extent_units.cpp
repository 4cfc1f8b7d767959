#include "shard/core/extent_units.hpp"

#include <gtest/gtest.h>

namespace shard {
namespace {

TEST(ExtentUnits, ExtensiveUnitsArePerMetreIn2DAndPerSquareMetreIn1D) {
  EXPECT_EQ(unit_in_dimension("kg", 3), "kg");
  EXPECT_EQ(unit_in_dimension("kg", 2), "kg/m");
  EXPECT_EQ(unit_in_dimension("kg", 1), "kg/m^2");
  EXPECT_EQ(unit_in_dimension("J", 2), "J/m");
  EXPECT_EQ(unit_in_dimension("N", 1), "N/m^2");
  EXPECT_EQ(unit_in_dimension("kg m/s", 3), "kg m/s");
  EXPECT_EQ(unit_in_dimension("kg m/s", 2), "N s/m");
  EXPECT_EQ(unit_in_dimension("W", 2), "W/m");
}

TEST(ExtentUnits, IntensiveUnitsAreTheSameInEveryDimension) {
  for (int dim = 1; dim <= 3; ++dim)
    for (const char* unit : {"m", "m/s", "Pa", "kg/m^3", "J/kg", "1", "s", "K"})
      EXPECT_EQ(unit_in_dimension(unit, dim), unit) << unit << " in " << dim << "D";
}

}  // namespace
}  // namespace shard
