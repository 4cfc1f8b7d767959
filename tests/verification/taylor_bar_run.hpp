#pragma once
// Runs a Taylor bar case of samples/taylor-bar (docs/validation.md, cases D1 and D2) and measures
// it as samples/taylor-bar/measure.sh does: the final length is the highest particle centre plus
// half a spacing, less any gap between the wall and the lowest particle's extent (a bar that
// springs back off the wall is measured from its own bottom), the mushroom radius the largest
// distance of a centre from the axis (z) plus half a spacing; with the energies, the lateral
// momentum and the wall's gaps the tests check.

#include <string>

namespace shard::testing {

struct TaylorBarResult {
  double length = 0.0;                  ///< m
  double radius = 0.0;                  ///< m
  double initial_kinetic_energy = 0.0;  ///< J
  double final_kinetic_energy = 0.0;    ///< J
  double lateral_momentum = 0.0;        ///< |sum m v_xy| at the end, kg m/s
  double lowest_gap = 0.0;              ///< m, the wall's smallest gap to a particle at the end
  double lowest_initial_gap = 0.0;      ///< m, the same at the start
  double energy_change = 0.0;           ///< (E(end) - E(0)) / E(0), total energy
  long steps = 0;
};

/// Runs samples/taylor-bar/`case_file` with `formulation`, with its symmetry planes unless
/// `whole`: then without them, the whole body. Prints the figures.
TaylorBarResult run_taylor_bar(const std::string& case_file, const std::string& formulation,
                               bool whole = false);

}  // namespace shard::testing
