#pragma once
// Isotropic elastic constants from any pair a user has: Young's modulus E, Poisson's ratio nu,
// the bulk modulus K, the shear modulus G, or the bulk sound speed c0 = sqrt(K / rho0). Two of
// them fix the others (isotropic linear elasticity; e.g. Timoshenko & Goodier 1970, or any
// handbook's conversion table):
//   K = E / (3 (1 - 2 nu)),  G = E / (2 (1 + nu)),  K = E G / (3 (3 G - E)),  G = 3 K E / (9 K -
//   E), G = 3 K (1 - 2 nu) / (2 (1 + nu)),  K = 2 G (1 + nu) / (3 (1 - 2 nu)),  K = rho0 c0^2.
// The case file's `elastic_constants` of a material (docs/case-file.md) goes through here once, to
// the EOS's bulk stiffness and the strength model's shear modulus.

#include <optional>

namespace shard {

/// The constants a user gave: exactly two, not both K and c0.
struct ElasticInput {
  std::optional<double> youngs_modulus;    ///< E, Pa
  std::optional<double> poisson_ratio;     ///< nu
  std::optional<double> bulk_modulus;      ///< K, Pa
  std::optional<double> shear_modulus;     ///< G, Pa
  std::optional<double> bulk_sound_speed;  ///< c0 = sqrt(K / rho0), m/s
};

struct ElasticConstants {
  double bulk_modulus = 0.0;   ///< K, Pa
  double shear_modulus = 0.0;  ///< G, Pa
  double youngs_modulus() const {
    return 9.0 * bulk_modulus * shear_modulus / (3.0 * bulk_modulus + shear_modulus);
  }
  double poisson_ratio() const {
    return (3.0 * bulk_modulus - 2.0 * shear_modulus) /
           (2.0 * (3.0 * bulk_modulus + shear_modulus));
  }
};

/// K and G from the pair (rho0 in kg/m^3 for c0). Throws std::invalid_argument when the input is
/// not exactly two constants, is K with c0, or gives K <= 0, G <= 0 or nu outside (-1, 0.5).
ElasticConstants elastic_constants_from(const ElasticInput& input, double rho0);

}  // namespace shard
