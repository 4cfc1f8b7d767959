// The registry's description of Grady-Kipp flaw-based tensile damage (grady_kipp_parameters.hpp;
// the model in damage/grady_kipp_model.hpp): the keys of [materials.failure] with
// model = "grady-kipp" (docs/case-file.md).

#include <iterator>

#include "shard/materials/fracture_model_descriptor.hpp"
#include "shard/materials/grady_kipp_parameters.hpp"
#include "shard/materials/material.hpp"

namespace shard {
namespace {

// k is per unit of the model's measure: per m^3 in 3D, per m^2 of the section in 2D, per m in 1D.
constexpr ModelParameter kGradyKippParameters[] = {
    {"weibull_k", "1/m^3", kNoDefault, kPositive, "k of the Weibull flaws n = k eps^m"},
    {"weibull_m", "1", kNoDefault, kPositive, "m of the Weibull flaws n = k eps^m"},
    {"crack_speed_factor", "1", GradyKippParameters{}.crack_speed_factor,
     ParameterBounds{0.0, 1.0, true, false},
     "c_g / c_l, the crack growth speed over the longitudinal wave speed"},
    {"seed", "1", static_cast<double>(GradyKippParameters{}.seed), kNonNegative,
     "of the flaws' draw (another seed gives other flaws)", ParameterKind::integer},
};

}  // namespace

const FailureDescriptor& grady_kipp_damage_model() {
  static const FailureDescriptor model{
      "grady-kipp",
      "grady_kipp",
      "Grady & Kipp 1980 (Int. J. Rock Mech. 17, 147); Benz & Asphaug 1994 (Icarus 107, 98), 1995 "
      "(Comput. Phys. Commun. 87, 253)",
      {std::begin(kGradyKippParameters), std::end(kGradyKippParameters)},
      "Grady-Kipp damage needs a solid with strength (E from K and G)",
      [](const ModelValues& v, Material& material) {
        GradyKippParameters p;
        p.weibull_k = v.real("weibull_k");
        p.weibull_m = v.real("weibull_m");
        p.crack_speed_factor = v.real("crack_speed_factor");
        p.seed = static_cast<std::uint64_t>(v.integer("seed"));  // >= 0: make checked the bounds
        p.validate();
        material.tensile_damage = p;
      }};
  return model;
}

}  // namespace shard
