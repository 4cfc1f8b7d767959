#include <stdexcept>
#include <string>

#include "shard/formulations/cnsph.hpp"
#include "shard/formulations/formulation.hpp"
#include "shard/formulations/moving_referential.hpp"
#include "shard/formulations/standard_sph.hpp"
#include "shard/formulations/stress_point.hpp"
#include "shard/formulations/total_lagrangian.hpp"

namespace shard {

template <int Dim>
std::unique_ptr<Formulation<Dim>> make_formulation(FormulationKind kind,
                                                   const FormulationSettings& settings) {
  switch (kind) {
    case FormulationKind::standard:
      return std::make_unique<StandardSph<Dim>>(settings);
    case FormulationKind::cnsph:
      return std::make_unique<Cnsph<Dim>>(settings);
    case FormulationKind::total_lagrangian:
      return std::make_unique<TotalLagrangianSph<Dim>>(settings);
    case FormulationKind::moving_referential:
      return std::make_unique<MovingReferentialSph<Dim>>(settings);
    case FormulationKind::stress_point:
      return std::make_unique<StressPointSph<Dim>>(settings);
  }
  throw std::invalid_argument("make_formulation: not a FormulationKind (" +
                              std::to_string(static_cast<int>(kind)) + ")");
}

template std::unique_ptr<Formulation<1>> make_formulation(FormulationKind,
                                                          const FormulationSettings&);
template std::unique_ptr<Formulation<2>> make_formulation(FormulationKind,
                                                          const FormulationSettings&);
template std::unique_ptr<Formulation<3>> make_formulation(FormulationKind,
                                                          const FormulationSettings&);

}  // namespace shard
