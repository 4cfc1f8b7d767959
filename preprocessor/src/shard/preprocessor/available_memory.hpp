#pragma once
// The memory the machine can give a new run without swapping: MemAvailable of /proc/meminfo (the
// kernel's estimate of the memory available for starting new applications, free memory plus the
// reclaimable page cache and slabs; Linux 3.14 and later, Documentation/filesystems/proc.rst).
// Where it cannot be read (another system, an older kernel) there is no figure, and the memory
// check (memory_check.hpp) refuses nothing.

#include <optional>
#include <string_view>

namespace shard {

/// MemAvailable of a /proc/meminfo text ("MemAvailable:   12345678 kB"), in bytes; none when the
/// line is absent or unreadable.
std::optional<double> parse_mem_available(std::string_view meminfo);

/// MemAvailable of this machine's /proc/meminfo, in bytes; none where it cannot be read.
std::optional<double> available_memory_bytes();

}  // namespace shard
