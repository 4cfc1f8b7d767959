#pragma once
// The zero crossings of a signal sampled once per time step, for the periods of the vibration
// tests: each sign change between two samples is placed by linear interpolation.

#include <cstddef>
#include <vector>

namespace shard::testing {

class ZeroCrossings {
 public:
  /// Takes the sample value at time t (s); samples come in increasing time.
  void add(double t, double value) {
    if (started_ && (previous_value_ > 0.0) != (value > 0.0))
      times_.push_back(previous_t_ +
                       (t - previous_t_) * previous_value_ / (previous_value_ - value));
    started_ = true;
    previous_t_ = t;
    previous_value_ = value;
  }
  /// The crossing times (s), in order.
  const std::vector<double>& times() const { return times_; }
  std::size_t count() const { return times_.size(); }
  /// The period (s) of a signal that crosses zero twice per period: twice the mean spacing of
  /// the crossings; 0 with fewer than two.
  double period() const {
    if (times_.size() < 2) return 0.0;
    return 2.0 * (times_.back() - times_.front()) / static_cast<double>(times_.size() - 1);
  }

 private:
  std::vector<double> times_;
  bool started_ = false;
  double previous_t_ = 0.0, previous_value_ = 0.0;
};

}  // namespace shard::testing
