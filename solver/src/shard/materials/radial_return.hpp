#pragma once
// Radial return to the von Mises yield surface (Wilkins 1964; Simo & Hughes, Computational
// Inelasticity, 1998, ch. 3). Given the elastic trial deviator S_trial with equivalent stress
// sigma_trial = sqrt(3/2 S_trial : S_trial), plastic flow along the normal reduces it by 3 G d
// eps_p, so the consistent increment solves
//
//   f(d eps_p) = sigma_trial - 3 G d eps_p - Y(eps_p + d eps_p) = 0
//
// and S = S_trial (sigma_trial - 3 G d eps_p) / sigma_trial. With linear hardening Y = Y0 + H eps_p
// the solution is d eps_p = (sigma_trial - Y(eps_p)) / (3 G + H), found exactly by the first Newton
// step. For a general Y(eps_p) the root is bracketed in [0, sigma_trial / (3 G)] and found by
// Newton steps with bisection where a step would leave the bracket (Press et al., Numerical
// Recipes, 3rd ed., rtsafe), so the returned stress never lies outside the yield surface
// nor passes through it to below it (beyond round-off). Rate and temperature are held at the
// state's values during the return.

#include "shard/materials/strength_model.hpp"

namespace shard {

struct RadialReturn {
  double scale = 1.0;                     ///< S = scale S_trial, in [0, 1]
  double plastic_strain_increment = 0.0;  ///< d eps_p >= 0
  double equivalent_stress = 0.0;         ///< sigma_eq after the return, Pa
};

/// The return for a trial equivalent stress sigma_trial >= 0 with shear modulus G (the model's G
/// at the state, passed in so the caller evaluates it once) and the state at the start of the step.
/// Elastic (scale 1, no plastic strain) when sigma_trial <= Y(eps_p). With G = 0 the deviator is
/// scaled to Y with no plastic strain counted.
RadialReturn radial_return(double sigma_trial, double G, const StrengthModel& model,
                           const StrengthState& state);

}  // namespace shard
