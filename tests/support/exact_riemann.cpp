#include "support/exact_riemann.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace shard::testing {

double specific_internal_energy(const GasState& state, double gamma) {
  return state.p / ((gamma - 1.0) * state.rho);
}

double sound_speed(const GasState& state, double gamma) {
  return std::sqrt(gamma * state.p / state.rho);
}

namespace {

/// f_K(p) and its derivative f_K'(p) for one side K (eqs. 4.6-4.7; derivatives in section 4.3.1).
struct PressureFunction {
  double f;
  double df;
};

/// Shock branch for p > p_K: f_K = (p - p_K) sqrt(A_K / (p + B_K)), A_K = 2 / ((gamma + 1)
/// rho_K), B_K = (gamma - 1) / (gamma + 1) p_K (eq. 4.8 data constants). Rarefaction branch for p
/// <= p_K: f_K = 2 c_K / (gamma - 1) ((p / p_K)^((gamma - 1) / (2 gamma)) - 1).
PressureFunction pressure_function(double p, const GasState& W_K, double c_K, double gamma) {
  if (p > W_K.p) {
    const double A_K = 2.0 / ((gamma + 1.0) * W_K.rho);
    const double B_K = (gamma - 1.0) / (gamma + 1.0) * W_K.p;
    const double root = std::sqrt(A_K / (B_K + p));
    return {(p - W_K.p) * root, root * (1.0 - 0.5 * (p - W_K.p) / (B_K + p))};
  }
  const double ratio = p / W_K.p;
  return {2.0 * c_K / (gamma - 1.0) * (std::pow(ratio, (gamma - 1.0) / (2.0 * gamma)) - 1.0),
          std::pow(ratio, -(gamma + 1.0) / (2.0 * gamma)) / (W_K.rho * c_K)};
}

/// Toro's adaptive initial guess (section 4.3.2, subroutine GUESSP): the primitive-variable
/// estimate p_PV (eq. 4.47) when it lies between p_L and p_R and p_max / p_min <= 2; otherwise the
/// two-rarefaction estimate p_TR (eq. 4.46) when p_PV < p_min, else the two-shock estimate p_TS
/// (eq. 4.48) evaluated at p_PV.
double initial_guess(const GasState& L, const GasState& R, double c_L, double c_R, double gamma) {
  const double p_min = std::min(L.p, R.p);
  const double p_max = std::max(L.p, R.p);
  const double p_PV =
      std::max(0.0, 0.5 * (L.p + R.p) - 0.125 * (R.u - L.u) * (L.rho + R.rho) * (c_L + c_R));
  if (p_max / p_min <= 2.0 && p_min <= p_PV && p_PV <= p_max) return p_PV;
  if (p_PV < p_min) {
    const double z = (gamma - 1.0) / (2.0 * gamma);
    const double p_TR = std::pow((c_L + c_R - 0.5 * (gamma - 1.0) * (R.u - L.u)) /
                                     (c_L / std::pow(L.p, z) + c_R / std::pow(R.p, z)),
                                 1.0 / z);
    return p_TR;
  }
  const double g_L =
      std::sqrt(2.0 / ((gamma + 1.0) * L.rho) / ((gamma - 1.0) / (gamma + 1.0) * L.p + p_PV));
  const double g_R =
      std::sqrt(2.0 / ((gamma + 1.0) * R.rho) / ((gamma - 1.0) / (gamma + 1.0) * R.p + p_PV));
  return (g_L * L.p + g_R * R.p - (R.u - L.u)) / (g_L + g_R);
}

/// Density behind a shock into state K, rho*K = rho_K (p*/p_K + (gamma - 1) / (gamma + 1)) /
/// ((gamma - 1) / (gamma + 1) p*/p_K + 1) (eqs. 4.50 and 4.57).
double shock_density(double p_star, const GasState& W_K, double gamma) {
  const double ratio = p_star / W_K.p;
  const double g = (gamma - 1.0) / (gamma + 1.0);
  return W_K.rho * (ratio + g) / (g * ratio + 1.0);
}

/// Density behind a rarefaction into state K, rho*K = rho_K (p*/p_K)^(1/gamma) (eqs. 4.53, 4.60).
double rarefaction_density(double p_star, const GasState& W_K, double gamma) {
  return W_K.rho * std::pow(p_star / W_K.p, 1.0 / gamma);
}

}  // namespace

