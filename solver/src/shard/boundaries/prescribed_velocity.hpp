#pragma once
// Particles whose velocity is prescribed: clamps (v = 0) and driven parts (a constant velocity),
// in all or some components (a roller prescribes one). Essential boundary conditions on the
// particles themselves, as in FE: their prescribed components are v_i,k = V_k at every stage of
// the step, so they move exactly as prescribed; the material's force on them (their
// acceleration, still computed) is the reaction. The particles stay in their continuum and carry
// stress like any other (e.g. the clamped root of a cantilever, docs/validation.md, case C2).
//
// Particle i belongs to set k - 1 when its `constraint` field is k (0: free).

#include <array>
#include <span>
#include <string>

#include "shard/core/tensor_types.hpp"
#include "shard/particles/particles.hpp"

namespace shard {

template <int Dim>
struct PrescribedVelocity {
  std::string name;                      ///< for messages and the result ("clamp", ...)
  Vec<Dim> velocity = Vec<Dim>::Zero();  ///< m/s
  std::array<bool, Dim> prescribed{};    ///< which components are prescribed

  PrescribedVelocity() { prescribed.fill(true); }
};

/// Sets the prescribed components of v of every constrained particle (fields::constraint).
template <int Dim>
void apply_prescribed_velocities(std::span<const PrescribedVelocity<Dim>> sets,
                                 const Particles<Dim>& p, std::span<Vec<Dim>> v);

}  // namespace shard
