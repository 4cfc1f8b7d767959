#pragma once
// Output fields of the strength models (declared as in shard/particles/field_info.hpp): the state
// a strength model carries per particle, written with its SI unit.

#include "shard/particles/field_info.hpp"

namespace shard::fields {

inline constexpr FieldInfo equivalent_plastic_strain{
    "equivalent_plastic_strain", "eps_p", "1",
    "accumulated von Mises equivalent plastic strain, integral of sqrt(2/3 dE_p:dE_p)",
    FieldRank::scalar};
inline constexpr FieldInfo temperature{
    "temperature", "T", "K", "temperature (initial value plus plastic heating)", FieldRank::scalar};
inline constexpr FieldInfo von_mises_stress{"von_mises_stress", "sigma_eq", "Pa",
                                            "von Mises equivalent stress sqrt(3/2 S:S)",
                                            FieldRank::scalar};
inline constexpr FieldInfo plastic_strain_rate{"plastic_strain_rate", "deps_p/dt", "1/s",
                                               "rate of equivalent plastic strain",
                                               FieldRank::scalar};
inline constexpr FieldInfo failure_damage{
    "failure_damage", "D_f", "1",
    "Johnson-Cook damage, sum of d eps_p / eps_f; >= 1: failed (no shear, no tension)",
    FieldRank::scalar};
inline constexpr FieldInfo tensile_damage{
    "tensile_damage", "D_t", "1",
    "Grady-Kipp tensile damage; shear and tension are carried by 1 - D_t, 1: failed",
    FieldRank::scalar};
inline constexpr FieldInfo activated_flaws{"activated_flaws", "n_a", "1",
                                           "number of the particle's Grady-Kipp flaws activated",
                                           FieldRank::scalar};

}  // namespace shard::fields
