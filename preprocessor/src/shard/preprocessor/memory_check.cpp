#include "shard/preprocessor/memory_check.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace shard {

std::string format_bytes(double bytes) {
  static constexpr const char* units[] = {"B", "kB", "MB", "GB", "TB"};
  int unit = 0;
  while (unit < 4 && std::abs(bytes) >= 1000.0) {
    bytes /= 1000.0;
    ++unit;
  }
  std::ostringstream text;
  text << std::setprecision(unit == 0 ? 4 : 3) << bytes << ' ' << units[unit];
  return text.str();
}

void check_memory(const MemoryNeed& need, std::optional<double> available) {
  if (!available || !(need.bytes > *available)) return;
  std::ostringstream message;
  message << need.what << " needs about " << format_bytes(need.bytes) << " of memory for "
          << std::setprecision(4) << need.particles << " particles (" << std::setprecision(4)
          << need.bytes_per_particle << " bytes a particle), more than the "
          << format_bytes(*available)
          << " available (MemAvailable, /proc/meminfo); use a coarser spacing or a smaller body, "
             "or --no-memory-check if you know better";
  throw MemoryRefusal(message.str());
}

}  // namespace shard
