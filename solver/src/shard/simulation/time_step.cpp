#include "shard/simulation/time_step.hpp"

#include <stdexcept>
#include <string>

#include <omp.h>
#include <cmath>
#include <limits>
#include <vector>

#include "shard/core/parallel.hpp"

namespace shard {

template <int Dim>
TimeStepVote vote_time_step(const Particles<Dim>& p, const TimeStepSettings& settings,
                            double beta_av, double previous_dt,
                            std::span<const double> signal_factors, StateCheck<Dim>* check) {
  const std::size_t n = p.size();
  if (!signal_factors.empty() && signal_factors.size() != n)
    throw std::invalid_argument("vote_time_step: " + std::to_string(signal_factors.size()) +
                                " signal-speed factors for " + std::to_string(n) + " particles");
  constexpr double infinity = std::numeric_limits<double>::infinity();
  // Thread-local minima merged in a critical section (no allocation); ties go to the lower
  // particle index so the vote does not depend on the thread count.
  TimeStepVote vote{infinity, TimeStepLimit::cap, 0};
  if (check) *check = StateCheck<Dim>{check->domains};
#pragma omp parallel if (parallel_worth(n))
  {
    TimeStepVote mine{infinity, TimeStepLimit::courant, 0};
    StateCheck<Dim> sums;  // this thread's part of *check
#pragma omp for schedule(static) nowait
    for (std::size_t i = 0; i < n; ++i) {
      const double div_v = std::abs(p.drho[i] / p.rho[i]);
      const double factor = signal_factors.empty() ? 1.0 : signal_factors[i];
      const double v2 = p.v[i].squaredNorm();
      const double signal =
          factor * (p.c[i] + p.h[i] * div_v * (1.0 + 1.2 * beta_av)) + std::sqrt(v2);
      if (check) {
        // Static schedule: a thread's indices increase, so its first fault is its lowest.
        if (sums.fault_particle == kNoParticle) {
          if (const auto fault = particle_fault(p, i, check->domains[p.material[i]])) {
            sums.fault_particle = i;
            sums.fault = *fault;
          }
        }
        sums.internal_energy += p.m[i] * p.e[i];
        // A stress particle (formulations/stress_point.hpp) carries the internal energy only,
        // as in measure_diagnostics.
        if (p.stress_point[i] == 0) {
          sums.kinetic_energy += 0.5 * p.m[i] * v2;
          sums.mass_moment += p.m[i] * p.x[i];
        }
      }
      if (signal > 0.0) {
        const double dt = settings.cfl * p.h[i] / signal;
        if (dt < mine.dt) mine = {dt, TimeStepLimit::courant, i};
      }
      const double a = p.a[i].norm();
      if (a > 0.0) {
        const double dt = settings.force_factor * std::sqrt(p.h[i] / a);
        if (dt < mine.dt) mine = {dt, TimeStepLimit::force, i};
      }
    }
#pragma omp critical(shard_time_step_vote)
    {
      if (mine.dt < vote.dt || (mine.dt == vote.dt && mine.particle < vote.particle)) vote = mine;
      if (check) {
        if (sums.fault_particle < check->fault_particle) {
          check->fault_particle = sums.fault_particle;
          check->fault = sums.fault;
        }
        check->kinetic_energy += sums.kinetic_energy;
        check->internal_energy += sums.internal_energy;
        check->mass_moment += sums.mass_moment;
      }
    }
  }
  if (settings.max_time_step > 0.0 && settings.max_time_step < vote.dt)
    vote = {settings.max_time_step, TimeStepLimit::cap, 0};
  if (previous_dt > 0.0 && settings.max_growth * previous_dt < vote.dt)
    vote = {settings.max_growth * previous_dt, TimeStepLimit::growth, vote.particle};
  // A cap names no particle; growth keeps the particle that would have limited the step.
  if (n > 0 && vote.limit != TimeStepLimit::cap) vote.particle_id = p.id[vote.particle];
  return vote;
}

template TimeStepVote vote_time_step(const Particles<1>&, const TimeStepSettings&, double, double,
                                     std::span<const double>, StateCheck<1>*);
template TimeStepVote vote_time_step(const Particles<2>&, const TimeStepSettings&, double, double,
                                     std::span<const double>, StateCheck<2>*);
template TimeStepVote vote_time_step(const Particles<3>&, const TimeStepSettings&, double, double,
                                     std::span<const double>, StateCheck<3>*);

}  // namespace shard
