#pragma once
// A check that the bodies of a model do not overlap: two particles of different bodies closer
// than half the smaller of their sizes (size = volume^(1/Dim)) mean that the shapes intersect,
// which a lattice fill of touching shapes never gives (their particles are at least half a
// spacing from each shared face on each side).

#include <span>
#include <string>
#include <vector>

#include "shard/core/tensor_types.hpp"

namespace shard {

/// Throws std::invalid_argument naming the two bodies and a particle where they overlap.
/// x: positions; size: each particle's size (m); body: each particle's body index into names.
template <int Dim>
void check_bodies_do_not_overlap(std::span<const Vec<Dim>> x, std::span<const double> size,
                                 std::span<const int> body, const std::vector<std::string>& names);

}  // namespace shard
