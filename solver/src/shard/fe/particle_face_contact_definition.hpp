#pragma once
// What a model says about the contact between an SPH body and an FE body (a case's [[contacts]]
// entry naming both, docs/case-file.md): the SPH-FE contact of fe/particle_face_contact.hpp.
// Unset values come from the bodies when the simulation starts, by the rules of the
// particle-particle contact (contact/contact_interaction.hpp).

#include <optional>

#include "shard/contact/coulomb_friction.hpp"

namespace shard {

struct ParticleFaceContactDefinition {
  int body = 0;                       ///< the SPH body, index into Model::body_names
  int fe_body = 0;                    ///< the FE body, index into Model::fe_bodies
  std::optional<double> stiffness{};  ///< K, Pa; unset: the stiffness rule
  double exponent = 4.0;              ///< n > 1
  std::optional<double> spacing{};    ///< dp, m; unset: the SPH body's mean initial spacing
  CoulombFriction friction{};
};

}  // namespace shard
