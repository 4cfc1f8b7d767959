#pragma once
// The deviatoric stress of the updated Lagrangian forms: its objective (Jaumann) rate, the von
// Mises equivalent stress, and one explicit update (elastic trial step, then radial return).
//
// Sign and index conventions: L = grad v with L_ij = d v_i / d x_j, D = (L + L^T)/2 the rate of
// deformation, W = (L - L^T)/2 the spin. The Jaumann rate of the deviatoric Cauchy stress S,
// written as its material time derivative (Libersky et al. 1993; Gray, Monaghan & Swift 2001,
// whose rotation-rate tensor is our W),
//
//   dS/dt = 2 G (D - tr(D)/3 I) + W S - S W   (= 2 G D' + S W^T + W S^T for symmetric S),
//
// so that under a pure spin (D = 0) S(t) = Q(t) S0 Q(t)^T with dQ/dt = W Q: the stress turns with
// the material and keeps its invariants.
//
// Dimensions below 3 store the in-plane Dim x Dim block of a traceless 3 x 3 deviator and take the
// out-of-plane rate of deformation to be zero: in 2D (plane strain) S_zz = -(S_xx + S_yy); in 1D
// (uniaxial strain) S_yy = S_zz = -S_xx / 2. von_mises_stress includes those components.

#include "shard/core/tensor_types.hpp"
#include "shard/materials/radial_return.hpp"
#include "shard/materials/strength_model.hpp"

namespace shard {

/// sigma_eq = sqrt(3/2 S:S) over the full 3 x 3 deviator (out-of-plane components as above), Pa.
template <int Dim>
double von_mises_stress(const Mat<Dim>& S);

/// dS/dt = 2 G (D - tr(D)/3 I) + W S - S W, Pa/s; L = grad v in 1/s, G in Pa.
template <int Dim>
Mat<Dim> jaumann_deviatoric_stress_rate(const Mat<Dim>& S, const Mat<Dim>& L, double G);

struct DeviatoricStressUpdate {
  double plastic_strain_increment = 0.0;  ///< d eps_p of the step, 1
  double equivalent_stress = 0.0;         ///< sigma_eq after the step, Pa
  double shear_modulus = 0.0;             ///< the G used, Pa
};

/// One step of length dt: S_trial = S + dt dS/dt with G = model.shear_modulus(state), then
/// S = radial_return(...).scale S_trial against model.yield_stress. The state is that at the start
/// of the step; the caller adds the returned d eps_p to it, sets the plastic strain rate to
/// d eps_p / dt and heats the particle by plastic_heating_temperature_increment.
template <int Dim>
DeviatoricStressUpdate update_deviatoric_stress(Mat<Dim>& S, const Mat<Dim>& L, double dt,
                                                const StrengthModel& model,
                                                const StrengthState& state);

}  // namespace shard
