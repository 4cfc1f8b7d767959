#pragma once
// The outcome of the time-step vote (simulation/time_step.hpp): dt, the criterion that set it and
// the particle, so that a collapsing step can be traced. Its own header so that the packages that
// lower dt by their own limits (contact, Formulation::limit_time_step) need not see the model.

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace shard {

enum class TimeStepLimit { courant, force, cap, growth, end_time, contact, hourglass };
/// The number of TimeStepLimit values (for tallies indexed by them).
inline constexpr std::size_t kTimeStepLimitCount = 7;
static_assert(static_cast<std::size_t>(TimeStepLimit::hourglass) + 1 == kTimeStepLimitCount);

std::string_view time_step_limit_name(TimeStepLimit limit);

struct TimeStepVote {
  double dt = 0.0;
  TimeStepLimit limit = TimeStepLimit::courant;
  std::size_t particle = 0;       ///< index of the limiting particle (courant, force, ...)
  std::int64_t particle_id = -1;  ///< its id; -1 when no particle limited dt (cap, end time)
};

}  // namespace shard
