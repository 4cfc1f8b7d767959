#pragma once
// Progress of a long run on a text stream (the terminal's stderr): step, simulated time and its
// fraction of the end time, time step and what limited it, wall-clock ETA and throughput in
// particle-steps per second. One line every `interval` wall-clock seconds, and a final line.

#include <chrono>
#include <ostream>

#include "shard/simulation/observer.hpp"

namespace shard {

template <int Dim>
class ProgressReporter final : public Observer<Dim> {
 public:
  ProgressReporter(std::ostream& out, double interval_seconds)
      : out_(out), interval_(interval_seconds) {}
  void on_start(const Simulation<Dim>& simulation) override;
  void on_step(const Simulation<Dim>& simulation) override;
  void on_finish(const Simulation<Dim>& simulation, const RunOutcome& outcome) override;

  /// Wall-clock seconds since on_start.
  double elapsed_seconds() const;
  /// Particle-steps per second over the whole run so far.
  double particle_steps_per_second(const Simulation<Dim>& simulation) const;

 private:
  void print_line(const Simulation<Dim>& simulation);
  using Clock = std::chrono::steady_clock;
  std::ostream& out_;
  double interval_;
  Clock::time_point start_;
  Clock::time_point last_line_;
};

/// "1:02:03" or "2:03" for a duration in seconds.
std::string format_duration(double seconds);

extern template class ProgressReporter<1>;
extern template class ProgressReporter<2>;
extern template class ProgressReporter<3>;

}  // namespace shard
