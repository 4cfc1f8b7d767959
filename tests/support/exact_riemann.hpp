#pragma once
// Exact solution of the Riemann problem for the 1D Euler equations of an ideal gas, after Toro,
// Riemann Solvers and Numerical Methods for Fluid Dynamics, 3rd ed., chapter 4. Equation numbers
// in the comments refer to that chapter. Reference solution for the shock-tube verification cases
// (docs/validation.md, section B).

namespace shard::testing {

/// Primitive state of a 1D ideal gas.
struct GasState {
  double rho;  ///< density, kg/m^3
  double u;    ///< velocity, m/s
  double p;    ///< pressure, Pa
};

/// Specific internal energy of an ideal gas, e = p / ((gamma - 1) rho) (Toro eq. 1.22 solved for
/// e).
double specific_internal_energy(const GasState& state, double gamma);

/// Sound speed of an ideal gas, c = sqrt(gamma p / rho) (Toro eq. 3.6).
double sound_speed(const GasState& state, double gamma);

/// The self-similar solution W((x - x_diaphragm) / t) of the Riemann problem with data W_L for
/// x < x_diaphragm and W_R for x > x_diaphragm at t = 0.
///
/// The wave pattern is left wave / contact / right wave. Each of the non-linear waves is either a
/// shock (p* > p_K) or a rarefaction (p* <= p_K). The constructor solves f(p) = f_L(p) + f_R(p) +
/// (u_R - u_L) = 0 (eq. 4.5) for p* by a bracketed Newton-Raphson iteration (eqs. 4.44-4.45)
/// started from Toro's adaptive guess (PVRS eq. 4.47, two-rarefaction eq. 4.46 or two-shock eq.
/// 4.48), to round-off.
class ExactRiemannSolution {
 public:
  /// Solves the star region. Throws std::invalid_argument for gamma <= 1 or non-positive densities
  /// or pressures, and std::domain_error when the data generate vacuum, i.e. when the pressure
  /// positivity condition (Delta u)_crit = 2 c_L / (gamma - 1) + 2 c_R / (gamma - 1) > u_R - u_L
  /// (eq. 4.40) fails.
  ExactRiemannSolution(GasState left, GasState right, double gamma, double x_diaphragm);

  /// The solution at position x and time t >= 0 (section 4.5, sampling of figure 4.14). At t = 0
  /// it returns the initial data (the left state at x = x_diaphragm).
  GasState sample(double x, double t) const;

  /// The solution on the ray S = (x - x_diaphragm) / t (section 4.5).
  GasState sample_ray(double S) const;

  /// Pressure in the star region (root of eq. 4.5).
  double p_star() const { return p_star_; }
  /// Velocity in the star region, u* = (u_L + u_R) / 2 + (f_R(p*) - f_L(p*)) / 2 (eq. 4.9).
  double u_star() const { return u_star_; }
  /// Density left of the contact: shock eq. 4.50, rarefaction eq. 4.53 (isentropic).
  double rho_star_left() const { return rho_star_left_; }
  /// Density right of the contact: shock eq. 4.57, rarefaction eq. 4.60 (isentropic).
  double rho_star_right() const { return rho_star_right_; }
  /// The star states W*L = (rho*L, u*, p*) and W*R = (rho*R, u*, p*).
  GasState star_left() const { return {rho_star_left_, u_star_, p_star_}; }
  GasState star_right() const { return {rho_star_right_, u_star_, p_star_}; }

  bool left_is_shock() const { return p_star_ > left_.p; }
  bool right_is_shock() const { return p_star_ > right_.p; }

  /// Wave speeds. A shock has one speed, head and tail alike: S_L = u_L - c_L Q_L (eq. 4.52),
  /// S_R = u_R + c_R Q_R (eq. 4.59). A left rarefaction spans S_HL = u_L - c_L to S_TL = u* - c*L
  /// (eq. 4.55, c*L from eq. 4.54); a right one spans S_TR = u* + c*R to S_HR = u_R + c_R
  /// (eq. 4.62, c*R from eq. 4.61). The contact moves at u*.
  double left_head_speed() const { return left_head_speed_; }
  double left_tail_speed() const { return left_tail_speed_; }
  double right_tail_speed() const { return right_tail_speed_; }
  double right_head_speed() const { return right_head_speed_; }

  /// Wave positions x_diaphragm + S t at time t. The head of a wave is the edge that meets the
  /// undisturbed state; for a shock head and tail coincide.
  double left_head(double t) const { return x_diaphragm_ + left_head_speed_ * t; }
  double left_tail(double t) const { return x_diaphragm_ + left_tail_speed_ * t; }
  double contact(double t) const { return x_diaphragm_ + u_star_ * t; }
  double right_tail(double t) const { return x_diaphragm_ + right_tail_speed_ * t; }
  double right_head(double t) const { return x_diaphragm_ + right_head_speed_ * t; }
  /// Position of the right wave's front (the shock when right_is_shock()), = right_head(t).
  double right_wave(double t) const { return right_head(t); }
  /// Position of the left wave's front (the shock when left_is_shock()), = left_head(t).
  double left_wave(double t) const { return left_head(t); }

  const GasState& left() const { return left_; }
  const GasState& right() const { return right_; }
  double gamma() const { return gamma_; }
  double x_diaphragm() const { return x_diaphragm_; }
  /// Newton-Raphson iterations the constructor took to converge.
  int iterations() const { return iterations_; }

 private:
  GasState left_;
  GasState right_;
  double gamma_;
  double x_diaphragm_;
  double c_left_;
  double c_right_;
  double p_star_ = 0.0;
  double u_star_ = 0.0;
  double rho_star_left_ = 0.0;
  double rho_star_right_ = 0.0;
  double left_head_speed_ = 0.0;
  double left_tail_speed_ = 0.0;
  double right_tail_speed_ = 0.0;
  double right_head_speed_ = 0.0;
  int iterations_ = 0;
};

}  // namespace shard::testing
