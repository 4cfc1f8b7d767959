#pragma once
// `moving-referential`: SPH derived in a moving referential coordinate system (Vignjevic,
// Campbell, Jaric & Powell 2009, CMAME 198:2403; the reference presentation, "Alternative Form
// of the SPH Equations", "Comparison", row Moving C. S.). The control volume of particle i moves
// with it, so the referential time derivative of a field f is D~f/Dt = Df/Dt + v_R . grad f with
// the velocity relative to the control volume v_R. With x_ij = x_i - x_j, v_ji = v_j - v_i,
// V_j = m_j / rho_j, grad W_ij = grad_i W(x_ij, h_ij) (= -grad_x' W of the presentation):
//   continuity  drho_i/dt = sum_j m_j v_ij . grad W_ij
//               (or, ContinuityForm::volume_weighted, rho_i sum_j V_j v_ij . grad W_ij: see below)
//   momentum    dv_i/dt   = (1/rho_i) sum_j V_j (sigma_i + sigma_j) grad W_ij
//                         - sum_j V_j v_ji (v_R,ij . grad W_ij)      (the referential term)
//   v_R,ij = v_j - v_i - (dh_i/dt / h_i) (x_j - x_i)
// The presentation writes v_R = v_J - v_I - h_dot: the control volume's own velocity at x_j. For
// a kernel support that grows with h, a point at x_j - x_i from the centre moves at
// (dh_i/dt / h_i)(x_j - x_i) relative to it, which is the term used here (dh/dt from the
// continuity rate, simulation/smoothing_length.hpp; zero with a constant h). It vanishes in a
// homologous expansion v = alpha x with h ~ the spacing, and for a uniform translation.
// The presentation gives no energy equation; this one makes the stress work conservative:
//   energy      de_i/dt = -(1/rho_i) sum_j V_j v_ij . (sigma_i grad W_ij) = sigma_i : L_i / rho_i
//   velocity gradient  L_i = -sum_j V_j v_ij (x) grad W_ij
// so that the stress pair forces m_i m_j (sigma_i + sigma_j) grad W_ij / (rho_i rho_j) are
// antisymmetric (linear momentum is conserved to round-off) and their work is balanced exactly.
// The referential term is not a pair-antisymmetric force (its weights are V_j for i and V_i for
// j) and has no energy counterpart: it changes momentum and energy where the density varies
// (measured in tests/verification/test_shock_tubes.cpp). Artificial viscosity (Monaghan or von
// Neumann-Richtmyer) as in `standard`; pair damage weights the stress force and its work.
// The presentation's mass-weighted continuity is the rate of the smoothed density sum_j m_j W_ij.
// Where particle masses jump (Sod's tube B1 at equal spacing: masses 8 to 1) a light particle
// beside heavy ones takes their rate: the first right-state particle at the contact lost its
// density to 2e-4 of it by t = 0.005, and the run failed. The volume-weighted form, conventional
// SPH's, is the same integral discretised with rho_i taken out, so that it is the relative rate
// rho_i div v; it passes B1 (tests/verification/test_shock_tubes.cpp, docs/solver.md).
// Settings: FormulationSettings::moving_referential_continuity ([moving_referential] continuity).

#include <vector>

#include "shard/formulations/formulation.hpp"

namespace shard {

template <int Dim>
class MovingReferentialSph final : public Formulation<Dim> {
 public:
  explicit MovingReferentialSph(const FormulationSettings& settings)
      : kernel_(settings.kernel),
        viscosity_(settings.viscosity),
        velocity_gradient_(settings.velocity_gradient),
        variable_h_(settings.variable_smoothing_length),
        volume_weighted_(settings.moving_referential_continuity ==
                         ContinuityForm::volume_weighted) {}
  std::string_view name() const override { return "moving-referential"; }
  bool integrates_density() const override { return true; }
  /// The referential term uses the particle's own dh/dt only; the von Neumann-Richtmyer
  /// viscosity's q_j comes from the neighbour's own div v, a sum over its neighbours.
  int supports_read() const override {
    return viscosity_.type == ArtificialViscosityType::von_neumann_richtmyer ? 2 : 1;
  }
  void compute_rates(Particles<Dim>& particles, const PairList& pairs) override;
  /// No state of its own: the stresses and dilations are set again by every compute_rates
  /// before they are read; the control volume's state is the particles' h.
  void save_state(StateArchive& /*archive*/) const override {}
  void restore_state(const StateArchive& /*archive*/) override {}

 private:
  /// drho/dt, then q (von Neumann-Richtmyer) and the control-volume dilation rate dh/dt / h.
  void continuity(Particles<Dim>& p, const PairList& pairs);
  void momentum_energy(Particles<Dim>& p, const PairList& pairs);

  Kernel<Dim> kernel_;
  ArtificialViscosity viscosity_;
  bool velocity_gradient_;
  bool variable_h_;
  bool volume_weighted_;          ///< the continuity's form (ContinuityForm)
  std::vector<Mat<Dim>> sigma_;   ///< Cauchy stress S - (p + q) I, scratch
  std::vector<double> dilation_;  ///< (dh/dt) / h of each particle's control volume, scratch
};

extern template class MovingReferentialSph<1>;
extern template class MovingReferentialSph<2>;
extern template class MovingReferentialSph<3>;

}  // namespace shard
