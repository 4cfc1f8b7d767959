#pragma once
// Tillotson equation of state for metals and rock from the solid through the vapour (Tillotson,
// Metallic equations of state for hypervelocity impact, General Atomic GA-3216, 1962; in the
// notation of Melosh, Impact Cratering: A Geologic Process, 1989, appendix II;
// the form of the SPH codes miluphcuda (src/pressure.cu) and Spheral
// (TillotsonEquationOfState.cc)). With eta = rho / rho0, mu = eta - 1, z = rho0 / rho - 1 and
// x = e / (E0 eta^2):
//
//   compressed and cold expanded, rho >= rho0 or e <= E_iv:
//     p_c = (a + b / (x + 1)) rho e + A mu + B mu^2
//   hot expanded, rho < rho0 and e >= E_cv:
//     p_e = a rho e + (b rho e / (x + 1) + A mu exp(-beta z)) exp(-alpha z^2)
//   partly vaporized, rho < rho0 and E_iv < e < E_cv (linear in e between the two):
//     p = ((e - E_iv) p_e + (E_cv - e) p_c) / (E_cv - E_iv)
//
// p is continuous across every boundary: at e = E_iv and e = E_cv by the interpolation, and at
// rho = rho0 (z = 0) p_e = p_c since B mu^2 = 0 there. p(rho0, 0) = 0.
//
// Sound speed: the isentropic derivative c^2 = dp/drho|_e + p / rho^2 dp/de of the branch in use,
// with, for p_c,
//   dp_c/drho|_e = a e + b e (1 + 3x) / (x + 1)^2 + (A + 2 B mu) / rho0,
//   dp_c/de      = a rho + b rho / (x + 1)^2,
// for p_e (E_a = exp(-alpha z^2), E_b = exp(-beta z), dz/drho = -rho0 / rho^2),
//   dp_e/drho|_e = a e + E_a [b e (1 + 3x) / (x + 1)^2 + A E_b (1 / rho0 + beta mu rho0 / rho^2)]
//                  + 2 alpha z rho0 / rho^2 E_a (b rho e / (x + 1) + A mu E_b),
//   dp_e/de      = a rho + b rho E_a / (x + 1)^2,
// and, in the partly vaporized region with w = (e - E_iv) / (E_cv - E_iv),
//   dp/drho|_e = (1 - w) dp_c/drho + w dp_e/drho,
//   dp/de      = (1 - w) dp_c/de + w dp_e/de + (p_e - p_c) / (E_cv - E_iv).
// Where that c^2 is small or negative (deep tension, and the expanded form, whose dp/drho < 0 in
// places, a state with no real sound speed) c^2 is floored, as miluphcuda does
// (src/soundspeed.cu; its default eos.cs_limit):
//   c^2 >= (a + 1) max(p, 0) / rho     (the ideal gas, gamma = a + 1, that p_e tends to as e grows)
//   c^2 >= (0.01 c_b)^2,  c_b^2 = A / rho0   (1 % of the bulk sound speed)
// The floors are a numerical safeguard for the time step and the artificial viscosity, not physics;
// away from them c is the thermodynamic derivative above.
//
// The form admits e >= 0 only (x + 1 = 0 at e = -E0 eta^2): a negative e (round-off in tension) is
// evaluated at e = 0, as miluphcuda and Spheral do. Not included: miluphcuda's rho_limit (zero
// pressure in cold expansion below 0.9 rho0, a fragmentation model) and its ideal-gas switch far
// above E_cv; tension is limited by the damage models.

#include <string_view>

#include "shard/materials/equation_of_state.hpp"
#include "shard/materials/model_descriptor.hpp"

namespace shard {

struct TillotsonParameters {
  double reference_density = 0.0;  ///< rho0, kg/m^3, > 0
  double A = 0.0;                  ///< bulk modulus term, Pa, > 0
  double B = 0.0;                  ///< nonlinear compression term, Pa, >= 0
  double E0 = 0.0;                 ///< reference specific energy, J/kg, > 0
  double E_iv = 0.0;               ///< specific energy of incipient vaporization, J/kg
  double E_cv = 0.0;               ///< specific energy of complete vaporization, J/kg
  double a = 0.0;                  ///< 1, >= 0
  double b = 0.0;                  ///< 1, >= 0
  double alpha = 0.0;              ///< expansion exponent of the cold term, 1, >= 0
  double beta = 0.0;               ///< expansion exponent of the A term, 1, >= 0
};

class TillotsonEos final : public EquationOfState {
 public:
  /// The region of the (rho, e) plane whose form gives p.
  enum class Region { compressed_or_cold, partly_vaporized, hot_expanded };

  /// c >= kSoundSpeedFloor sqrt(A / rho0) (miluphcuda's default eos.cs_limit).
  static constexpr double kSoundSpeedFloor = 0.01;

  /// Throws std::invalid_argument unless rho0 > 0, A > 0, B >= 0, E0 > 0, 0 <= E_iv < E_cv and
  /// a, b, alpha, beta >= 0.
  explicit TillotsonEos(TillotsonParameters parameters);
  /// The registry's name, tillotson_eos_model().name.
  std::string_view name() const override;
  ThermodynamicState evaluate(double rho, double e) const override;
  /// The e >= 0 with p(rho, e) = p, found by bisection on a bracket [0, e_hi] (p grows without
  /// bound in e for a > 0 or b > 0) to 1e-14 relative; throws std::invalid_argument when p < p(rho,
  /// 0) (it would need e < 0) or when no e up to 1e6 E_cv reaches p.
  double specific_energy_for_pressure(double rho, double p) const override;

  /// Which form gives p at (rho, e) (e < 0 counts as 0).
  Region region(double rho, double e) const;
  /// The sound speed from the derivatives alone, c^2 = dp/drho|_e + p / rho^2 dp/de, before the
  /// floors (may be negative).
  double unfloored_sound_speed_squared(double rho, double e) const;
  const TillotsonParameters& parameters() const { return parameters_; }

 private:
  struct Derivatives {
    double p;
    double dp_drho;  // at constant e
    double dp_de;    // at constant rho
  };
  Derivatives compressed(double rho, double e) const;
  Derivatives expanded(double rho, double e) const;
  Derivatives state(double rho, double e) const;
  TillotsonParameters parameters_;
};

/// The tillotson model of the registry (materials/model_registry.hpp): name, parameters, factory.
const EosDescriptor& tillotson_eos_model();

}  // namespace shard
