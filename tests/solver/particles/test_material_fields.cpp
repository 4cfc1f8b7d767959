// The output fields of the strength models carry their names and SI units.

#include <gtest/gtest.h>

#include "shard/particles/material_fields.hpp"

namespace shard {
namespace {

TEST(MaterialFields, NamesAndUnits) {
  EXPECT_EQ(fields::equivalent_plastic_strain.name, "equivalent_plastic_strain");
  EXPECT_EQ(fields::equivalent_plastic_strain.unit, "1");
  EXPECT_EQ(fields::temperature.name, "temperature");
  EXPECT_EQ(fields::temperature.unit, "K");
  EXPECT_EQ(fields::von_mises_stress.name, "von_mises_stress");
  EXPECT_EQ(fields::von_mises_stress.unit, "Pa");
  EXPECT_EQ(fields::plastic_strain_rate.name, "plastic_strain_rate");
  EXPECT_EQ(fields::plastic_strain_rate.unit, "1/s");
  for (const auto& field : {fields::equivalent_plastic_strain, fields::temperature,
                            fields::von_mises_stress, fields::plastic_strain_rate}) {
    EXPECT_EQ(field.rank, FieldRank::scalar);
    EXPECT_FALSE(field.description.empty());
    EXPECT_FALSE(field.symbol.empty());
  }
}

}  // namespace
}  // namespace shard
