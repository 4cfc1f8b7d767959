#pragma once
// The complete state of a Simulation as a checkpoint holds it (Simulation::save_state), for the
// restart tests that compare two runs bit for bit.

#include "shard/core/state_archive.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard::testing {

template <int Dim>
StateArchive saved_state(const Simulation<Dim>& simulation) {
  StateArchive archive;
  simulation.save_state(archive);
  return archive;
}

}  // namespace shard::testing
