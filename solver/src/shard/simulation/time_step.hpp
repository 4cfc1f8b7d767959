#pragma once
// The stable time step and who limits it. Two criteria (Monaghan 1992, Annu. Rev. Astron.
// Astrophys. 30:543, section 10.3):
//   Courant:  dt_i = cfl h_i / (k_i (c_i + h_i |div v_i| (1 + 1.2 beta_av)) + |v_i|)   signal
//             speed incl. AV, k_i >= 1 the formulation's gradient amplification (1 for standard
//             SPH), plus the particle's own speed |v_i|: the Courant-Friedrichs-Lewy bound for
//             a signal carried at c + |v| (Courant, Friedrichs & Lewy 1928, Math. Ann. 100:32),
//             so that no particle moves more than cfl h_i in a step. Lagrangian SPH needs it not
//             for the pair terms (they move with the particles) but for what does not move with
//             them: rigid walls, the other body of a contact and the neighbour skin
//             (docs/solver.md, "Time integration"),
//   force:    dt_i = force_factor sqrt(h_i / |a_i|),
// plus a cap on dt and on its growth from one step to the next, the contact package's own
// Courant limit (contact/body_contact.hpp) and the formulation's own stability limits
// (Formulation::limit_time_step: total-lagrangian's hourglass control). The vote
// (time_step_vote.hpp) names the criterion and the particle that set dt.

#include "shard/core/time_step_vote.hpp"
#include "shard/particles/particles.hpp"
#include "shard/simulation/model.hpp"
#include "shard/simulation/run_guards.hpp"

namespace shard {

/// The smallest stable dt over all particles.
/// beta_av: quadratic viscosity coefficient (Monaghan beta or VNR Q) for the signal speed;
/// signal_factors: k_i per particle (Formulation::signal_speed_factors), or empty for 1.
/// check: when given, the same loop also finds the faulty particle of lowest index and the
/// energy sums of the run's guards (run_guards.hpp; its `domains` name each material's EOS
/// domain).
template <int Dim>
TimeStepVote vote_time_step(const Particles<Dim>& particles, const TimeStepSettings& settings,
                            double beta_av, double previous_dt,
                            std::span<const double> signal_factors = {},
                            StateCheck<Dim>* check = nullptr);

}  // namespace shard
