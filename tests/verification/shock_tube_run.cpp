#include "shock_tube_run.hpp"

#include <stdexcept>

#include "shard/materials/ideal_gas.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard::testing {

namespace {
const BodySpec& body_named(const CaseSpec& spec, const std::string& name) {
  for (const auto& b : spec.bodies)
    if (b.name == name) return b;
  throw std::runtime_error("the shock tube case has no body '" + name + "'");
}
}  // namespace

ExactRiemannSolution exact_solution_of(const CaseSpec& spec) {
  const BodySpec& left = body_named(spec, "left");
  const BodySpec& right = body_named(spec, "right");
  const double gamma = spec.materials.front().model.eos.value("gamma");
  const IdealGas gas({gamma});
  auto pressure = [&](const BodySpec& b) {
    return b.pressure ? *b.pressure : gas.evaluate(b.density, *b.specific_internal_energy).p;
  };
  return ExactRiemannSolution({left.density, left.velocity[0], pressure(left)},
                              {right.density, right.velocity[0], pressure(right)}, gamma,
                              left.shape.max[0]);
}

ShockTubeProfile run_shock_tube(CaseSpec spec, double spacing) {
  if (spacing > 0.0)
    for (auto& b : spec.bodies)
      b.spacing = spacing;
  Simulation<1> simulation(build_model<1>(spec));
  const Diagnostics start = simulation.diagnostics();
  while (!simulation.finished())
    simulation.step();
  const Diagnostics end = simulation.diagnostics();

  ShockTubeProfile profile;
  const auto& p = simulation.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    profile.x.push_back(p.x[i][0]);
    profile.rho.push_back(p.rho[i]);
    profile.u.push_back(p.v[i][0]);
    profile.p.push_back(p.p[i]);
    profile.h.push_back(p.h[i]);
  }
  profile.time = simulation.time();
  profile.steps = simulation.step_index();
  profile.energy_change = (end.total_energy() - start.total_energy()) / start.total_energy();
  profile.momentum_change =
      std::abs(end.momentum[0] - start.momentum[0]) / std::max(end.momentum_scale, 1e-300);
  return profile;
}

double max_h_in(const ShockTubeProfile& profile, double from, double to) {
  double h = 0.0;
  for (std::size_t i = 0; i < profile.x.size(); ++i)
    if (profile.x[i] >= from && profile.x[i] <= to) h = std::max(h, profile.h[i]);
  return h;
}

}  // namespace shard::testing
