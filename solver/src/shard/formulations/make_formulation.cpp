#include <stdexcept>
#include <string>

#include "shard/formulations/cnsph.hpp"
#include "shard/formulations/formulation.hpp"
#include "shard/formulations/moving_referential.hpp"
#include "shard/formulations/standard_sph.hpp"
#include "shard/formulations/stress_point.hpp"
#include "shard/formulations/total_lagrangian.hpp"

namespace shard {

DensityMethod density_method_from_name(std::string_view name) {
  if (name == "continuity") return DensityMethod::continuity;
  if (name == "summation") return DensityMethod::summation;
  throw std::invalid_argument("unknown density method '" + std::string(name) +
                              "' (known: continuity, summation)");
}

template <int Dim>
std::unique_ptr<Formulation<Dim>> make_formulation(std::string_view name,
                                                   const FormulationSettings& settings) {
  if (name == "standard") return std::make_unique<StandardSph<Dim>>(settings);
  if (name == "cnsph") return std::make_unique<Cnsph<Dim>>(settings);
  if (name == "total-lagrangian") return std::make_unique<TotalLagrangianSph<Dim>>(settings);
  if (name == "moving-referential") return std::make_unique<MovingReferentialSph<Dim>>(settings);
  if (name == "stress-point") return std::make_unique<StressPointSph<Dim>>(settings);
  throw std::invalid_argument(
      "unknown formulation '" + std::string(name) +
      "' (known: standard, cnsph, total-lagrangian, moving-referential, stress-point)");
}

template std::unique_ptr<Formulation<1>> make_formulation(std::string_view,
                                                          const FormulationSettings&);
template std::unique_ptr<Formulation<2>> make_formulation(std::string_view,
                                                          const FormulationSettings&);
template std::unique_ptr<Formulation<3>> make_formulation(std::string_view,
                                                          const FormulationSettings&);

}  // namespace shard