ExactRiemannSolution::ExactRiemannSolution(GasState left, GasState right, double gamma,
                                           double x_diaphragm)
    : left_(left), right_(right), gamma_(gamma), x_diaphragm_(x_diaphragm) {
  if (!(gamma_ > 1.0)) throw std::invalid_argument("exact Riemann solution: gamma must be > 1");
  if (!(left_.rho > 0.0 && right_.rho > 0.0 && left_.p > 0.0 && right_.p > 0.0))
    throw std::invalid_argument(
        "exact Riemann solution: densities and pressures must be positive (no vacuum data)");
  c_left_ = sound_speed(left_, gamma_);
  c_right_ = sound_speed(right_, gamma_);
  const double du = right_.u - left_.u;
  // Pressure positivity condition (eq. 4.40): otherwise the two rarefactions leave vacuum.
  if (2.0 * (c_left_ + c_right_) / (gamma_ - 1.0) <= du)
    throw std::domain_error("exact Riemann solution: the initial data generate vacuum");

  // f is monotone increasing and concave (section 4.3.1), f(0) < 0 by the positivity condition,
  // so the root is bracketed by [0, p_hi] once f(p_hi) > 0. Newton steps (eq. 4.44) that leave the
  // bracket are replaced by bisection.
  auto f = [&](double p) {
    const PressureFunction fL = pressure_function(p, left_, c_left_, gamma_);
    const PressureFunction fR = pressure_function(p, right_, c_right_, gamma_);
    return PressureFunction{fL.f + fR.f + du, fL.df + fR.df};
  };
  double p_lo = 0.0;
  double p_hi = std::max(left_.p, right_.p);
  while (f(p_hi).f < 0.0)
    p_hi *= 2.0;
  double p = std::clamp(initial_guess(left_, right_, c_left_, c_right_, gamma_), 0.0, p_hi);
  if (!(p > 0.0)) p = 0.5 * p_hi;
  constexpr int max_iterations = 200;
  constexpr double tolerance = 1e-15;
  for (iterations_ = 1; iterations_ <= max_iterations; ++iterations_) {
    const PressureFunction F = f(p);
    if (F.f == 0.0) break;
    (F.f < 0.0 ? p_lo : p_hi) = p;
    double p_new = p - F.f / F.df;
    if (!(p_new > p_lo && p_new < p_hi)) p_new = 0.5 * (p_lo + p_hi);
    // Relative change CHA = 2 |p_new - p| / (p_new + p) (eq. 4.45).
    const double change = 2.0 * std::abs(p_new - p) / (p_new + p);
    p = p_new;
    if (change <= tolerance || p_hi - p_lo <= tolerance * p) break;
  }
  if (iterations_ > max_iterations)
    throw std::runtime_error("exact Riemann solution: Newton-Raphson did not converge");
  p_star_ = p;
  // u* = (u_L + u_R) / 2 + (f_R(p*) - f_L(p*)) / 2 (eq. 4.9).
  u_star_ =
      0.5 * (left_.u + right_.u) + 0.5 * (pressure_function(p_star_, right_, c_right_, gamma_).f -
                                          pressure_function(p_star_, left_, c_left_, gamma_).f);

  if (left_is_shock()) {
    rho_star_left_ = shock_density(p_star_, left_, gamma_);
    // S_L = u_L - c_L sqrt((gamma + 1) / (2 gamma) p*/p_L + (gamma - 1) / (2 gamma)) (eq. 4.52).
    const double Q = std::sqrt((gamma_ + 1.0) / (2.0 * gamma_) * p_star_ / left_.p +
                               (gamma_ - 1.0) / (2.0 * gamma_));
    left_head_speed_ = left_tail_speed_ = left_.u - c_left_ * Q;
  } else {
    rho_star_left_ = rarefaction_density(p_star_, left_, gamma_);
    // c*L = c_L (p*/p_L)^((gamma - 1) / (2 gamma)) (eq. 4.54); S_HL, S_TL (eq. 4.55).
    const double c_star = c_left_ * std::pow(p_star_ / left_.p, (gamma_ - 1.0) / (2.0 * gamma_));
    left_head_speed_ = left_.u - c_left_;
    left_tail_speed_ = u_star_ - c_star;
  }
  if (right_is_shock()) {
    rho_star_right_ = shock_density(p_star_, right_, gamma_);
    // S_R = u_R + c_R sqrt((gamma + 1) / (2 gamma) p*/p_R + (gamma - 1) / (2 gamma)) (eq. 4.59).
    const double Q = std::sqrt((gamma_ + 1.0) / (2.0 * gamma_) * p_star_ / right_.p +
                               (gamma_ - 1.0) / (2.0 * gamma_));
    right_head_speed_ = right_tail_speed_ = right_.u + c_right_ * Q;
  } else {
    rho_star_right_ = rarefaction_density(p_star_, right_, gamma_);
    // c*R = c_R (p*/p_R)^((gamma - 1) / (2 gamma)) (eq. 4.61); S_HR, S_TR (eq. 4.62).
    const double c_star = c_right_ * std::pow(p_star_ / right_.p, (gamma_ - 1.0) / (2.0 * gamma_));
    right_head_speed_ = right_.u + c_right_;
    right_tail_speed_ = u_star_ + c_star;
  }
}

