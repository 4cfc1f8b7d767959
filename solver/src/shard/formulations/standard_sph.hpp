#pragma once
// `standard`: conventional SPH (Libersky et al. 1993), continuity, momentum and energy as in
// physics/standard_sph_terms.hpp, with Monaghan or von Neumann-Richtmyer artificial viscosity.
// The density is integrated from the continuity equation or, for gas dynamics, summed:
//   rho_i = m_i W(0, h_i) + sum_j m_j W(r_ij, h_ij)   (Monaghan 1992, eq. 2.7),
// which conserves mass exactly and does not drift from the particle spacing. Monaghan's
// artificial stress (physics/artificial_stress.hpp) is an option against the tensile instability.
// Integrated continuity density carries the first-moment error of the kernel sum (1D lattice, h
// = 1.3 dx: 2 %, tests/solver/kernels) into div v, and through a strong rarefaction that
// accumulates (Sod left star state 4 % low), so the shock-tube samples use summation. Linear
// momentum is conserved to round-off: every pair force is antisymmetric (h_ij symmetric).

#include <vector>

#include "shard/formulations/formulation.hpp"

namespace shard {

template <int Dim>
class StandardSph final : public Formulation<Dim> {
 public:
  explicit StandardSph(const FormulationSettings& settings)
      : kernel_(settings.kernel),
        viscosity_(settings.viscosity),
        density_(settings.density),
        velocity_gradient_(settings.velocity_gradient),
        artificial_stress_(settings.artificial_stress) {}
  std::string_view name() const override { return "standard"; }
  bool integrates_density() const override { return density_ == DensityMethod::continuity; }
  /// Summation density and the von Neumann-Richtmyer viscosity (q_j from the neighbour's own
  /// div v) read what the neighbours summed over theirs.
  int supports_read() const override {
    const bool bulk = viscosity_.type == ArtificialViscosityType::von_neumann_richtmyer;
    return integrates_density() && !bulk ? 1 : 2;
  }
  void update_density(Particles<Dim>& particles, const PairList& pairs) override;
  void compute_rates(Particles<Dim>& particles, const PairList& pairs) override;
  /// No state of its own: R_i, sigma_i / rho_i^2 and (p_i + q_i) / rho_i^2 are set again by
  /// every compute_rates before they are read.
  void save_state(StateArchive& /*archive*/) const override {}
  void restore_state(const StateArchive& /*archive*/) override {}

 private:
  void continuity(Particles<Dim>& p, const PairList& pairs) const;
  void bulk_viscosity(Particles<Dim>& p) const;
  /// Momentum, energy and continuity in one pass, and the velocity gradient
  /// L_i = -(1/rho_i) sum_j m_j v_ij (x) grad W_ij (so that de_i/dt = sigma_i : L_i / rho_i). For a
  /// fluid (all S = 0 and no L asked for) the stress is -p I and the pass works on the scalar
  /// p / rho^2: the same equations with a ninth of the memory traffic.
  template <bool kDeviatoric>
  void momentum_energy_continuity(Particles<Dim>& p, const PairList& pairs);

  Kernel<Dim> kernel_;
  ArtificialViscosity viscosity_;
  DensityMethod density_;
  bool velocity_gradient_;
  ArtificialStress artificial_stress_;
  std::vector<Mat<Dim>> R_;  ///< artificial stress R_i, scratch (physics/artificial_stress.hpp)
  std::vector<Mat<Dim>> sigma_rho2_;  ///< sigma_i / rho_i^2, scratch reused between steps
  std::vector<double> p_rho2_;        ///< (p_i + q_i) / rho_i^2, scratch
};

extern template class StandardSph<1>;
extern template class StandardSph<2>;
extern template class StandardSph<3>;

}  // namespace shard
