#include "interrupt_signals.hpp"

namespace shard::cli {

namespace {
volatile std::sig_atomic_t interrupt_signal = 0;

/// Async-signal-safe: it only stores the signal's number.
extern "C" void record_interrupt(int signal) {
  interrupt_signal = signal;
}
}  // namespace

InterruptSignals::InterruptSignals() {
  interrupt_signal = 0;
  struct sigaction action {};
  action.sa_handler = record_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;  // the second signal: the default action, at once
  sigaction(SIGINT, &action, &previous_int_);
  sigaction(SIGTERM, &action, &previous_term_);
}

InterruptSignals::~InterruptSignals() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
}

const volatile std::sig_atomic_t* InterruptSignals::flag() {
  return &interrupt_signal;
}

}  // namespace shard::cli
