#pragma once
// A count a part of the solver keeps over a run (total-lagrangian's reference updates), reported
// by the part itself so that the run's summary prints it without knowing the part's type.

#include <string_view>

namespace shard {

struct RunCounter {
  std::string_view label;  ///< as the summary prints it, e.g. "reference updates"
  long value = 0;
};

}  // namespace shard
