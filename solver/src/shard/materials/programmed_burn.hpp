#pragma once
// Programmed (lighting-time) burn of a high explosive whose products follow the JWL EOS: the
// detonation front is not computed but prescribed, and the products' pressure is switched on
// behind it, as the lighting-time burn of HEMP and its successors (Wilkins, Computer Simulation of
// Dynamic Phenomena, Springer 1999; Mader, Numerical Modeling of Explosives and Propellants, CRC
// 2008) and LS-DYNA's material 8 (Hallquist, LS-DYNA Theory Manual, 2006, "Explosive burn",
// *MAT_HIGH_EXPLOSIVE_BURN with its default BETA = 0: the programmed burn F1 and the beta burn F2
// together; BurnSettings::compression = false is its BETA = 2, F1 alone).
//
// Each particle of an explosive a detonation lights gets, from its initial position x0, the time
// the front reaches it,
//
//   t_l = min over the detonation points k of ( t_k + |x0 - x_k| / D_k ),
//
// (a straight front from each point, the earliest one wins: no shadowing around inert obstacles)
// and D, the velocity of that point's front: the point's own velocity where the case gives one,
// else the Chapman-Jouguet velocity of the particle's JWL parameters
// (JwlEos::chapman_jouguet_state()). Its burn fraction is LS-DYNA's F = max(F1, F2), made
// monotone,
//
//   F1 = clamp((t - t_l) D / (w h), 0, 1)              the programmed (lighting-time) burn,
//   F2 = clamp((1 - V) / (1 - V_CJ), 0, 1)            the compression ("beta") burn,
//   F(t) = max over t' <= t of max(F1, F2),
//
// with V = rho0 / rho and V_CJ the CJ state's relative volume, and its pressure is F p_JWL(rho, e)
// (material.cpp). F2 is on by default (BurnSettings::compression) because SPH needs it: the kernel
// reaches 2 h ahead of the front, so the burnt particles push the unburnt, pressureless ones before
// the front lights them; with F1 alone they pile up, light at a higher density and push harder,
// and the front overdrives itself (measured in 1D, Comp B at 0.1 mm spacing: a peak pressure of
// 25 GPa after 4 mm of run, 92 GPa after 25 mm, densities up to 3.9 rho0, then the bar blew
// apart). With F2 a compressed particle resists in proportion to its compression, and the front
// settles at the CJ state (its peak 6 % above p_CJ at every spacing: tests/verification/
// test_planar_detonation.cpp). Where a JWL has no CJ state (E0 = 0) F2 is 0.
//
// The chemical energy is the products' internal energy from the start (e = E0 / rho0, as LS-DYNA's
// E0), so the burn adds no energy: it only lets the products do work where the front has passed.
// The sound speed is the products' c(rho, e) even before the front arrives (F = 0), so that the
// time step is already the one the detonation needs and does not drop when a particle lights.
//
// The burn width w (in smoothing lengths h) spreads the ramp of F1 from 0 to 1 over a distance w h
// behind the lighting front. LS-DYNA's programmed burn F1 = 2 (t - t_l) D A_emax / (3 V_e) ramps
// an element (largest face A_emax, volume V_e) over 1.5 element widths; w = 1.5 is that, and at
// the default smoothing-length factor 1.3 it spans two particle spacings, within the cubic
// spline's support 2 h over which the SPH pressure gradient smears the front anyway. Measured: the
// results hardly depend on w (the planar detonation's peak within 0.4 % for w = 0.25 to 3, the
// F5 wall velocity within 0.1 % for w = 0.5 to 3), while switching the pressure on more abruptly
// costs energy conservation (F5 at R_i / 40: energy error 2.3e-3 at w = 0.5, 1.4e-3 at 1.5,
// 0.8e-3 at 3); a wider ramp would lag the pressure further behind the prescribed front.
//
// Particles that no detonation lights (inert materials, and explosives without a detonation
// point, which are then the products from t = 0 as before) have D = 0, t_l = 0 and F = 1; their
// pressure is the EOS's.

#include <optional>
#include <span>
#include <vector>