GasState ExactRiemannSolution::sample(double x, double t) const {
  if (t < 0.0) throw std::invalid_argument("exact Riemann solution: t must be >= 0");
  if (t == 0.0) return x <= x_diaphragm_ ? left_ : right_;
  return sample_ray((x - x_diaphragm_) / t);
}

GasState ExactRiemannSolution::sample_ray(double S) const {
  const double g = gamma_;
  if (S <= u_star_) {
    // Left of the contact.
    if (S <= left_head_speed_) return left_;
    if (S >= left_tail_speed_) return star_left();
    // Inside the left fan (eq. 4.56): with k = 2 / (gamma + 1) + (gamma - 1) / ((gamma + 1) c_L)
    // (u_L - S), rho = rho_L k^(2 / (gamma - 1)), u = 2 / (gamma + 1) (c_L + (gamma - 1) / 2 u_L
    // + S), p = p_L k^(2 gamma / (gamma - 1)).
    const double k = 2.0 / (g + 1.0) + (g - 1.0) / ((g + 1.0) * c_left_) * (left_.u - S);
    return {left_.rho * std::pow(k, 2.0 / (g - 1.0)),
            2.0 / (g + 1.0) * (c_left_ + 0.5 * (g - 1.0) * left_.u + S),
            left_.p * std::pow(k, 2.0 * g / (g - 1.0))};
  }
  // Right of the contact.
  if (S >= right_head_speed_) return right_;
  if (S <= right_tail_speed_) return star_right();
  // Inside the right fan (eq. 4.63): k = 2 / (gamma + 1) - (gamma - 1) / ((gamma + 1) c_R)
  // (u_R - S), rho = rho_R k^(2 / (gamma - 1)), u = 2 / (gamma + 1) (-c_R + (gamma - 1) / 2 u_R
  // + S), p = p_R k^(2 gamma / (gamma - 1)).
  const double k = 2.0 / (g + 1.0) - (g - 1.0) / ((g + 1.0) * c_right_) * (right_.u - S);
  return {right_.rho * std::pow(k, 2.0 / (g - 1.0)),
          2.0 / (g + 1.0) * (-c_right_ + 0.5 * (g - 1.0) * right_.u + S),
          right_.p * std::pow(k, 2.0 * g / (g - 1.0))};
}

}  // namespace shard::testing
