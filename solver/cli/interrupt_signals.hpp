#pragma once
// SIGINT and SIGTERM during `shard run` (docs/cli.md, "Interrupts"): the first only sets a flag,
// which the run loop (simulation/run.hpp) reads between steps to stop after the current one; the
// handler is installed with SA_RESETHAND, so a second signal meets the default action and ends
// the process at once.

#include <csignal>

namespace shard::cli {

/// While alive, SIGINT and SIGTERM set flag() to the signal's number (once; the next one is the
/// default action again); the previous handlers come back when it is destroyed.
class InterruptSignals {
 public:
  InterruptSignals();
  ~InterruptSignals();
  InterruptSignals(const InterruptSignals&) = delete;
  InterruptSignals& operator=(const InterruptSignals&) = delete;

  /// 0, or the number of the first signal that arrived.
  static const volatile std::sig_atomic_t* flag();

 private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

/// The conventional exit code of a process stopped by signal: 128 + signal (130 SIGINT, 143
/// SIGTERM).
constexpr int exit_code_for_signal(int signal) {
  return 128 + signal;
}

}  // namespace shard::cli
