#include "shard/case/smoothing_length_choice.hpp"

#include <cmath>
#include <cstdio>

#include "shard/kernels/lattice_moments.hpp"

namespace shard {

std::optional<std::string> smoothing_length_warning(const RunSpec& run) {
  const bool uncorrected = run.formulation == FormulationKind::standard ||
                           run.formulation == FormulationKind::moving_referential;
  if (!uncorrected) return std::nullopt;
  const double eta = run.smoothing_length_factor;
  const double bias = lattice_gradient_moment(run.dimension, run.kernel, eta) - 1.0;
  if (std::abs(bias) <= kSmoothingLengthBiasWarning) return std::nullopt;
  const double remedy = default_smoothing_length_factor(run.dimension);
  const double remedy_bias = lattice_gradient_moment(run.dimension, run.kernel, remedy) - 1.0;
  char text[512];
  std::snprintf(
      text, sizeof text,
      "run.smoothing_length_factor = %g in %dD with the %s kernel: the uncorrected "
      "gradient on a regular lattice is %+.1f %% off (docs/solver.md, \"Smoothing length\"), so "
      "waves run about %.1f %% %s; %g (this dimension's default) is off by %.2f %%, or "
      "use a corrected formulation (cnsph, total-lagrangian)",
      eta, run.dimension, std::string(kernel_name(run.kernel)).c_str(), 100.0 * bias,
      100.0 * std::abs(bias), bias > 0 ? "fast" : "slow", remedy, 100.0 * std::abs(remedy_bias));
  return std::string(text);
}

}  // namespace shard
