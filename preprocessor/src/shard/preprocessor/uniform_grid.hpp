#pragma once
// The nodes min + (i, j, k) step of a box (2D: (i, j)) and the multilinear interpolation of values
// held at them: the background grids of the particle relaxation (level_set_grid.hpp,
// particle_relaxation.cpp).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "shard/core/tensor_types.hpp"

namespace shard {

/// The nodes of a box in Dim = 2 or 3 dimensions (UniformGrid: 3D).
template <int Dim>
class BasicUniformGrid {
 public:
  using Index = std::array<std::int64_t, Dim>;

  BasicUniformGrid() { count_.fill(1); }
  /// The nodes that cover [min, max]. Throws std::invalid_argument for step <= 0, min > max, or
  /// more than 2e8 nodes.
  BasicUniformGrid(const Vec<Dim>& min, const Vec<Dim>& max, double step)
      : origin_(min), step_(step) {
    if (!(step > 0.0)) throw std::invalid_argument("background grid: step must be > 0");
    if (!(max.array() >= min.array()).all())
      throw std::invalid_argument("background grid: max must not be below min");
    double nodes = 1.0;
    for (int d = 0; d < Dim; ++d) {
      count_[d] = static_cast<std::int64_t>(std::ceil((max[d] - min[d]) / step)) + 1;
      nodes *= static_cast<double>(count_[d]);
    }
    if (nodes > 2e8)
      throw std::invalid_argument(
          "background grid: more than 2e8 nodes (the spacing is too small for the body)");
  }

  double step() const { return step_; }
  std::size_t size() const {
    std::int64_t n = 1;
    for (int d = 0; d < Dim; ++d)
      n *= count_[d];
    return static_cast<std::size_t>(n);
  }
  std::int64_t index(const Index& i) const {
    std::int64_t n = i[Dim - 1];
    for (int d = Dim - 2; d >= 0; --d)
      n = n * count_[d] + i[d];
    return n;
  }
  Vec<Dim> node(const Index& i) const {
    Vec<Dim> offset;
    for (int d = 0; d < Dim; ++d)
      offset[d] = static_cast<double>(i[d]);
    return origin_ + step_ * offset;
  }
  Vec<Dim> node(std::size_t n) const {
    auto m = static_cast<std::int64_t>(n);
    Index i;
    for (int d = 0; d < Dim; ++d) {
      i[d] = m % count_[d];
      m /= count_[d];
    }
    return node(i);
  }
  /// The nodes' index range [lo, hi] in each direction of the box [x - reach, x + reach].
  void range(const Vec<Dim>& x, double reach, Index& lo, Index& hi) const {
    for (int d = 0; d < Dim; ++d) {
      lo[d] = std::max<std::int64_t>(
          0, static_cast<std::int64_t>(std::ceil((x[d] - reach - origin_[d]) / step_)));
      hi[d] = std::min<std::int64_t>(
          count_[d] - 1,
          static_cast<std::int64_t>(std::floor((x[d] + reach - origin_[d]) / step_)));
    }
  }

  /// values (one per node) interpolated multilinearly (bilinearly, trilinearly) at x (clamped
  /// into the grid); with gradient non-null, the interpolant's gradient there too (for scalar
  /// values).
  template <class T>
  T interpolate(const std::vector<T>& values, const Vec<Dim>& x,
                Vec<Dim>* gradient = nullptr) const {
    Index c;
    double t[Dim];
    for (int d = 0; d < Dim; ++d) {
      const double u = std::clamp((x[d] - origin_[d]) / step_, 0.0,
                                  static_cast<double>(std::max<std::int64_t>(count_[d] - 1, 0)));
      c[d] = std::min<std::int64_t>(static_cast<std::int64_t>(u),
                                    std::max<std::int64_t>(count_[d] - 2, 0));
      t[d] = u - static_cast<double>(c[d]);
    }
    T sum = values.front() * 0.0;
    if (gradient) gradient->setZero();
    for (int corner = 0; corner < (1 << Dim); ++corner) {
      double w[Dim];
      Index i;
      for (int d = 0; d < Dim; ++d) {
        const int a = (corner >> d) & 1;
        w[d] = a ? t[d] : 1.0 - t[d];
        i[d] = std::min(c[d] + a, count_[d] - 1);
      }
      const T& value = values[static_cast<std::size_t>(index(i))];
      double weight = 1.0;
      for (int d = 0; d < Dim; ++d)
        weight *= w[d];
      sum += value * weight;
      if constexpr (std::is_same_v<T, double>) {
        if (gradient) {
          for (int d = 0; d < Dim; ++d) {
            double g = ((corner >> d) & 1) ? 1.0 : -1.0;
            for (int e = 0; e < Dim; ++e)
              if (e != d) g *= w[e];
            (*gradient)[d] += g * value;
          }
        }
      }
    }
    return sum;
  }

 private:
  Vec<Dim> origin_ = Vec<Dim>::Zero();
  double step_ = 1.0;
  Index count_;
};

using UniformGrid = BasicUniformGrid<3>;

}  // namespace shard
