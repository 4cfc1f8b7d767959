#include "shard/monitoring/time_step_tally.hpp"

#include <algorithm>
#include <cstdio>
#include <numeric>

namespace shard {

TimeStepTally::TimeStepTally() {
  for (const TimeStepLimit limit : kTimeStepLimits)
    entries_.push_back({limit, 0});
}

void TimeStepTally::count(TimeStepLimit limit) {
  for (Entry& entry : entries_)
    if (entry.limit == limit) {
      ++entry.steps;
      return;
    }
  entries_.push_back({limit, 1});
}

long TimeStepTally::steps(TimeStepLimit limit) const {
  for (const Entry& entry : entries_)
    if (entry.limit == limit) return entry.steps;
  return 0;
}

long TimeStepTally::total() const {
  return std::accumulate(entries_.begin(), entries_.end(), 0L,
                         [](long sum, const Entry& entry) { return sum + entry.steps; });
}

std::string TimeStepTally::summary() const {
  const long all = total();
  if (all == 0) return "none";
  std::vector<Entry> order = entries_;
  std::stable_sort(order.begin(), order.end(),
                   [](const Entry& a, const Entry& b) { return a.steps > b.steps; });
  std::string line;
  for (const Entry& entry : order) {
    if (entry.steps == 0) continue;
    char share[64];
    std::snprintf(share, sizeof share, "%ld (%.3g %%)", entry.steps,
                  100.0 * static_cast<double>(entry.steps) / static_cast<double>(all));
    if (!line.empty()) line += ", ";
    line += std::string(entry.limit.name()) + " " + share;
  }
  return line;
}

}  // namespace shard
