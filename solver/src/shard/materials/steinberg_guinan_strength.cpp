#include "shard/materials/steinberg_guinan_strength.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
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

namespace {

// The rows of steinberg_guinan.* in a case and a preset, in the order `shard materials` lists them.
constexpr ParameterRow<SteinbergGuinanParameters> kSteinbergGuinanStrengthParameters[] = {
    {"G0", "Pa", &SteinbergGuinanParameters::G0, kPositive, "shear modulus at the reference state"},
    {"Y0", "Pa", &SteinbergGuinanParameters::Y0, kNonNegative,
     "yield stress at the reference state"},
    {"Y_max", "Pa", &SteinbergGuinanParameters::Y_max, kNonNegative,
     "work-hardening cap of Y0 [1 + beta (eps_p + eps_i)]^n, >= Y0"},
    {"beta", "1", &SteinbergGuinanParameters::beta, kNonNegative, "hardening constant"},
    {"n", "1", &SteinbergGuinanParameters::n, kNonNegative, "hardening exponent"},
    {"initial_plastic_strain", "1", &SteinbergGuinanParameters::initial_plastic_strain,
     kNonNegative, "eps_i"},
    {"A", "1/Pa", &SteinbergGuinanParameters::A, kAnyValue,
     "G'_p / G0, the pressure dependence of G and Y"},
    {"B", "1/K", &SteinbergGuinanParameters::B, kAnyValue,
     "-G'_T / G0, the temperature dependence of G and Y"},
    {"melt_temperature", "K", &SteinbergGuinanParameters::melt_temperature, kPositive,
     "T_m0, the melt temperature at rho0"},
    {"gamma0", "1", &SteinbergGuinanParameters::gamma0, kAnyValue,
     "Grueneisen Gamma0 of the melt law"},
    {"a", "1", &SteinbergGuinanParameters::a, kAnyValue,
     "coefficient of the volume dependence of Gamma"},
    {"reference_temperature", "K", &SteinbergGuinanParameters::reference_temperature, kAnyValue,
     "the 300 K of the model"},
};

}  // namespace

const StrengthDescriptor& steinberg_guinan_strength_model() {
  static const StrengthDescriptor model{
      "steinberg-guinan",
      "steinberg_guinan",
      "Steinberg, Cochran & Guinan 1980 (J. Appl. Phys. 51, 1498)",
      parameter_table(kSteinbergGuinanStrengthParameters),
      /*temperature_dependent=*/true,
      [](std::span<const double> values) -> std::shared_ptr<const StrengthModel> {
        return std::make_shared<SteinbergGuinanStrength>(
            parameters_from(kSteinbergGuinanStrengthParameters, values));
      }};
  return model;
}

std::string_view SteinbergGuinanStrength::name() const {
  return steinberg_guinan_strength_model().name;
}

}  // namespace shard
