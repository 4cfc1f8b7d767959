#pragma once
// The case builder: turns a validated case (CaseSpec) into a Model<Dim> the solver runs, filling
// each body's shape with particles and setting their initial state. The one way in for the
// command line, the GUI and the tests (DESIGN.md section 1).

#include <stdexcept>

#include "shard/case/case_spec.hpp"
#include "shard/simulation/model.hpp"

namespace shard {

/// Builds the model of a case whose run.dimension equals Dim. Throws std::invalid_argument when
/// the case cannot be built (e.g. its dimension differs from Dim).
template <int Dim>
Model<Dim> build_model(const CaseSpec& spec);

}  // namespace shard
