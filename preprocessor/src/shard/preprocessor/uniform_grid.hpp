#pragma once
// The nodes min + (i, j, k) step of a box and the trilinear interpolation of values held at them:
// the background grids of the particle relaxation (level_set_grid.hpp, particle_relaxation.cpp).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "shard/core/tensor_types.hpp"

namespace shard {

class UniformGrid {
 public:
  UniformGrid() = default;
  /// The nodes that cover [min, max]. Throws std::invalid_argument for step <= 0, min > max, or
  /// more than 2e8 nodes.
  UniformGrid(const Vec<3>& min, const Vec<3>& max, double step) : origin_(min), step_(step) {
    if (!(step > 0.0)) throw std::invalid_argument("background grid: step must be > 0");
    if (!(max.array() >= min.array()).all())
      throw std::invalid_argument("background grid: max must not be below min");
    double nodes = 1.0;
    for (int d = 0; d < 3; ++d) {
      count_[d] = static_cast<std::int64_t>(std::ceil((max[d] - min[d]) / step)) + 1;
      nodes *= static_cast<double>(count_[d]);
    }
    if (nodes > 2e8)
      throw std::invalid_argument(
          "background grid: more than 2e8 nodes (the spacing is too small for the body)");
  }

  double step() const { return step_; }
  std::size_t size() const { return static_cast<std::size_t>(count_[0] * count_[1] * count_[2]); }
  std::int64_t index(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return (k * count_[1] + j) * count_[0] + i;
  }
  Vec<3> node(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return origin_ +
           step_ * Vec<3>(static_cast<double>(i), static_cast<double>(j), static_cast<double>(k));
  }
  Vec<3> node(std::size_t n) const {
    const auto m = static_cast<std::int64_t>(n);
    return node(m % count_[0], (m / count_[0]) % count_[1], m / (count_[0] * count_[1]));
  }
  /// The nodes' index range [lo, hi] in each direction of the box [x - reach, x + reach].
  void range(const Vec<3>& x, double reach, std::int64_t lo[3], std::int64_t hi[3]) const {
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::max<std::int64_t>(
          0, static_cast<std::int64_t>(std::ceil((x[d] - reach - origin_[d]) / step_)));
      hi[d] = std::min<std::int64_t>(
          count_[d] - 1,
          static_cast<std::int64_t>(std::floor((x[d] + reach - origin_[d]) / step_)));
    }
  }

  /// values (one per node) interpolated trilinearly at x (clamped into the grid); with gradient
  /// non-null, the interpolant's gradient there too (for scalar values).
  template <class T>
  T interpolate(const std::vector<T>& values, const Vec<3>& x, Vec<3>* gradient = nullptr) const {
    std::int64_t c[3];
    double t[3];
    for (int d = 0; d < 3; ++d) {
      const double u = std::clamp((x[d] - origin_[d]) / step_, 0.0,
                                  static_cast<double>(std::max<std::int64_t>(count_[d] - 1, 0)));
      c[d] = std::min<std::int64_t>(static_cast<std::int64_t>(u),
                                    std::max<std::int64_t>(count_[d] - 2, 0));
      t[d] = u - static_cast<double>(c[d]);
    }
    T sum = values.front() * 0.0;
    if (gradient) gradient->setZero();
    for (int corner = 0; corner < 8; ++corner) {
      const int a = corner & 1, b = (corner >> 1) & 1, e = (corner >> 2) & 1;
      const double wx = a ? t[0] : 1.0 - t[0], wy = b ? t[1] : 1.0 - t[1],
                   wz = e ? t[2] : 1.0 - t[2];
      const std::int64_t i = std::min(c[0] + a, count_[0] - 1),
                         j = std::min(c[1] + b, count_[1] - 1),
                         k = std::min(c[2] + e, count_[2] - 1);
      const T& value = values[static_cast<std::size_t>(index(i, j, k))];
      sum += value * (wx * wy * wz);
      if constexpr (std::is_same_v<T, double>) {
        if (gradient) {
          (*gradient)[0] += (a ? 1.0 : -1.0) * wy * wz * value;
          (*gradient)[1] += (b ? 1.0 : -1.0) * wx * wz * value;
          (*gradient)[2] += (e ? 1.0 : -1.0) * wx * wy * value;
        }
      }
    }
    return sum;
  }

 private:
  Vec<3> origin_ = Vec<3>::Zero();
  double step_ = 1.0;
  std::int64_t count_[3] = {1, 1, 1};
};

}  // namespace shard
