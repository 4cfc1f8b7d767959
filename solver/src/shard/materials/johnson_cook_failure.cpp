// The registry's description of Johnson-Cook fracture (johnson_cook_failure.hpp): the keys of
// [materials.failure] with model = "johnson-cook" (docs/case-file.md).

#include <iterator>

#include "shard/materials/fracture_model_descriptor.hpp"
#include "shard/materials/johnson_cook_failure.hpp"
#include "shard/materials/material.hpp"

namespace shard {
namespace {

// D1 .. D5 have no default (the material library has no fracture constants); the reference strain
// rate and the temperatures are a Johnson-Cook strength's where the material has one.
constexpr ModelParameter kJohnsonCookFailureParameters[] = {
    {"D1", "1", kNoDefault, kAnyValue,
     "the fracture constant D1 of eps_f = [D1 + D2 exp(D3 sigma*)] [1 + D4 ln eps_dot*] [1 + D5 "
     "T*]"},
    {"D2", "1", kNoDefault, kAnyValue, "the fracture constant D2, the factor of exp(D3 sigma*)"},
    {"D3", "1", kNoDefault, kAnyValue, "the fracture constant D3, of the stress triaxiality"},
    {"D4", "1", kNoDefault, kAnyValue, "the fracture constant D4, of the strain rate"},
    {"D5", "1", kNoDefault, kAnyValue, "the fracture constant D5, of the temperature"},
    {"reference_strain_rate",
     "1/s",
     kNoDefault,
     kPositive,
     "eps_dot_0, the reference strain rate",
     ParameterKind::real,
     {},
     {},
     "johnson_cook.reference_strain_rate"},
    {"room_temperature",
     "K",
     kNoDefault,
     kPositive,
     "T_r, the room temperature",
     ParameterKind::real,
     {},
     {},
     "johnson_cook.room_temperature"},
    {"melt_temperature",
     "K",
     kNoDefault,
     kPositive,
     "T_m, the melt temperature, > T_r",
     ParameterKind::real,
     {},
     {},
     "johnson_cook.melt_temperature"},
};

}  // namespace

const FailureDescriptor& johnson_cook_failure_model() {
  static const FailureDescriptor model{
      "johnson-cook",
      "johnson_cook_failure",
      "Johnson & Cook 1985 (Eng. Fract. Mech. 21, 31)",
      {std::begin(kJohnsonCookFailureParameters), std::end(kJohnsonCookFailureParameters)},
      "a material without strength has no plastic strain to fail by",
      [](const ModelValues& v, Material& material) {
        JohnsonCookFailureParameters p;
        p.D1 = v.real("D1");
        p.D2 = v.real("D2");
        p.D3 = v.real("D3");
        p.D4 = v.real("D4");
        p.D5 = v.real("D5");
        p.reference_strain_rate = v.real("reference_strain_rate");
        p.room_temperature = v.real("room_temperature");
        p.melt_temperature = v.real("melt_temperature");
        p.validate();
        material.failure = p;
      }};
  return model;
}

}  // namespace shard
