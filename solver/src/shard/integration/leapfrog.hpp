#pragma once
// Kick-drift-kick leapfrog with predicted values for the rate evaluation (Springel 2005, MNRAS
// 364:1105, section 5, as used for SPH): over a step dt, with rates R_n known at t_n,
//   half kick   y_{n+1/2} = y_n + dt/2 R_n        for y = v, rho, e, h, S
//   drift       x_{n+1}   = x_n + dt v_{n+1/2}
//   predict     y*_{n+1}  = y_{n+1/2} + dt/2 R_n  (state at which R_{n+1} is evaluated)
//   rates       R_{n+1}   = R(x_{n+1}, y*_{n+1})
//   half kick   y_{n+1}   = y_{n+1/2} + dt/2 R_{n+1}.
// One rate evaluation per step; second order; the pair forces are applied as kicks, so linear
// momentum is conserved to round-off.

#include <span>
#include <string>
#include <vector>

#include "shard/core/state_archive.hpp"

#include "shard/particles/particles.hpp"

namespace shard {

template <int Dim>
class Leapfrog {
 public:
  /// integrate_density false: rho is computed from positions by the formulation, not kicked.
  explicit Leapfrog(bool integrate_density = true) : integrate_density_(integrate_density) {}

  /// Half kick with the current rates, drift, then leave the predicted state in `p` for the
  /// rate evaluation. Keeps the half-step values.
  void kick_drift_predict(Particles<Dim>& p, double dt) {
    half_kick(p, dt);
    drift_predict(p, dt);
  }
  /// The first half kick alone: sets the half-step values (v_half() and the others).
  void half_kick(const Particles<Dim>& p, double dt);
  /// The half-step velocities, which boundary conditions may constrain before the drift.
  std::span<Vec<Dim>> v_half() { return v_half_; }
  /// Drift with v_half(), then the predicted state in `p`.
  void drift_predict(Particles<Dim>& p, double dt) const;
  /// Final half kick from the half-step values with the new rates.
  void kick(Particles<Dim>& p, double dt) const;
  /// Puts the half-step values under `prefix` (the constraints of the next step read them
  /// before its half kick sets them), and takes them back.
  void save_state(StateArchive& archive, const std::string& prefix) const;
  void restore_state(const StateArchive& archive, const std::string& prefix);

 private:
  std::vector<Vec<Dim>> v_half_;
  bool integrate_density_;
  std::vector<double> rho_half_, e_half_, h_half_;
  std::vector<Mat<Dim>> S_half_;
};

extern template class Leapfrog<1>;
extern template class Leapfrog<2>;
extern template class Leapfrog<3>;

}  // namespace shard
