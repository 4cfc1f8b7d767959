#pragma once
// The diagnosis a guard prints when it stops a run (simulation/run_guards.hpp): where and when,
// and everything about the particle it names that helps to find the cause.

#include <cstddef>
#include <string>

#include "shard/neighbours/pair_list.hpp"
#include "shard/simulation/model.hpp"

namespace shard {

/// "particle id I (index K) of body B, material M, at x = (..) m: v = (..) m/s, rho, e, p, c, h,
/// von Mises stress, N neighbours" for particle i of the model; `neighbours` the entries of its
/// row of the last pair list (0 for a particle beyond the rows).
template <int Dim>
std::string describe_particle(const Model<Dim>& model, std::size_t neighbours, std::size_t i);

}  // namespace shard
