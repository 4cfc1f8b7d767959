#pragma once
// A formulation: the discrete conservation equations, as an ordered list of pair terms behind one
// interface, selected by name in the case (DESIGN.md section 2).

#include <memory>
#include <string_view>

#include "shard/kernels/kernel.hpp"
#include "shard/neighbours/pair_list.hpp"
#include "shard/particles/particles.hpp"
#include "shard/physics/artificial_viscosity.hpp"

namespace shard {

template <int Dim>
class Formulation {
 public:
  virtual ~Formulation() = default;
  virtual std::string_view name() const = 0;
  /// From the current x, v, m, rho, p, S, c, h: sets drho, a, de (and q where used).
  virtual void compute_rates(Particles<Dim>& particles, const PairList& pairs) = 0;
};

struct FormulationSettings {
  KernelType kernel = KernelType::cubic_spline;
  ArtificialViscosity viscosity;
};

/// The formulation named `name` ("standard"); throws std::invalid_argument for an unknown name.
template <int Dim>
std::unique_ptr<Formulation<Dim>> make_formulation(std::string_view name,
                                                   const FormulationSettings& settings);

}  // namespace shard
