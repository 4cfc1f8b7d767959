#pragma once
// Which formulation a model runs (docs/solver.md), and the one spelling of each: the case
// file's run.formulation, make_formulation (formulations/formulation.hpp), messages and the docs.

#include "shard/core/name_table.hpp"

namespace shard {

enum class FormulationKind {
  standard,            ///< standard_sph.hpp
  cnsph,               ///< cnsph.hpp: corrected normalised SPH
  total_lagrangian,    ///< total_lagrangian.hpp
  moving_referential,  ///< moving_referential.hpp
  stress_point,        ///< stress_point.hpp: staggered velocity and stress particles
};

inline constexpr NameTable<FormulationKind, 5> kFormulationNames{{{
    {FormulationKind::standard, "standard"},
    {FormulationKind::cnsph, "cnsph"},
    {FormulationKind::total_lagrangian, "total-lagrangian"},
    {FormulationKind::moving_referential, "moving-referential"},
    {FormulationKind::stress_point, "stress-point"},
}}};
static_assert(is_complete(kFormulationNames, 5));

}  // namespace shard
