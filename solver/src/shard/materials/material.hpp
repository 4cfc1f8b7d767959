#pragma once
// A material: an equation of state (strength and damage models join it later), and the table of
// the materials in a model, which updates each particle's pressure and sound speed.

#include <memory>
#include <string>
#include <vector>

#include "shard/materials/equation_of_state.hpp"
#include "shard/particles/particles.hpp"

namespace shard {

struct Material {
  std::string name;
  std::shared_ptr<const EquationOfState> eos;
};

/// Sets p and c of every particle from its material's EOS at its current rho and e.
template <int Dim>
void update_thermodynamic_state(const std::vector<Material>& materials, Particles<Dim>& particles);

}  // namespace shard
