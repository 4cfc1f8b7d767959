#pragma once
// Output fields of the programmed burn of explosives (materials/programmed_burn.hpp), declared as
// in shard/particles/field_info.hpp.

#include "shard/particles/field_info.hpp"

namespace shard::fields {

inline constexpr FieldInfo lighting_time{
    "lighting_time", "t_l", "s",
    "time the detonation front reaches the particle, t_det + |x0 - x_det| / D (programmed burn; "
    "0 where no detonation lights it)",
    FieldRank::scalar};
inline constexpr FieldInfo detonation_velocity{
    "detonation_velocity", "D", "m/s",
    "velocity of the detonation front that lights the particle (0: no detonation lights it and "
    "the pressure is the EOS's)",
    FieldRank::scalar};
inline constexpr FieldInfo burn_fraction{
    "burn_fraction", "F", "1",
    "burnt fraction of an explosive lit by a detonation, p = F p_EOS (1 where no detonation "
    "lights the particle)",
    FieldRank::scalar};

}  // namespace shard::fields
