#pragma once
// Fixed-size vector and tensor types for a Dim-dimensional simulation (Dim = 1, 2 or 3).

#include <Eigen/Core>

namespace shard {

/// A point or vector in Dim dimensions.
template <int Dim>
using Vec = Eigen::Matrix<double, Dim, 1>;

/// A second-order tensor in Dim dimensions (stress, velocity gradient, deformation gradient).
template <int Dim>
using Mat = Eigen::Matrix<double, Dim, Dim>;

/// Dimensions the solver is compiled for; each template is explicitly instantiated for these.
inline constexpr int kDimensions[] = {1, 2, 3};

}  // namespace shard
