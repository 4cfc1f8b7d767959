#pragma once
// The refusal of a run or a fill that would not fit in memory, made from its estimate before
// anything large is allocated (issue 25: a 1e8-particle box failed with std::bad_alloc after
// allocating gigabytes). `shard run` and `shard fill` check; `--no-memory-check` skips it
// (docs/cli.md).

#include <optional>
#include <stdexcept>
#include <string>

namespace shard {

/// Thrown when the estimate exceeds the available memory; the message has the figures.
class MemoryRefusal : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What the check compares: the particles and the bytes the estimate needs.
struct MemoryNeed {
  std::string what;  ///< "the case run.toml", "the fill of part.stl": starts the message
  double particles = 0.0;
  double bytes = 0.0;
  double bytes_per_particle = 0.0;
};

/// Throws MemoryRefusal when need.bytes > available: "WHAT needs about B of memory for N
/// particles (P bytes a particle), more than the A available (MemAvailable, /proc/meminfo); use a
/// coarser spacing or a smaller body, or --no-memory-check if you know better". Nothing when
/// available is none.
void check_memory(const MemoryNeed& need, std::optional<double> available);

/// A byte count for people: "512 B", "3.2 kB", "7.45 GB", "1.2e+04 TB" (powers of 1000).
std::string format_bytes(double bytes);

}  // namespace shard
