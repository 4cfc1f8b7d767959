#pragma once
// What set the time step over a run: how many steps each criterion of the vote
// (simulation/time_step_vote.hpp) limited, for the run's summary. A run that takes many more
// steps than the Courant estimate then names the limit responsible (the hourglass control of
// total-Lagrangian SPH, contact, the growth cap).

#include <array>
#include <string>

#include "shard/simulation/observer.hpp"
#include "shard/simulation/simulation.hpp"
#include "shard/core/time_step_vote.hpp"

namespace shard {

/// Counts of the limits, and their summary line.
class TimeStepTally {
 public:
  void count(TimeStepLimit limit) { ++steps_[static_cast<std::size_t>(limit)]; }
  long steps(TimeStepLimit limit) const { return steps_[static_cast<std::size_t>(limit)]; }
  long total() const;
  /// "courant 881 (88.1 %), hourglass 119 (11.9 %)": each criterion that set a step, with its
  /// steps and their share, the most first (ties in the order of TimeStepLimit); "none" before
  /// the first step.
  std::string summary() const;

 private:
  std::array<long, kTimeStepLimitCount> steps_{};
};

/// The tally as an observer of a run: one count per step, of the vote that set it.
template <int Dim>
class TimeStepTallyObserver final : public Observer<Dim> {
 public:
  void on_step(const Simulation<Dim>& simulation) override {
    tally_.count(simulation.last_vote().limit);
  }
  const TimeStepTally& tally() const { return tally_; }

 private:
  TimeStepTally tally_;
};

}  // namespace shard
