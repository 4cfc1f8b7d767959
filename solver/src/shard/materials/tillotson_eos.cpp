#include "shard/materials/tillotson_eos.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace shard {

TillotsonEos::TillotsonEos(TillotsonParameters parameters) : parameters_(parameters) {
  const auto& q = parameters_;
  if (!(q.reference_density > 0.0))
    throw std::invalid_argument("Tillotson EOS: reference_density must be > 0");
  if (!(q.A > 0.0)) throw std::invalid_argument("Tillotson EOS: A must be > 0");
  if (!(q.B >= 0.0)) throw std::invalid_argument("Tillotson EOS: B must be >= 0");
  if (!(q.E0 > 0.0)) throw std::invalid_argument("Tillotson EOS: E0 must be > 0");
  if (!(q.E_iv >= 0.0)) throw std::invalid_argument("Tillotson EOS: E_iv must be >= 0");
  if (!(q.E_cv > q.E_iv))
    throw std::invalid_argument(
        "Tillotson EOS: E_cv must be > E_iv (got E_iv = " + std::to_string(q.E_iv) +
        ", E_cv = " + std::to_string(q.E_cv) + " J/kg)");
  if (!(q.a >= 0.0)) throw std::invalid_argument("Tillotson EOS: a must be >= 0");
  if (!(q.b >= 0.0)) throw std::invalid_argument("Tillotson EOS: b must be >= 0");
  if (!(q.alpha >= 0.0)) throw std::invalid_argument("Tillotson EOS: alpha must be >= 0");
  if (!(q.beta >= 0.0)) throw std::invalid_argument("Tillotson EOS: beta must be >= 0");
}

TillotsonEos::Region TillotsonEos::region(double rho, double e) const {
  const auto& q = parameters_;
  e = std::max(e, 0.0);
  if (rho >= q.reference_density || e <= q.E_iv) return Region::compressed_or_cold;
  if (e >= q.E_cv) return Region::hot_expanded;
  return Region::partly_vaporized;
}

TillotsonEos::Derivatives TillotsonEos::compressed(double rho, double e) const {
  const auto& q = parameters_;
  const double rho0 = q.reference_density;
  const double eta = rho / rho0;
  const double mu = eta - 1.0;
  const double x = e / (q.E0 * eta * eta);
  const double x1 = x + 1.0;
  Derivatives d;
  d.p = (q.a + q.b / x1) * rho * e + q.A * mu + q.B * mu * mu;
  d.dp_drho = q.a * e + q.b * e * (1.0 + 3.0 * x) / (x1 * x1) + (q.A + 2.0 * q.B * mu) / rho0;
  d.dp_de = q.a * rho + q.b * rho / (x1 * x1);
  return d;
}

TillotsonEos::Derivatives TillotsonEos::expanded(double rho, double e) const {
  const auto& q = parameters_;
  const double rho0 = q.reference_density;
  const double eta = rho / rho0;
  const double mu = eta - 1.0;
  const double z = rho0 / rho - 1.0;
  const double x = e / (q.E0 * eta * eta);
  const double x1 = x + 1.0;
  const double E_a = std::exp(-q.alpha * z * z);
  const double E_b = std::exp(-q.beta * z);
  const double dz_drho = -rho0 / (rho * rho);
  const double bracket = q.b * rho * e / x1 + q.A * mu * E_b;
  Derivatives d;
  d.p = q.a * rho * e + bracket * E_a;
  const double dbracket_drho =
      q.b * e * (1.0 + 3.0 * x) / (x1 * x1) + q.A * E_b * (1.0 / rho0 - q.beta * mu * dz_drho);
  d.dp_drho = q.a * e + E_a * dbracket_drho - 2.0 * q.alpha * z * dz_drho * E_a * bracket;
  d.dp_de = q.a * rho + q.b * rho * E_a / (x1 * x1);
  return d;
}

TillotsonEos::Derivatives TillotsonEos::state(double rho, double e) const {
  const auto& q = parameters_;
  e = std::max(e, 0.0);
  switch (region(rho, e)) {
    case Region::compressed_or_cold:
      return compressed(rho, e);
    case Region::hot_expanded:
      return expanded(rho, e);
    case Region::partly_vaporized:
      break;
  }
  const Derivatives c = compressed(rho, e);
  const Derivatives h = expanded(rho, e);
  const double width = q.E_cv - q.E_iv;
  const double w = (e - q.E_iv) / width;
  Derivatives d;
  d.p = (1.0 - w) * c.p + w * h.p;
  d.dp_drho = (1.0 - w) * c.dp_drho + w * h.dp_drho;
  d.dp_de = (1.0 - w) * c.dp_de + w * h.dp_de + (h.p - c.p) / width;
  return d;
}

