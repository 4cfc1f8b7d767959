#include "shard/monitoring/time_step_tally.hpp"

#include <algorithm>
#include <cstdio>
#include <numeric>

namespace shard {

long TimeStepTally::total() const {
  return std::accumulate(steps_.begin(), steps_.end(), 0L);
}

std::string TimeStepTally::summary() const {
  const long all = total();
  if (all == 0) return "none";
  std::array<std::size_t, kTimeStepLimitCount> order{};
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return steps_[a] > steps_[b]; });
  std::string line;
  for (const std::size_t k : order) {
    if (steps_[k] == 0) continue;
    char share[64];
    std::snprintf(share, sizeof share, "%ld (%.3g %%)", steps_[k],
                  100.0 * static_cast<double>(steps_[k]) / static_cast<double>(all));
    if (!line.empty()) line += ", ";
    line += std::string(time_step_limit_name(static_cast<TimeStepLimit>(k))) + " " + share;
  }
  return line;
}

}  // namespace shard
