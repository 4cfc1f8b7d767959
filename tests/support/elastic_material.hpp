#pragma once
// A linear-elastic solid for tests: linear EOS p = K (rho / rho0 - 1) and a constant shear modulus
// G, no plasticity (materials/linear_eos.hpp, materials/elastic_strength.hpp).

#include <memory>
#include <string>

#include "shard/materials/elastic_strength.hpp"
#include "shard/materials/linear_eos.hpp"
#include "shard/materials/material.hpp"

namespace shard::testing {

inline Material elastic_material(const std::string& name, double rho0, double K, double G) {
  Material material;
  material.name = name;
  material.eos = std::make_shared<LinearEos>(LinearEosParameters{rho0, K});
  material.strength = std::make_shared<ElasticStrength>(ElasticParameters{G});
  material.reference_density = rho0;
  return material;
}

}  // namespace shard::testing
