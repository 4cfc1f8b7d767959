#pragma once
// The run loop: step until the end time (or step limit), telling every observer.

#include <span>

#include "shard/simulation/observer.hpp"

namespace shard {

template <int Dim>
void run(Simulation<Dim>& simulation, std::span<Observer<Dim>* const> observers) {
  for (auto* o : observers)
    o->on_start(simulation);
  try {
    while (!simulation.finished()) {
      simulation.step();
      for (auto* o : observers)
        o->on_step(simulation);
    }
  } catch (...) {
    for (auto* o : observers)
      o->on_finish(simulation, false);
    throw;
  }
  for (auto* o : observers)
    o->on_finish(simulation, true);
}

}  // namespace shard
