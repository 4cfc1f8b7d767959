#include "shard/materials/elastic_constants.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace shard {

ElasticConstants elastic_constants_from(const ElasticInput& in, double rho0) {
  const int given = in.youngs_modulus.has_value() + in.poisson_ratio.has_value() +
                    in.bulk_modulus.has_value() + in.shear_modulus.has_value() +
                    in.bulk_sound_speed.has_value();
  if (given != 2)
    throw std::invalid_argument(
        "give exactly two elastic constants (of youngs_modulus, "
        "poisson_ratio, bulk_modulus, shear_modulus, bulk_sound_speed), "
        "not " +
        std::to_string(given));
  if (in.bulk_modulus && in.bulk_sound_speed)
    throw std::invalid_argument(
        "bulk_modulus and bulk_sound_speed both give K = rho0 c0^2: give "
        "one of them with youngs_modulus, poisson_ratio or shear_modulus");
  std::optional<double> K = in.bulk_modulus, G = in.shear_modulus;
  if (in.bulk_sound_speed) {
    if (!(rho0 > 0.0)) throw std::invalid_argument("bulk_sound_speed needs the density rho0 > 0");
    K = rho0 * *in.bulk_sound_speed * *in.bulk_sound_speed;
  }
  const auto E = in.youngs_modulus, nu = in.poisson_ratio;
  if (E && nu) {
    K = *E / (3.0 * (1.0 - 2.0 * *nu));
    G = *E / (2.0 * (1.0 + *nu));
  } else if (E && G) {
    K = *E * *G / (3.0 * (3.0 * *G - *E));
  } else if (E && K) {
    G = 3.0 * *K * *E / (9.0 * *K - *E);
  } else if (K && nu) {
    G = 3.0 * *K * (1.0 - 2.0 * *nu) / (2.0 * (1.0 + *nu));
  } else if (G && nu) {
    K = 2.0 * *G * (1.0 + *nu) / (3.0 * (1.0 - 2.0 * *nu));
  }
  const ElasticConstants c{K.value_or(0.0), G.value_or(0.0)};
  const double ratio = nu.value_or(c.poisson_ratio());
  if (!(std::isfinite(c.bulk_modulus) && std::isfinite(c.shear_modulus) && c.bulk_modulus > 0.0 &&
        c.shear_modulus > 0.0 && ratio > -1.0 && ratio < 0.5))
    throw std::invalid_argument(
        "these elastic constants are not those of a stable isotropic solid: K = " +
        std::to_string(c.bulk_modulus) + " Pa, G = " + std::to_string(c.shear_modulus) +
        " Pa, nu = " + std::to_string(ratio) + " (K > 0, G > 0 and -1 < nu < 0.5 are needed)");
  return c;
}

}  // namespace shard
