#include "shard/monitoring/progress_reporter.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace shard {

std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char buffer[32];
  if (s >= 3600)
    std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  else
    std::snprintf(buffer, sizeof buffer, "%ld:%02ld", s / 60, s % 60);
  return buffer;
}

template <int Dim>
void ProgressReporter<Dim>::on_start(const Simulation<Dim>& simulation) {
  start_ = last_line_ = Clock::now();
  out_ << "shard: " << simulation.particles().size() << " particles, " << Dim << "D, formulation "
       << kFormulationNames.name(simulation.model().formulation) << ", end time "
       << simulation.model().end_time << " s\n";
  out_.flush();
}

template <int Dim>
double ProgressReporter<Dim>::elapsed_seconds() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

template <int Dim>
double ProgressReporter<Dim>::particle_steps_per_second(const Simulation<Dim>& simulation) const {
  const double elapsed = elapsed_seconds();
  return elapsed > 0 ? static_cast<double>(simulation.step_index()) *
                           static_cast<double>(simulation.particles().size()) / elapsed
                     : 0.0;
}

template <int Dim>
void ProgressReporter<Dim>::print_line(const Simulation<Dim>& simulation) {
  const double end = simulation.model().end_time;
  const double fraction = end > 0 ? simulation.time() / end : 0.0;
  const double elapsed = elapsed_seconds();
  const double eta = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : NAN;
  const auto& vote = simulation.last_vote();
  std::string limit(time_step_limit_name(vote.limit));
  if (vote.particle_id >= 0) limit += ", id " + std::to_string(vote.particle_id);
  char line[256];
  std::snprintf(line, sizeof line,
                "step %8ld  t = %.6e s (%5.1f %%)  dt = %.3e s [%s]  ETA %s  %.3g "
                "particle-steps/s",
                simulation.step_index(), simulation.time(), 100.0 * fraction, vote.dt,
                limit.c_str(), format_duration(eta).c_str(), particle_steps_per_second(simulation));
  out_ << line << '\n';
  out_.flush();
}

template <int Dim>
void ProgressReporter<Dim>::on_step(const Simulation<Dim>& simulation) {
  const auto now = Clock::now();
  if (std::chrono::duration<double>(now - last_line_).count() < interval_) return;
  last_line_ = now;
  print_line(simulation);
}

template <int Dim>
void ProgressReporter<Dim>::on_finish(const Simulation<Dim>& simulation,
                                      const RunOutcome& outcome) {
  print_line(simulation);
  out_ << (outcome.completed() ? "shard: finished" : "shard: stopped") << " after "
       << simulation.step_index() << " steps in " << format_duration(elapsed_seconds())
       << " (wall clock)\n";
  out_.flush();
}

template class ProgressReporter<1>;
template class ProgressReporter<2>;
template class ProgressReporter<3>;

}  // namespace shard
