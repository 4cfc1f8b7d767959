#include "shard/preprocessor/velocity_profile.hpp"

#include <cmath>
#include <stdexcept>

namespace shard {

double cantilever_mode_shape(double xi) {
  const double kl = cantilever_first_mode_kl;
  const double M = std::sin(kl) + std::sinh(kl);
  const double N = std::cos(kl) + std::cosh(kl);
  const double Q = 2.0 * (std::cos(kl) * std::sinh(kl) - std::sin(kl) * std::cosh(kl));
  const double kx = kl * xi;
  return (M * (std::cos(kx) - std::cosh(kx)) - N * (std::sin(kx) - std::sinh(kx))) / Q;
}

double velocity_profile_value(const VelocityProfileSpec& profile, double coordinate) {
  if (profile.type != VelocityProfileType::cantilever_mode)
    throw std::invalid_argument("velocity_profile_value: the profile is not a cantilever mode");
  if (!(profile.length > 0.0))
    throw std::invalid_argument("velocity profile: the length must be > 0");
  const double s = coordinate - profile.root;
  if (s < 0.0 || s > profile.length) return 0.0;
  return profile.amplitude * cantilever_mode_shape(s / profile.length);
}

}  // namespace shard
