#include "shard/materials/johnson_cook_strength.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

namespace shard {

JohnsonCookStrength::JohnsonCookStrength(JohnsonCookParameters parameters)
    : parameters_(parameters) {
  const auto& q = parameters_;
  if (!(q.shear_modulus > 0.0))
    throw std::invalid_argument("Johnson-Cook strength: shear_modulus must be > 0");
  if (!(q.A >= 0.0)) throw std::invalid_argument("Johnson-Cook strength: A must be >= 0");
  if (!(q.B >= 0.0)) throw std::invalid_argument("Johnson-Cook strength: B must be >= 0");
  if (!(q.n > 0.0)) throw std::invalid_argument("Johnson-Cook strength: n must be > 0");
  if (!(q.C >= 0.0)) throw std::invalid_argument("Johnson-Cook strength: C must be >= 0");
  if (!(q.m > 0.0)) throw std::invalid_argument("Johnson-Cook strength: m must be > 0");
  if (!(q.reference_strain_rate > 0.0))
    throw std::invalid_argument("Johnson-Cook strength: reference_strain_rate must be > 0");
  if (!(q.melt_temperature > q.room_temperature))
    throw std::invalid_argument(
        "Johnson-Cook strength: melt_temperature must be > room_temperature");
}

double JohnsonCookStrength::rate_factor(double plastic_strain_rate) const {
  const double rate_star = plastic_strain_rate / parameters_.reference_strain_rate;
  return rate_star > 1.0 ? 1.0 + parameters_.C * std::log(rate_star) : 1.0;
}

double JohnsonCookStrength::thermal_factor(double T) const {
  const auto& q = parameters_;
  if (T <= q.room_temperature) return 1.0;
  if (T >= q.melt_temperature) return 0.0;
  const double T_star = (T - q.room_temperature) / (q.melt_temperature - q.room_temperature);
  return 1.0 - std::pow(T_star, q.m);
}

double JohnsonCookStrength::yield_stress(const StrengthState& state) const {
  const auto& q = parameters_;
  const double thermal = thermal_factor(state.temperature);
  if (thermal == 0.0) return 0.0;
  const double eps_p = std::max(state.equivalent_plastic_strain, 0.0);
  return (q.A + q.B * std::pow(eps_p, q.n)) * rate_factor(state.plastic_strain_rate) * thermal;
}

double JohnsonCookStrength::hardening_modulus(const StrengthState& state) const {
  const auto& q = parameters_;
  const double thermal = thermal_factor(state.temperature);
  if (thermal == 0.0 || q.B == 0.0) return 0.0;
  const double eps_p = std::max(state.equivalent_plastic_strain, 0.0);
  double dY_deps = 0.0;
  if (eps_p > 0.0) {
    dY_deps = q.B * q.n * std::pow(eps_p, q.n - 1.0);
  } else if (q.n < 1.0) {
    return std::numeric_limits<double>::infinity();
  } else if (q.n == 1.0) {
    dY_deps = q.B;
  }
  return dY_deps * rate_factor(state.plastic_strain_rate) * thermal;
}

namespace {

// The rows of johnson_cook.* in a case and a preset, in the order `shard materials` lists them.
constexpr ParameterRow<JohnsonCookParameters> kJohnsonCookStrengthParameters[] = {
    {"shear_modulus", "Pa", &JohnsonCookParameters::shear_modulus, kPositive,
     "G, the shear modulus (constant)"},
    {"A", "Pa", &JohnsonCookParameters::A, kNonNegative, "yield stress at eps_p = 0"},
    {"B", "Pa", &JohnsonCookParameters::B, kNonNegative, "hardening coefficient"},
    {"n", "1", &JohnsonCookParameters::n, kPositive, "hardening exponent"},
    {"C", "1", &JohnsonCookParameters::C, kNonNegative, "strain-rate coefficient"},
    {"m", "1", &JohnsonCookParameters::m, kPositive, "thermal-softening exponent"},
    {"reference_strain_rate", "1/s", &JohnsonCookParameters::reference_strain_rate, kPositive,
     "eps_dot_0, the reference plastic strain rate"},
    {"room_temperature", "K", &JohnsonCookParameters::room_temperature, kAnyValue,
     "T_r, below which there is no thermal softening"},
    {"melt_temperature", "K", &JohnsonCookParameters::melt_temperature, kAnyValue,
     "T_m, > room_temperature"},
};

}  // namespace

const StrengthDescriptor& johnson_cook_strength_model() {
  static const StrengthDescriptor model{
      "johnson-cook",
      "johnson_cook",
      "Johnson & Cook 1983 (Proc. 7th Int. Symp. Ballistics)",
      parameter_table(kJohnsonCookStrengthParameters),
      /*temperature_dependent=*/true,
      [](std::span<const double> values) -> std::shared_ptr<const StrengthModel> {
        return std::make_shared<JohnsonCookStrength>(
            parameters_from(kJohnsonCookStrengthParameters, values));
      }};
  return model;
}

std::string_view JohnsonCookStrength::name() const {
  return johnson_cook_strength_model().name;
}

}  // namespace shard
