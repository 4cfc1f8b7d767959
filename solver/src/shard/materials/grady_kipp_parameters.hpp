#pragma once
// The parameters of a brittle material's Grady-Kipp flaw-based tensile damage: the Weibull flaw
// distribution n(eps) = k eps^m and the crack speed. The model (flaws, activation, growth,
// effective stress) is described and computed in damage/grady_kipp_model.hpp and
// damage/flaw_damage.hpp; the parameters live here, at the level of the material that holds them
// (materials/material.hpp), so that materials/ does not include damage/.

#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace shard {

struct GradyKippParameters {
  double weibull_k = 0.0;           ///< k of n(eps) = k eps^m, flaws per m^3
  double weibull_m = 0.0;           ///< m, 1, > 0
  double crack_speed_factor = 0.4;  ///< c_g / c_l, 1, in (0, 1]
  std::uint64_t seed = 1;           ///< of the flaws' draw

  /// Throws std::invalid_argument naming the first parameter out of range.
  void validate() const {
    if (!(weibull_k > 0.0) || !std::isfinite(weibull_k))
      throw std::invalid_argument("Grady-Kipp damage: weibull_k must be > 0 (flaws per m^3)");
    if (!(weibull_m > 0.0) || !std::isfinite(weibull_m))
      throw std::invalid_argument("Grady-Kipp damage: weibull_m must be > 0");
    if (!(crack_speed_factor > 0.0 && crack_speed_factor <= 1.0))
      throw std::invalid_argument("Grady-Kipp damage: crack_speed_factor must be in (0, 1]");
  }
};

}  // namespace shard
