#pragma once
// Where a result came from (docs/results.md, "Provenance"): the program's version and git commit,
// the command line and the thread count of the run. The result writer stores it as root
// attributes beside the case text (/case) and the run's start and end times; `shard info` prints
// it.

#include <string>
#include <vector>

namespace shard {

struct RunProvenance {
  std::string version;       ///< Shard's version, "0.1.0"
  std::string commit;        ///< `git describe --always --dirty` when built, or "unknown"
  std::string command_line;  ///< the command as typed, arguments quoted where needed
  int threads = 0;           ///< OpenMP threads the run used (omp_get_max_threads)
  /// One line per restart from a checkpoint (root attribute restarts; ResultWriter::
  /// record_restart): when, from which step and time, the threads and the command line.
  std::vector<std::string> restarts;
};

}  // namespace shard
