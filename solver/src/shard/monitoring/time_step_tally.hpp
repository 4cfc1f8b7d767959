#pragma once
// What set the time step over a run: how many steps each criterion of the vote
// (core/time_step_vote.hpp) limited, for the run's summary. A run that takes many more
// steps than the Courant estimate then names the limit responsible (the hourglass control of
// total-Lagrangian SPH, contact, the growth cap).

#include <string>
#include <vector>

#include "shard/core/time_step_vote.hpp"
#include "shard/simulation/observer.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard {

/// Counts of the limits, and their summary line.
class TimeStepTally {
 public:
  TimeStepTally();
  void count(TimeStepLimit limit);
  long steps(TimeStepLimit limit) const;
  long total() const;
  /// "courant 881 (88.1 %), hourglass 119 (11.9 %)": each criterion that set a step, with its
  /// steps and their share, the most first (ties in the order of kTimeStepLimits, then of the
  /// first step each other limit set); "none" before the first step.
  std::string summary() const;

 private:
  struct Entry {
    TimeStepLimit limit;
    long steps = 0;
  };
  std::vector<Entry> entries_;  ///< kTimeStepLimits, then the other limits met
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
