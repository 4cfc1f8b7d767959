#pragma once
// `cnsph`: corrected normalised SPH (Vignjevic, Campbell & Libersky 2000, CMAME 184:67; the
// reference presentation, "CNSPH Form of Governing Equations"), with the corrected gradient
// G_ij = A_i^-1 grad_i W_ij of physics/kernel_correction.hpp, in the form that conserves linear
// and angular momentum exactly (Bonet & Lok 1999, CMAME 180:97, section 4):
//   continuity  drho_i/dt = rho_i sum_j V_j v_ij . G_ij
//   momentum    m_i dv_i/dt = sum_j V_i V_j (sigma_i G_ij - sigma_j G_ji)
//                         = sum_j V_i V_j (sigma_i A_i^-1 + sigma_j A_j^-1) grad_i W_ij
//   energy      de_i/dt  = -(sigma_i / rho_i) : sum_j V_j v_ij (x) G_ij = sigma_i : L_i / rho_i
//   velocity gradient  L_i = -sum_j V_j v_ij (x) G_ij  (exact for a linear velocity field)
// with V = m / rho. Each pair force is antisymmetric (linear momentum); the stress of i acts
// through sum_j V_j (x_j - x_i) (x) G_ij = I, so its torque vanishes for a symmetric sigma
// (angular momentum); the energy terms balance the pair work exactly. Artificial viscosity
// (Monaghan or von Neumann-Richtmyer) uses the uncorrected gradient: a central pair force that
// conserves both momenta. With `density = "summation"` the density is the Shepard-normalised sum
// rho_i = sum_j m_j W_ij / S_i, exact for a uniform density up to free surfaces.

#include <vector>

#include "shard/formulations/formulation.hpp"
#include "shard/physics/kernel_correction.hpp"

namespace shard {

template <int Dim>
class Cnsph final : public Formulation<Dim> {
 public:
  explicit Cnsph(const FormulationSettings& settings)
      : correction_(settings.kernel),
        viscosity_(settings.viscosity),
        density_(settings.density),
        velocity_gradient_(settings.velocity_gradient) {}
  std::string_view name() const override { return "cnsph"; }
  bool integrates_density() const override { return density_ == DensityMethod::continuity; }
  void update_density(Particles<Dim>& particles, const PairList& pairs) override;
  void compute_rates(Particles<Dim>& particles, const PairList& pairs) override;
  std::span<const double> signal_speed_factors() const override {
    return correction_.amplification();
  }
  const KernelCorrection<Dim>& correction() const { return correction_; }
  /// The kernel correction of the last rates: the next time-step vote reads its amplification.
  void save_state(StateArchive& archive) const override {
    correction_.save_state(archive, "correction/");
  }
  void restore_state(const StateArchive& archive) override {
    correction_.restore_state(archive, "correction/");
  }

 private:
  void continuity_and_bulk_viscosity(Particles<Dim>& p, const PairList& pairs) const;

  KernelCorrection<Dim> correction_;
  ArtificialViscosity viscosity_;
  DensityMethod density_;
  bool velocity_gradient_;
  std::vector<Mat<Dim>> sigma_A_;  ///< sigma_i A_i^-1, scratch reused between steps
};

extern template class Cnsph<1>;
extern template class Cnsph<2>;
extern template class Cnsph<3>;

}  // namespace shard
