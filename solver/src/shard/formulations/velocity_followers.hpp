#pragma once
// A capability of a formulation whose particles move with others (stress-point's stress
// particles, v_s = sum_I psi_sI v_I): the Simulation asks the formulation for it once, at its
// construction, and then completes the followers' rates and velocities through it. A formulation
// without followers does not implement it.

#include <span>

#include "shard/core/tensor_types.hpp"
#include "shard/particles/particles.hpp"

namespace shard {

template <int Dim>
class VelocityFollowers {
 public:
  virtual ~VelocityFollowers() = default;
  /// Called at the end of every rate evaluation, once all forces (contact, gravity) are in p.a:
  /// completes the followers' rates from the final ones of the particles they follow. With image
  /// particles, the Simulation first gives them their sources' accelerations.
  virtual void complete_rates(Particles<Dim>& particles) = 0;
  /// Called whenever kinematic constraints (walls, prescribed velocities) have changed the
  /// velocities v (the half-step ones before the drift, the final ones at the step's end): sets
  /// the followers' entries of v from the others' constrained ones, with the stencils of the last
  /// compute_rates(). A constraint changes a velocity without a force, so the followers'
  /// accelerations (complete_rates) do not see it. v has an entry for every particle of that
  /// evaluation, images included (the Simulation fills the images' from their sources').
  virtual void follow_velocities(std::span<Vec<Dim>> v) const = 0;
};

}  // namespace shard
