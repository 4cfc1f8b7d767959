#pragma once
// Runs a 1D shock-tube case and returns the particle profile on which section B of
// docs/validation.md is measured, with the exact Riemann solution of the case's initial states.

#include <filesystem>
#include <string>
#include <vector>

#include "shard/case/case_spec.hpp"
#include "support/exact_riemann.hpp"
#include "support/sample_path.hpp"

namespace shard::testing {

struct ShockTubeProfile {
  std::vector<double> x, rho, u, p, h;
  double time = 0.0;
  long steps = 0;
  double energy_change = 0.0;    ///< relative change of the total energy over the run
  double momentum_change = 0.0;  ///< change of total momentum relative to sum m |v|
};

/// The exact solution for a two-body tube: bodies "left" and "right", diaphragm where they meet.
ExactRiemannSolution exact_solution_of(const CaseSpec& spec);

/// Runs the tube with every body's spacing replaced by `spacing` (0: as in the case).
ShockTubeProfile run_shock_tube(CaseSpec spec, double spacing);

/// Largest smoothing length among the particles with x in [from, to].
double max_h_in(const ShockTubeProfile& profile, double from, double to);

}  // namespace shard::testing