#include "shard/core/tensor_types.hpp"
#include "shard/materials/material.hpp"
#include "shard/particles/particles.hpp"
#include "shard/physics/physics_package.hpp"

namespace shard {

struct BurnSettings {
  /// w of F1: the ramp from 0 to 1 spans w h behind the front (see above).
  double width = 1.5;
  /// Whether F2, the compression burn, acts besides F1 (see above).
  bool compression = true;
};

/// A detonation point (in 2D plane strain a line along z, in 1D a plane).
template <int Dim>
struct Detonation {
  Vec<Dim> point = Vec<Dim>::Zero();  ///< x_det, m
  double time = 0.0;                  ///< t_det, s
  /// D, m/s, > 0; absent: the Chapman-Jouguet velocity of each lit particle's JWL.
  std::optional<double> velocity;
  /// The bodies it lights (Particles::body); empty: every body whose particles are of a JWL
  /// material.
  std::vector<int> bodies;
};

/// t_det + |x0 - x_det| / D: when the front from x_det reaches x0.
template <int Dim>
double lighting_time(const Vec<Dim>& x0, const Vec<Dim>& x_det, double t_det, double D) {
  return t_det + (x0 - x_det).norm() / D;
}

/// F1 = clamp((t - t_l) D / (w h), 0, 1): the burn fraction the lighting front gives at time t.
inline double burn_ramp(double t, double t_l, double D, double w, double h) {
  const double F = (t - t_l) * D / (w * h);
  return F < 0.0 ? 0.0 : (F > 1.0 ? 1.0 : F);
}

/// F2 = clamp((1 - V) / (1 - V_CJ), 0, 1): the burn fraction compression to V = rho0 / rho gives.
inline double compression_burn(double V, double V_cj) {
  const double F = (1.0 - V) / (1.0 - V_cj);
  return F < 0.0 ? 0.0 : (F > 1.0 ? 1.0 : F);
}

/// The programmed burn of a simulation: lights the explosives once, then updates the burn
/// fraction before each evaluation of the EOS.
template <int Dim>
class ProgrammedBurn final : public PhysicsPackage<Dim> {
 public:
  /// Nothing burns.
  ProgrammedBurn() = default;

  /// Lights the explosives: sets lighting_time, detonation_velocity and burn_fraction of every
  /// particle from its current position (the initial one, x0) as the earliest of the detonations
  /// that light its body; particles no detonation lights get t_l = 0, D = 0, F = 1. Throws
  /// std::invalid_argument when a detonation names a body without particles or one whose
  /// particles are not of a JWL material, gives a velocity that is not > 0, or a point or time
  /// that is not finite, when no velocity is given and the JWL has no Chapman-Jouguet state
  /// (E0 = 0), or when settings.width is not > 0.
  ProgrammedBurn(std::span<const Detonation<Dim>> detonations,
                 const std::vector<Material>& materials, Particles<Dim>& particles,
                 BurnSettings settings = {});

  /// F_i = max(F_i, F1_i at t, F2_i) for every lit particle (D_i > 0), in parallel and without
  /// allocating; the others are left alone.
  void update(Particles<Dim>& particles, double t) const;
  /// update() at the step's new time, before the EOS.
  void set_time(Particles<Dim>& particles, double t) override { update(particles, t); }
  /// No state of its own: the lighting times, detonation velocities and burn fractions are
  /// particle fields, the rest follows from the model.
  void save_state(StateArchive& /*archive*/) const override {}
  void restore_state(const StateArchive& /*archive*/) override {}

  /// Whether a detonation lights some particle (otherwise update() does nothing).
  bool active() const { return any_lit_; }

  const BurnSettings& settings() const { return settings_; }

 private:
  BurnSettings settings_;
  bool any_lit_ = false;
  std::vector<double> rho0_;  ///< per material: the JWL's rho0 (kg/m^3); 0 for other EOS
  std::vector<double> V_cj_;  ///< per material: V_CJ; 0 where F2 does not act
};

extern template class ProgrammedBurn<1>;
extern template class ProgrammedBurn<2>;
extern template class ProgrammedBurn<3>;

}  // namespace shard
