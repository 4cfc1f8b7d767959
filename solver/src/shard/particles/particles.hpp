#pragma once
// Particle state as a structure of arrays: one contiguous array per field (docs/architecture.md,
// "Particles and fields").

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "shard/core/tensor_types.hpp"
#include "shard/particles/burn_fields.hpp"
#include "shard/particles/field_info.hpp"
#include "shard/particles/material_fields.hpp"

namespace shard {

/// All particles of a simulation. Every field has the same length, size().
/// Fields are public arrays (the physics reads them in hot loops); their metadata lives in
/// shard::fields and for_each_field() pairs each array with its declaration.
template <int Dim>
struct Particles {
  // Kinematics.
  std::vector<Vec<Dim>> x;  ///< fields::position
  std::vector<Vec<Dim>> v;  ///< fields::velocity
  std::vector<Vec<Dim>> a;  ///< fields::acceleration
  // Thermodynamic state.
  std::vector<double> m;     ///< fields::mass
  std::vector<double> rho;   ///< fields::density
  std::vector<double> drho;  ///< fields::density_rate
  std::vector<double> e;     ///< fields::specific_internal_energy
  std::vector<double> de;    ///< fields::energy_rate
  std::vector<double> p;     ///< fields::pressure
  std::vector<double> c;     ///< fields::sound_speed
  std::vector<double> q;     ///< fields::artificial_viscous_pressure
  std::vector<Mat<Dim>> S;   ///< fields::deviatoric_stress
  std::vector<Mat<Dim>> dS;  ///< fields::deviatoric_stress_rate
  std::vector<Mat<Dim>> L;   ///< fields::velocity_gradient
  // Material state of solids (particles/material_fields.hpp).
  std::vector<double> eps_p;               ///< fields::equivalent_plastic_strain
  std::vector<double> eps_p_rate;          ///< fields::plastic_strain_rate
  std::vector<double> T;                   ///< fields::temperature
  std::vector<double> sigma_eq;            ///< fields::von_mises_stress
  std::vector<double> D_f;                 ///< fields::failure_damage
  std::vector<double> D_t;                 ///< fields::tensile_damage
  std::vector<std::int32_t> flaws_active;  ///< fields::activated_flaws
  // Programmed burn of explosives (materials/programmed_burn.hpp, particles/burn_fields.hpp).
  std::vector<double> lighting_time;        ///< fields::lighting_time
  std::vector<double> detonation_velocity;  ///< fields::detonation_velocity
  std::vector<double> burn_fraction;        ///< fields::burn_fraction
  // Resolution.
  std::vector<double> h;   ///< fields::smoothing_length
  std::vector<double> dh;  ///< fields::smoothing_length_rate
  // Identity.
  std::vector<std::int32_t> body;          ///< fields::body
  std::vector<std::int32_t> material;      ///< fields::material
  std::vector<std::int32_t> continuum;     ///< fields::continuum
  std::vector<std::int32_t> constraint;    ///< fields::constraint
  std::vector<std::int32_t> stress_point;  ///< fields::stress_point (formulations/stress_point.hpp)
  std::vector<std::int64_t> id;            ///< fields::id

  std::size_t size() const { return x.size(); }

  /// Calls f(info, array) for every field, in a fixed order.
  template <class F>
  void for_each_field(F&& f) {
    for_each_field_impl(*this, f);
  }
  template <class F>
  void for_each_field(F&& f) const {
    for_each_field_impl(*this, f);
  }

  /// Resizes every field to n particles (new entries value-initialised, tensors zero).
  void resize(std::size_t n);

  /// Appends the particles of other (same dimension); ids are kept as they are.
  void append(const Particles& other);

  /// Reorders every field so that new particle k is old particle order[k].
  void permute(std::span<const std::size_t> order);

 private:
  template <class Self, class F>
  static void for_each_field_impl(Self& s, F& f) {
    f(fields::position, s.x);
    f(fields::velocity, s.v);
    f(fields::acceleration, s.a);
    f(fields::mass, s.m);
    f(fields::density, s.rho);
    f(fields::density_rate, s.drho);
    f(fields::specific_internal_energy, s.e);
    f(fields::energy_rate, s.de);
    f(fields::pressure, s.p);
    f(fields::sound_speed, s.c);
    f(fields::artificial_viscous_pressure, s.q);
    f(fields::deviatoric_stress, s.S);
    f(fields::deviatoric_stress_rate, s.dS);
    f(fields::velocity_gradient, s.L);
    f(fields::equivalent_plastic_strain, s.eps_p);
    f(fields::plastic_strain_rate, s.eps_p_rate);
    f(fields::temperature, s.T);
    f(fields::von_mises_stress, s.sigma_eq);
    f(fields::failure_damage, s.D_f);
    f(fields::tensile_damage, s.D_t);
    f(fields::activated_flaws, s.flaws_active);
    f(fields::lighting_time, s.lighting_time);
    f(fields::detonation_velocity, s.detonation_velocity);
    f(fields::burn_fraction, s.burn_fraction);
    f(fields::smoothing_length, s.h);
    f(fields::smoothing_length_rate, s.dh);
    f(fields::body, s.body);
    f(fields::material, s.material);
    f(fields::continuum, s.continuum);
    f(fields::constraint, s.constraint);
    f(fields::stress_point, s.stress_point);
    f(fields::id, s.id);
  }
};

extern template struct Particles<1>;
extern template struct Particles<2>;
extern template struct Particles<3>;

}  // namespace shard
