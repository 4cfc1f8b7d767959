#include "shard/materials/steinberg_guinan_strength.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace shard {

SteinbergGuinanStrength::SteinbergGuinanStrength(SteinbergGuinanParameters parameters)
    : parameters_(parameters) {
  const auto& q = parameters_;
  if (!(q.G0 > 0.0)) throw std::invalid_argument("Steinberg-Guinan strength: G0 must be > 0");
  if (!(q.Y0 >= 0.0)) throw std::invalid_argument("Steinberg-Guinan strength: Y0 must be >= 0");
  if (!(q.Y_max >= q.Y0))
    throw std::invalid_argument("Steinberg-Guinan strength: Y_max must be >= Y0");
  if (!(q.beta >= 0.0)) throw std::invalid_argument("Steinberg-Guinan strength: beta must be >= 0");
  if (!(q.n >= 0.0)) throw std::invalid_argument("Steinberg-Guinan strength: n must be >= 0");
  if (!(q.initial_plastic_strain >= 0.0))
    throw std::invalid_argument("Steinberg-Guinan strength: initial_plastic_strain must be >= 0");
  if (!(q.melt_temperature > 0.0))
    throw std::invalid_argument("Steinberg-Guinan strength: melt_temperature must be > 0");
}

double SteinbergGuinanStrength::melt_temperature(double eta) const {
  const auto& q = parameters_;
  return q.melt_temperature * std::exp(2.0 * q.a * (1.0 - 1.0 / eta)) *
         std::pow(eta, 2.0 * (q.gamma0 - q.a - 1.0 / 3.0));
}

double SteinbergGuinanStrength::modulus_factor(const StrengthState& state) const {
  const auto& q = parameters_;
  if (state.temperature >= melt_temperature(state.compression)) return 0.0;
  const double factor = 1.0 + q.A * state.pressure / std::cbrt(state.compression) -
                        q.B * (state.temperature - q.reference_temperature);
  return std::max(factor, 0.0);
}

double SteinbergGuinanStrength::shear_modulus(const StrengthState& state) const {
  return parameters_.G0 * modulus_factor(state);
}

double SteinbergGuinanStrength::yield_stress(const StrengthState& state) const {
  const auto& q = parameters_;
  const double eps = std::max(state.equivalent_plastic_strain, 0.0) + q.initial_plastic_strain;
  const double hardened = std::min(q.Y0 * std::pow(1.0 + q.beta * eps, q.n), q.Y_max);
  return hardened * modulus_factor(state);
}

double SteinbergGuinanStrength::hardening_modulus(const StrengthState& state) const {
  const auto& q = parameters_;
  const double eps = std::max(state.equivalent_plastic_strain, 0.0) + q.initial_plastic_strain;
  if (q.Y0 * std::pow(1.0 + q.beta * eps, q.n) >= q.Y_max) return 0.0;
  return q.Y0 * q.n * q.beta * std::pow(1.0 + q.beta * eps, q.n - 1.0) * modulus_factor(state);
}

}  // namespace shard
