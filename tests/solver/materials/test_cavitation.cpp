// The cavitation cut-off of the pressure (materials/material.hpp, Material::minimum_pressure;
// docs/materials.md, "Cavitation"): a material given minimum_pressure carries no tension beyond
// it, the compression and the sound speed are the EOS's, and a positive value is refused.

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "shard/materials/material.hpp"
#include "shard/materials/material_library.hpp"

namespace shard {
namespace {

/// The water preset with the given cut-off, and two particles: one stretched 1 % (tension of
/// about -27 MPa from the Mie-Grueneisen EOS) and one compressed 1 %.
struct Water {
  std::vector<Material> materials;
  Particles<1> p;
  explicit Water(std::optional<double> minimum_pressure) {
    MaterialPreset preset = find_material_preset("water");
    if (minimum_pressure) set_material_parameter(preset, "minimum_pressure", *minimum_pressure);
    materials.push_back(make_material(preset, "water"));
    p.resize(2);
    p.rho[0] = 990.0;
    p.rho[1] = 1010.0;
    update_thermodynamic_state(materials, p);
  }
};

TEST(Cavitation, TheTensionIsCutAtTheMinimumPressureAndTheCompressionKept) {
  const Water eos(std::nullopt), cut(-1e6), none(0.0);
  ASSERT_LT(eos.p.p[0], -1e7) << "the EOS gives a tension here";
  EXPECT_EQ(cut.p.p[0], -1e6);
  EXPECT_EQ(none.p.p[0], 0.0);
  // Compression and sound speeds are the EOS's.
  EXPECT_GT(eos.p.p[1], 1e7);
  EXPECT_EQ(cut.p.p[1], eos.p.p[1]);
  EXPECT_EQ(none.p.p[1], eos.p.p[1]);
  EXPECT_EQ(none.p.c[0], eos.p.c[0]);
}

TEST(Cavitation, APositiveMinimumPressureIsRefused) {
  MaterialPreset preset = find_material_preset("water");
  set_material_parameter(preset, "minimum_pressure", 1e5);
  EXPECT_THROW(make_material(preset, "water"), std::invalid_argument);
}

}  // namespace
}  // namespace shard
