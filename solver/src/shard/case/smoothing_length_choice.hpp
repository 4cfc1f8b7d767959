#pragma once
// The smoothing-length factor eta (h = eta dx) a case gets when it gives none, and the warning for
// one whose uncorrected gradient is known to be biased (docs/case-file.md, `[run]`; docs/solver.md,
// "Smoothing length"). On a regular lattice an uncorrected SPH gradient is m times the exact one
// (kernels/lattice_moments.hpp), so waves run m times too fast: with the cubic spline in 1D
// m = 1.022 at eta = 1.3 (a steel plate impact's shock ran 2.2 % fast) and exactly 1 at eta = 2; in
// 2D and 3D m is within 1.1 % of 1 at eta = 1.3.

#include <optional>
#include <string>

#include "shard/case/case_spec.hpp"

namespace shard {

/// Warn when |m - 1| exceeds this: the wave-speed bias of an uncorrected formulation.
inline constexpr double kSmoothingLengthBiasWarning = 0.02;

/// eta when the case gives none: 2.0 in 1D (the cubic spline's lattice gradient is exact there),
/// 1.3 in 2D and 3D.
inline double default_smoothing_length_factor(int dimension) {
  return dimension == 1 ? 2.0 : 1.3;
}

/// The warning for the run's kernel, dimension and eta when its formulation uses uncorrected
/// gradients (standard, moving-referential) and |m - 1| > kSmoothingLengthBiasWarning; none
/// otherwise. The text names the key, the bias and the remedy.
std::optional<std::string> smoothing_length_warning(const RunSpec& run);

}  // namespace shard
