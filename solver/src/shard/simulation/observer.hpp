#pragma once
// Something that watches a run: the result writer, the progress reporter, a test probe.
// The run loop (simulation/run.hpp) calls it; it never changes the simulation.

#include "shard/simulation/run_outcome.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard {

template <int Dim>
class Observer {
 public:
  virtual ~Observer() = default;
  virtual void on_start(const Simulation<Dim>&) {}
  virtual void on_step(const Simulation<Dim>&) {}
  /// Called once after the last step, with how the run ended (run_outcome.hpp): completed,
  /// stopped by a guard, interrupted (the place for what must be kept on an interrupt), failed.
  virtual void on_finish(const Simulation<Dim>&, const RunOutcome& /*outcome*/) {}
};

}  // namespace shard
