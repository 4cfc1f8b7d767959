#pragma once
// `standard`: conventional SPH (Libersky et al. 1993), continuity, momentum and energy as in
// physics/standard_sph_terms.hpp, with Monaghan or von Neumann-Richtmyer artificial viscosity.
// Linear momentum is conserved to round-off: every pair force is antisymmetric (h_ij symmetric).

#include <vector>

#include "shard/formulations/formulation.hpp"

namespace shard {

template <int Dim>
class StandardSph final : public Formulation<Dim> {
 public:
  explicit StandardSph(const FormulationSettings& settings)
      : kernel_(settings.kernel), viscosity_(settings.viscosity) {}
  std::string_view name() const override { return "standard"; }
  void compute_rates(Particles<Dim>& particles, const PairList& pairs) override;

 private:
  void continuity(Particles<Dim>& p, const PairList& pairs) const;
  void bulk_viscosity(Particles<Dim>& p) const;
  void momentum_and_energy(Particles<Dim>& p, const PairList& pairs);

  Kernel<Dim> kernel_;
  ArtificialViscosity viscosity_;
  std::vector<Mat<Dim>> sigma_rho2_;  ///< sigma_i / rho_i^2, scratch reused between steps
};

extern template class StandardSph<1>;
extern template class StandardSph<2>;
extern template class StandardSph<3>;

}  // namespace shard
