#pragma once
// What a model says about the contact between two bodies (the case's [[contacts]] entries, one per
// body pair): the potential's stiffness and exponent, the spacing it is normalised by, and the
// friction. Unset values are derived from the bodies when the simulation starts
// (contact_interaction.hpp).

#include <optional>

#include "shard/contact/coulomb_friction.hpp"

namespace shard {

struct ContactDefinition {
  int body_a = 0;  ///< index into Model::body_names
  int body_b = 0;
  std::optional<double> stiffness{};  ///< K, Pa; unset: the stiffness rule
  double exponent = 4.0;              ///< n > 1
  std::optional<double> spacing{};    ///< dp_avg, m; unset: the bodies' mean initial spacing
  CoulombFriction friction{};
};

}  // namespace shard
