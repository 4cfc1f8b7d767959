// Elastic constants from any pair (materials/elastic_constants.hpp): every allowed pair of E, nu,
// K, G and c0 taken from one solid gives back its K and G; the pairs that do not fix both, and
// constants of no stable isotropic solid, are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "shard/materials/elastic_constants.hpp"

namespace shard {
namespace {

// Copper of the Taylor bar (docs/validation.md, case D1): E = 117 GPa, nu = 0.35.
constexpr double E = 117e9, nu = 0.35, rho0 = 8930.0;
const double K = E / (3.0 * (1.0 - 2.0 * nu)), G = E / (2.0 * (1.0 + nu)), c0 = std::sqrt(K / rho0);

void expect_copper(const ElasticInput& input) {
  const ElasticConstants c = elastic_constants_from(input, rho0);
  EXPECT_NEAR(c.bulk_modulus / K, 1.0, 1e-12);
  EXPECT_NEAR(c.shear_modulus / G, 1.0, 1e-12);
  EXPECT_NEAR(c.youngs_modulus() / E, 1.0, 1e-12);
  EXPECT_NEAR(c.poisson_ratio(), nu, 1e-12);
}

TEST(ElasticConstants, EveryPairGivesTheSameSolid) {
  expect_copper({.youngs_modulus = E, .poisson_ratio = nu});
  expect_copper({.youngs_modulus = E, .shear_modulus = G});
  expect_copper({.youngs_modulus = E, .bulk_modulus = K});
  expect_copper({.poisson_ratio = nu, .bulk_modulus = K});
  expect_copper({.poisson_ratio = nu, .shear_modulus = G});
  expect_copper({.bulk_modulus = K, .shear_modulus = G});
  expect_copper({.shear_modulus = G, .bulk_sound_speed = c0});
  expect_copper({.poisson_ratio = nu, .bulk_sound_speed = c0});
  expect_copper({.youngs_modulus = E, .bulk_sound_speed = c0});
  EXPECT_NEAR(K, 130e9, 1e-3);  // the taylor-bar-copper preset's linear.bulk_modulus
}

TEST(ElasticConstants, RefusesWhatDoesNotFixKAndG) {
  EXPECT_THROW(elastic_constants_from({.youngs_modulus = E}, rho0), std::invalid_argument);
  EXPECT_THROW(
      elastic_constants_from({.youngs_modulus = E, .poisson_ratio = nu, .shear_modulus = G}, rho0),
      std::invalid_argument);
  EXPECT_THROW(elastic_constants_from({.bulk_modulus = K, .bulk_sound_speed = c0}, rho0),
               std::invalid_argument);
  // nu = 0.5 (incompressible), nu <= -1, E >= 3 G (nu >= 0.5).
  EXPECT_THROW(elastic_constants_from({.youngs_modulus = E, .poisson_ratio = 0.5}, rho0),
               std::invalid_argument);
  EXPECT_THROW(elastic_constants_from({.youngs_modulus = E, .poisson_ratio = -1.0}, rho0),
               std::invalid_argument);
  EXPECT_THROW(elastic_constants_from({.youngs_modulus = 3.5 * G, .shear_modulus = G}, rho0),
               std::invalid_argument);
  EXPECT_THROW(elastic_constants_from({.youngs_modulus = 10.0 * K, .bulk_modulus = K}, rho0),
               std::invalid_argument);
  EXPECT_THROW(elastic_constants_from({.shear_modulus = G, .bulk_sound_speed = c0}, 0.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace shard
