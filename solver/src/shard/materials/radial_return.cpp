#include "shard/materials/radial_return.hpp"

#include <cmath>

namespace shard {

RadialReturn radial_return(double sigma_trial, double G, const StrengthModel& model,
                           const StrengthState& state) {
  const double Y_start = model.yield_stress(state);
  if (!(sigma_trial > Y_start)) return {1.0, 0.0, sigma_trial};
  if (!(G > 0.0)) return {Y_start / sigma_trial, 0.0, Y_start};

  const double three_G = 3.0 * G;
  StrengthState trial = state;
  // f(x) = sigma_trial - 3 G x - Y(eps_p + x): f(0) > 0, f(sigma_trial / 3G) = -Y <= 0.
  auto residual = [&](double x, double& dfdx) {
    trial.equivalent_plastic_strain = state.equivalent_plastic_strain + x;
    dfdx = -(three_G + model.hardening_modulus(trial));
    return sigma_trial - three_G * x - model.yield_stress(trial);
  };
  double lo = 0.0;
  double hi = sigma_trial / three_G;
  double x = 0.0;
  double dfdx = 0.0;
  double f = residual(x, dfdx);
  const double tolerance = 1e-14 * sigma_trial;
  for (int iteration = 0; iteration < 200 && std::abs(f) > tolerance; ++iteration) {
    if (f > 0.0) {
      lo = x;
    } else {
      hi = x;
    }
    // Newton inside the closed bracket; bisection when the step leaves it or makes no progress
    // (an infinite hardening modulus at eps_p = 0).
    double x_next = std::isfinite(dfdx) ? x - f / dfdx : x;
    if (!(x_next >= lo && x_next <= hi) || x_next == x) x_next = 0.5 * (lo + hi);
    if (x_next == x) break;
    x = x_next;
    f = residual(x, dfdx);
  }
  const double sigma = sigma_trial - three_G * x;
  return {sigma / sigma_trial, x, sigma};
}

}  // namespace shard
