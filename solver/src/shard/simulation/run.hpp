#pragma once
// The run loop: step until the end time (or step limit, or the stop criterion of
// broken_bonds_settled.hpp), telling every observer; a guard that trips (run_guards.hpp) or an
// interrupt ends it early, and every observer is told how it ended.

#include <csignal>
#include <span>

#include "shard/simulation/observer.hpp"
#include "shard/simulation/run_outcome.hpp"

namespace shard {

/// Runs the simulation to its end and returns how it ended. `interrupt`, when given, is read
/// between steps: a non-zero value (the signal's number, set by a signal handler) ends the run
/// after the step under way, as RunStatus::interrupted. A guard's GuardStop ends it as
/// RunStatus::stopped_by_guard (the guards also check the state after the last step); any other
/// exception is passed on after the observers were told (RunStatus::failed). A completed run of
/// a model with a stop criterion carries Simulation::end_reason() as its reason.
template <int Dim>
RunOutcome run(Simulation<Dim>& simulation, std::span<Observer<Dim>* const> observers,
               const volatile std::sig_atomic_t* interrupt = nullptr) {
  for (auto* o : observers)
    o->on_start(simulation);
  RunOutcome outcome{RunStatus::completed, {}, 0};
  try {
    while (!simulation.finished()) {
      if (interrupt && *interrupt != 0) {
        const int signal = static_cast<int>(*interrupt);
        outcome = {RunStatus::interrupted,
                   signal == SIGINT    ? "SIGINT"
                   : signal == SIGTERM ? "SIGTERM"
                                       : "signal " + std::to_string(signal),
                   signal};
        break;
      }
      simulation.step();
      for (auto* o : observers)
        o->on_step(simulation);
    }
    if (outcome.completed()) {
      simulation.check_state();
      outcome.reason = simulation.end_reason();
    }
  } catch (const GuardStop& stop) {
    outcome = {RunStatus::stopped_by_guard, stop.what(), 0};
  } catch (const std::exception& error) {
    const RunOutcome failed{RunStatus::failed, error.what(), 0};
    for (auto* o : observers)
      o->on_finish(simulation, failed);
    throw;
  } catch (...) {
    const RunOutcome failed{RunStatus::failed, "unknown error", 0};
    for (auto* o : observers)
      o->on_finish(simulation, failed);
    throw;
  }
  for (auto* o : observers)
    o->on_finish(simulation, outcome);
  return outcome;
}

}  // namespace shard
