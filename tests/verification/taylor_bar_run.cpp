#include "taylor_bar_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "shard/case/case_reader.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/simulation/simulation.hpp"
#include "support/sample_path.hpp"

namespace shard::testing {

TaylorBarResult run_taylor_bar(const std::string& case_file, const std::string& formulation,
                               bool whole) {
  CaseSpec spec = read_case_file(sample_path("taylor-bar/" + case_file));
  spec.run.formulation = kFormulationNames.parse(formulation, "formulation");
  if (whole)
    std::erase_if(spec.boundaries,
                  [](const BoundarySpec& b) { return b.type == BoundaryType::symmetry_plane; });
  const double spacing = spec.bodies.at(0).spacing;
  Simulation<3> simulation(build_model<3>(spec));
  TaylorBarResult result;
  result.initial_kinetic_energy = simulation.diagnostics().kinetic_energy;
  const double initial_energy = simulation.diagnostics().total_energy();
  const RigidPlane<3>& wall = simulation.model().boundaries.planes.at(0);
  const auto lowest_gap = [&] {
    double gap = 1e300;
    for (std::size_t i = 0; i < simulation.particles().size(); ++i)
      gap = std::min(gap, plane_gap(wall, simulation.particles(), i, simulation.time()));
    return gap;
  };
  result.lowest_initial_gap = lowest_gap();
  while (!simulation.finished())
    simulation.step();
  const auto& p = simulation.particles();
  double top = 0.0, bottom = 1e300, radius = 0.0;
  Vec<3> momentum = Vec<3>::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) {
    top = std::max(top, p.x[i][2]);
    bottom = std::min(bottom, p.x[i][2]);
    radius = std::max(radius, std::hypot(p.x[i][0], p.x[i][1]));
    momentum += p.m[i] * p.v[i];
  }
  result.lowest_gap = lowest_gap();
  // The highest particle's extent, half a spacing beyond its centre, less the gap between the
  // wall and the lowest particle's extent: a bar that has sprung back off the wall by the end is
  // measured from its own bottom.
  result.length = top + 0.5 * spacing - std::max(0.0, bottom - 0.5 * spacing);
  result.radius = radius + 0.5 * spacing;
  result.energy_change =
      (simulation.diagnostics().total_energy() - initial_energy) / initial_energy;
  result.final_kinetic_energy = simulation.diagnostics().kinetic_energy;
  result.lateral_momentum = std::hypot(momentum[0], momentum[1]);
  result.steps = simulation.step_index();
  std::printf(
      "%s %s, spacing %.2f mm, %zu particles, %ld steps: length %.2f mm, radius %.2f mm, "
      "kinetic energy %.2f J -> %.3f J, total energy change %.4f\n",
      case_file.c_str(), formulation.c_str(), spacing * 1e3, p.size(), simulation.step_index(),
      result.length * 1e3, result.radius * 1e3, result.initial_kinetic_energy,
      result.final_kinetic_energy, result.energy_change);
  return result;
}

}  // namespace shard::testing