double TillotsonEos::unfloored_sound_speed_squared(double rho, double e) const {
  const Derivatives d = state(rho, e);
  return d.dp_drho + d.p / (rho * rho) * d.dp_de;
}

ThermodynamicState TillotsonEos::evaluate(double rho, double e) const {
  const auto& q = parameters_;
  const Derivatives d = state(rho, e);
  const double c2 = d.dp_drho + d.p / (rho * rho) * d.dp_de;
  const double c2_gas = (q.a + 1.0) * std::max(d.p, 0.0) / rho;
  const double c2_min = kSoundSpeedFloor * kSoundSpeedFloor * q.A / q.reference_density;
  return {d.p, std::sqrt(std::max({c2, c2_gas, c2_min}))};
}

double TillotsonEos::specific_energy_for_pressure(double rho, double p) const {
  const auto& q = parameters_;
  const double p_cold = state(rho, 0.0).p;
  if (p == p_cold) return 0.0;
  if (p < p_cold)
    throw std::invalid_argument(
        "Tillotson EOS: pressure " + std::to_string(p) + " Pa at density " + std::to_string(rho) +
        " kg/m^3 is below the cold pressure p(rho, 0) = " + std::to_string(p_cold) +
        " Pa and would need e < 0");
  // Bracket: double e_hi from E0 until p(rho, e_hi) >= p.
  double lo = 0.0;
  double hi = q.E0;
  while (state(rho, hi).p < p) {
    lo = hi;
    hi *= 2.0;
    if (hi > 1e6 * q.E_cv)
      throw std::invalid_argument("Tillotson EOS: no specific energy up to " +
                                  std::to_string(1e6 * q.E_cv) + " J/kg gives pressure " +
                                  std::to_string(p) + " Pa at density " + std::to_string(rho) +
                                  " kg/m^3");
  }
  for (int i = 0; i < 200 && hi - lo > 1e-14 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (state(rho, mid).p < p) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

namespace {

// The rows of tillotson.* in a case and a preset, in the order `shard materials` lists them.
constexpr ParameterRow<TillotsonParameters> kTillotsonEosParameters[] = {
    {"A", "Pa", &TillotsonParameters::A, kPositive, "bulk modulus term"},
    {"B", "Pa", &TillotsonParameters::B, kNonNegative, "nonlinear compression term"},
    {"E0", "J/kg", &TillotsonParameters::E0, kPositive, "reference specific energy"},
    {"E_iv", "J/kg", &TillotsonParameters::E_iv, kNonNegative,
     "specific energy of incipient vaporization"},
    {"E_cv", "J/kg", &TillotsonParameters::E_cv, kPositive,
     "specific energy of complete vaporization, > E_iv"},
    {"a", "1", &TillotsonParameters::a, kNonNegative, "Grueneisen-like coefficient a"},
    {"b", "1", &TillotsonParameters::b, kNonNegative, "Grueneisen-like coefficient b"},
    {"alpha", "1", &TillotsonParameters::alpha, kNonNegative,
     "expansion exponent of the cold term"},
    {"beta", "1", &TillotsonParameters::beta, kNonNegative, "expansion exponent of the A term"},
};

}  // namespace

const EosDescriptor& tillotson_eos_model() {
  static const EosDescriptor model{
      "tillotson",
      "tillotson",
      "Tillotson 1962 (GA-3216); Melosh 1989, Impact Cratering, app. II",
      parameter_table(kTillotsonEosParameters),
      /*temperature_dependent=*/false,
      [](std::span<const double> values,
         double reference_density) -> std::shared_ptr<const EquationOfState> {
        auto parameters = parameters_from(kTillotsonEosParameters, values);
        parameters.reference_density = reference_density;
        return std::make_shared<TillotsonEos>(parameters);
      }};
  return model;
}

std::string_view TillotsonEos::name() const {
  return tillotson_eos_model().name;
}

}  // namespace shard
