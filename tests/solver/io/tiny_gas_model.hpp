#pragma once
// A tiny ideal-gas model for result-file tests and the ParaView sample writer: a real Simulation
// that runs in a few dozen steps.

#include <cmath>
#include <cstdint>
#include <memory>

#include "shard/materials/ideal_gas.hpp"
#include "shard/simulation/model.hpp"

namespace shard::testing {

/// A block of ideal gas (gamma 1.4, rho 1, e 1) of k^Dim particles at spacing 0.1, at rest,
/// expanding into vacuum: a real Simulation in a few dozen steps.
template <int Dim>
Model<Dim> tiny_gas_model(int k, double end_time) {
  Model<Dim> model;
  model.title = "tiny gas block";
  const double dx = 0.1;
  const std::size_t side = static_cast<std::size_t>(k);
  std::size_t n = 1;
  for (int d = 0; d < Dim; ++d)
    n *= side;
  model.particles.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t rest = i;
    for (int d = 0; d < Dim; ++d) {
      model.particles.x[i][d] = (static_cast<double>(rest % side) + 0.5) * dx;
      rest /= side;
    }
    model.particles.rho[i] = 1.0;
    model.particles.m[i] = std::pow(dx, Dim);
    model.particles.e[i] = 1.0;
    model.particles.id[i] = static_cast<std::int64_t>(i);
  }
  model.materials.push_back({"gas", std::make_shared<IdealGas>(IdealGasParameters{1.4})});
  model.body_names = {"block"};
  model.end_time = end_time;
  return model;
}

}  // namespace shard::testing
