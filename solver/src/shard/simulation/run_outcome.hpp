#pragma once
// How a run ended (docs/cli.md "Exit codes", docs/results.md "Run status"): the run loop
// (simulation/run.hpp) tells every observer, the result writer records it as the root attribute
// `status`, and `shard run` turns it into its exit code.

#include <string>
#include <string_view>

namespace shard {

/// The state of a run. `running` until the run loop ends; a file left `running` comes from a run
/// that was killed.
enum class RunStatus {
  running,
  completed,         ///< reached its end time or step limit, or met its stop criterion
  stopped_by_guard,  ///< a guard found the state unusable (simulation/run_guards.hpp)
  interrupted,       ///< SIGINT or SIGTERM: stopped after the current step
  failed,            ///< an error (an exception) ended it
};

/// The outcome of a run: its status and why (the guard's diagnosis, the signal, the error's
/// message); for a completed run, empty, or with a stop criterion ([run].stop_when,
/// simulation/broken_bonds_settled.hpp) how it ended by it or why the criterion was not met.
struct RunOutcome {
  RunStatus status = RunStatus::running;
  std::string reason;
  int signal = 0;  ///< the signal number of an interrupted run

  bool completed() const { return status == RunStatus::completed; }
  /// The exit code of `shard run` for this outcome (docs/cli.md, "Exit codes"): 0 completed, 3
  /// stopped by a guard, 128 + the signal's number interrupted (130 SIGINT, 143 SIGTERM), 1
  /// failed (an error; also a run still running).
  int exit_code() const {
    switch (status) {
      case RunStatus::completed:
        return 0;
      case RunStatus::stopped_by_guard:
        return 3;
      case RunStatus::interrupted:
        return 128 + signal;
      case RunStatus::running:
      case RunStatus::failed:
        break;
    }
    return 1;
  }
  /// The text of the result's `status` attribute: "running", "completed" (whatever the reason),
  /// "stopped by a guard: REASON", "interrupted: REASON", "failed: REASON".
  std::string status_text() const {
    std::string_view head;
    switch (status) {
      case RunStatus::running:
        return "running";
      case RunStatus::completed:
        return "completed";
      case RunStatus::stopped_by_guard:
        head = "stopped by a guard";
        break;
      case RunStatus::interrupted:
        head = "interrupted";
        break;
      case RunStatus::failed:
        head = "failed";
        break;
    }
    return reason.empty() ? std::string(head) : std::string(head) + ": " + reason;
  }
};

}  // namespace shard
