#include "shard/materials/jwl_eos.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace shard {

JwlEos::JwlEos(JwlParameters parameters) : parameters_(parameters) {
  const auto& q = parameters_;
  if (!(q.reference_density > 0.0))
    throw std::invalid_argument("JWL EOS: reference_density must be > 0");
  if (!(q.R1 > 0.0)) throw std::invalid_argument("JWL EOS: R1 must be > 0");
  if (!(q.R2 > 0.0)) throw std::invalid_argument("JWL EOS: R2 must be > 0");
  if (!(q.omega > 0.0)) throw std::invalid_argument("JWL EOS: omega must be > 0");
  if (!(q.E0 >= 0.0)) throw std::invalid_argument("JWL EOS: E0 must be >= 0");
  if (!std::isfinite(q.A) || !std::isfinite(q.B))
    throw std::invalid_argument("JWL EOS: A and B must be finite");
}

double JwlEos::pressure_at_zero_energy(double V) const {
  const auto& q = parameters_;
  return q.A * (1.0 - q.omega / (q.R1 * V)) * std::exp(-q.R1 * V) +
         q.B * (1.0 - q.omega / (q.R2 * V)) * std::exp(-q.R2 * V);
}

ThermodynamicState JwlEos::evaluate(double rho, double e) const {
  const auto& q = parameters_;
  const double V = q.reference_density / rho;
  const double p = pressure_at_zero_energy(V) + q.omega * rho * e;
  // d/dV of A_i (1 - omega / (R_i V)) exp(-R_i V), summed over both terms.
  const auto term_dV = [&](double A_i, double R_i) {
    return A_i * std::exp(-R_i * V) * (q.omega / (R_i * V * V) + q.omega / V - R_i);
  };
  const double dp_dV = term_dV(q.A, q.R1) + term_dV(q.B, q.R2);
  const double dp_drho = q.omega * e - V / rho * dp_dV;
  const double dp_de = q.omega * rho;
  const double c2 = dp_drho + p / (rho * rho) * dp_de;
  return {p, std::sqrt(std::max(c2, 0.0))};
}

double JwlEos::specific_energy_for_pressure(double rho, double p) const {
  const auto& q = parameters_;
  return (p - pressure_at_zero_energy(q.reference_density / rho)) / (q.omega * rho);
}

double JwlEos::initial_specific_energy() const {
  return parameters_.E0 / parameters_.reference_density;
}

ChapmanJouguetState JwlEos::chapman_jouguet_state() const {
  const auto& q = parameters_;
  if (!(q.E0 > 0.0))
    throw std::domain_error("JWL EOS: no Chapman-Jouguet state without detonation energy (E0 = 0)");
  const double rho0 = q.reference_density;
  const double e0 = initial_specific_energy();
  // On the Hugoniot e = e0 + p (1 - V) / (2 rho0) with p = p_0(V) + omega rho e, rho = rho0 / V:
  // e (1 - omega (1 - V) / (2 V)) = e0 + p_0(V) (1 - V) / (2 rho0).
  const auto hugoniot_energy = [&](double V) {
    return (e0 + 0.5 * pressure_at_zero_energy(V) * (1.0 - V) / rho0) /
           (1.0 - 0.5 * q.omega * (1.0 - V) / V);
  };
  const auto hugoniot_pressure = [&](double V) {
    return pressure_at_zero_energy(V) + q.omega * rho0 / V * hugoniot_energy(V);
  };
  const auto D2 = [&](double V) { return hugoniot_pressure(V) / (rho0 * (1.0 - V)); };
  constexpr double V_min = 0.3;
  constexpr double V_max = 0.999;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double lo = V_min;
  double hi = V_max;
  double x1 = hi - g * (hi - lo);
  double x2 = lo + g * (hi - lo);
  double f1 = D2(x1);
  double f2 = D2(x2);
  while (hi - lo > 1e-12) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = D2(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = D2(x2);
    }
  }
  const double V = 0.5 * (lo + hi);
  if (V - V_min < 1e-6 || V_max - V < 1e-6)
    throw std::domain_error(
        "JWL EOS: the Chapman-Jouguet point lies outside 0.3 < V < 0.999 (V = " +
        std::to_string(V) + ")");
  ChapmanJouguetState cj;
  cj.relative_volume = V;
  cj.density = rho0 / V;
  cj.specific_energy = hugoniot_energy(V);
  cj.pressure = hugoniot_pressure(V);
  cj.velocity = std::sqrt(D2(V));
  return cj;
}

namespace {

// The rows of jwl.* in a case and a preset, in the order `shard materials` lists them.
constexpr ParameterRow<JwlParameters> kJwlEosParameters[] = {
    {"A", "Pa", &JwlParameters::A, kAnyValue, "coefficient of the first exponential term (finite)"},
    {"B", "Pa", &JwlParameters::B, kAnyValue,
     "coefficient of the second exponential term (finite)"},
    {"R1", "1", &JwlParameters::R1, kPositive, "exponent of the first term"},
    {"R2", "1", &JwlParameters::R2, kPositive, "exponent of the second term"},
    {"omega", "1", &JwlParameters::omega, kPositive, "Grueneisen coefficient of the products"},
    {"E0", "J/m^3", &JwlParameters::E0, kNonNegative, "detonation energy per unit initial volume"},
};

}  // namespace

const EosDescriptor& jwl_eos_model() {
  static const EosDescriptor model{
      "jwl",
      "jwl",
      "Lee, Hornig & Kury 1968 (UCRL-50422); Dobratz & Crawford 1985 (UCRL-52997); LS-DYNA "
      "*EOS_JWL",
      parameter_table(kJwlEosParameters),
      /*temperature_dependent=*/false,
      [](std::span<const double> values,
         double reference_density) -> std::shared_ptr<const EquationOfState> {
        auto parameters = parameters_from(kJwlEosParameters, values);
        parameters.reference_density = reference_density;
        return std::make_shared<JwlEos>(parameters);
      }};
  return model;
}

std::string_view JwlEos::name() const {
  return jwl_eos_model().name;
}

}  // namespace shard
