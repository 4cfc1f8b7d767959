#pragma once
// Initial velocity profiles of a body (bodies[].velocity_profile in the case file,
// docs/case-file.md): added by the case builder on top of the body's uniform velocity.

#include <stdexcept>
#include <string>

#include "shard/case/case_spec.hpp"
#include "shard/core/tensor_types.hpp"

namespace shard {

/// kL of the first bending mode of a clamped-free (cantilever) beam: the first root of
/// cos kL cosh kL = -1 (the Euler-Bernoulli cantilever, e.g. Timoshenko, Young & Weaver,
/// Vibration Problems in Engineering), as used by Gray, Monaghan & Swift 2001 (CMAME 190:6641).
inline constexpr double cantilever_first_mode_kl = 1.8751040687119611;

/// The first cantilever mode shape at the fraction xi = s / L of the span from the root,
/// normalised to 1 at the tip (Gray, Monaghan & Swift 2001; PySPH oscillating_plate.py,
/// SPHinXsys test_2d_oscillating_beam):
///   phi(xi) = [M (cos(kL xi) - cosh(kL xi)) - N (sin(kL xi) - sinh(kL xi))] / Q,
///   M = sin kL + sinh kL, N = cos kL + cosh kL, Q = 2 (cos kL sinh kL - sin kL cosh kL).
/// phi(0) = 0, phi'(0) = 0 (clamped), phi(1) = 1 (M (cos - cosh) - N (sin - sinh) = Q at kL).
double cantilever_mode_shape(double xi);

/// The velocity component the profile adds along profile.direction at a point whose coordinate
/// along profile.axis is `coordinate`: amplitude phi((coordinate - root) / length) on the span
/// 0 <= coordinate - root <= length, and 0 outside it (the clamp, or beyond the tip).
double velocity_profile_value(const VelocityProfileSpec& profile, double coordinate);

/// Adds the profile to the velocity v of a particle at x: the radial speed along e_r, or the
/// cantilever mode; for the latter throws std::invalid_argument when the profile's axis or
/// direction is not one of the Dim coordinates, or they coincide.
template <int Dim>
void add_velocity_profile(const VelocityProfileSpec& profile, const Vec<Dim>& x, Vec<Dim>& v) {
  switch (profile.type) {
    case VelocityProfileType::radial: {
      // e_r: from the centre (2D) or the axis through it (3D), in the plane across the axis.
      Vec<Dim> radius = Vec<Dim>::Zero();
      for (int d = 0; d < Dim; ++d)
        radius[d] = x[d] - profile.centre[static_cast<std::size_t>(d)];
      if constexpr (Dim == 3) radius[profile.axis] = 0.0;
      const double r = radius.norm();
      if (r > 0.0) v += (profile.amplitude / r) * radius;
      return;
    }
    case VelocityProfileType::cantilever_mode:
      if (profile.axis < 0 || profile.axis >= Dim || profile.direction < 0 ||
          profile.direction >= Dim || profile.axis == profile.direction)
        throw std::invalid_argument("velocity profile: axis " + std::to_string(profile.axis) +
                                    " and direction " + std::to_string(profile.direction) +
                                    " must be two different coordinates of " + std::to_string(Dim) +
                                    "D");
      v[profile.direction] += velocity_profile_value(profile, x[profile.axis]);
      return;
  }
}

}  // namespace shard
