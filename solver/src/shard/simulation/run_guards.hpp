#pragma once
// The run's guards (docs/solver.md "Guards"): checks of the state at every step that stop a run
// whose state can no longer be trusted, instead of letting it run on to a "completed" nonsense:
// a non-finite position, velocity, density, energy or stress; a density or internal energy
// outside its equation of state's domain (materials/equation_of_state.hpp, EosDomain); a time
// step below a fraction of the run's first; a total energy that drifted too far from the
// initial one. The per-particle checks and the energy sums run inside the time-step vote's loop
// over the particles (simulation/time_step.cpp), which reads the same particles anyway.

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include "shard/core/name_table.hpp"
#include "shard/materials/equation_of_state.hpp"
#include "shard/particles/particles.hpp"

namespace shard {

/// "No particle": a GuardTrip or StateCheck without one.
inline constexpr std::size_t kNoParticle = std::numeric_limits<std::size_t>::max();

/// The thresholds of the guards: the case's [run] keys min_time_step_fraction and
/// max_energy_error (docs/case-file.md).
struct RunGuardSettings {
  /// A step below this fraction of the run's first step stops the run; 0: only a step of zero
  /// or a non-finite one does.
  double min_time_step_fraction = 1e-3;
  /// |E - E_0| / (K_0 + |U_0| + |P_0|) above this stops the run (E total, K kinetic, U internal,
  /// P potential energy, 0 the initial values); 0: not checked. Off for a model made in code
  /// (tests, benchmarks: many drive a body with a state or a velocity field that does not
  /// conserve energy); a case file's default is 0.05 (case/case_spec.hpp).
  double max_energy_error = 0.0;
};

/// What a guard found.
enum class GuardCriterion {
  non_finite_position,
  non_finite_velocity,
  non_finite_density,
  non_finite_energy,
  non_finite_stress,
  density_out_of_range,
  energy_out_of_range,
  time_step_collapse,
  energy_error,
};

inline constexpr NameTable<GuardCriterion, 9> kGuardCriterionNames{{{
    {GuardCriterion::non_finite_position, "non-finite position"},
    {GuardCriterion::non_finite_velocity, "non-finite velocity"},
    {GuardCriterion::non_finite_density, "non-finite density"},
    {GuardCriterion::non_finite_energy, "non-finite internal energy"},
    {GuardCriterion::non_finite_stress, "non-finite pressure or stress"},
    {GuardCriterion::density_out_of_range, "density outside the equation of state's domain"},
    {GuardCriterion::energy_out_of_range, "internal energy outside the equation of state's domain"},
    {GuardCriterion::time_step_collapse, "time step collapsed"},
    {GuardCriterion::energy_error, "total energy error"},
}}};

/// The first fault of particle i (in the order of GuardCriterion), or none. `domain` is the
/// EOS's of its material.
template <int Dim>
inline std::optional<GuardCriterion> particle_fault(const Particles<Dim>& p, std::size_t i,
                                                    const EosDomain& domain) {
  if (!p.x[i].allFinite()) return GuardCriterion::non_finite_position;
  if (!p.v[i].allFinite()) return GuardCriterion::non_finite_velocity;
  if (!std::isfinite(p.rho[i])) return GuardCriterion::non_finite_density;
  if (!std::isfinite(p.e[i])) return GuardCriterion::non_finite_energy;
  if (!std::isfinite(p.p[i]) || !p.S[i].allFinite()) return GuardCriterion::non_finite_stress;
  if (!(p.rho[i] > domain.rho_min && p.rho[i] < domain.rho_max))
    return GuardCriterion::density_out_of_range;
  if (!(p.e[i] >= domain.e_min)) return GuardCriterion::energy_out_of_range;
  return std::nullopt;
}

/// What the vote's loop measures for the guards besides dt: the faulty particle of the lowest
/// index (so that the diagnosis does not depend on the thread count) and the sums the total
/// energy needs.
template <int Dim>
struct StateCheck {
  /// In: the EOS domain of each material (Particles::material indexes it).
  std::span<const EosDomain> domains;
  /// Out: the faulty particle of lowest index (kNoParticle: none) and its fault.
  std::size_t fault_particle = kNoParticle;
  GuardCriterion fault = GuardCriterion::non_finite_position;
  double kinetic_energy = 0.0;   ///< J, sum m |v|^2 / 2
  double internal_energy = 0.0;  ///< J, sum m e
  /// kg m, sum m x (the gravitational potential is -g . sum m x).
  Vec<Dim> mass_moment = Vec<Dim>::Zero();
};

/// What a guard that stopped the run found: the criterion, the particle (kNoParticle for the energy
/// error and a step limited by no particle) and the diagnosis (simulation/guard_diagnosis.hpp).
struct GuardTrip {
  GuardCriterion criterion = GuardCriterion::non_finite_position;
  std::size_t particle = kNoParticle;
  std::string diagnosis;
};

/// Thrown by Simulation::step when a guard trips; the state is the one the guard checked (the
/// previous step's end), untouched. The run loop (simulation/run.hpp) stops the run on it.
class GuardStop : public std::runtime_error {
 public:
  explicit GuardStop(GuardTrip trip)
      : std::runtime_error(std::string(kGuardCriterionNames.name(trip.criterion)) + ": " +
                           trip.diagnosis),
        trip_(std::move(trip)) {}
  const GuardTrip& trip() const { return trip_; }

 private:
  GuardTrip trip_;
};

}  // namespace shard
