#pragma once
// A compressed (CSR) list of interacting pairs: the neighbours of particle i are
// neighbours[offsets[i] .. offsets[i+1]). The list is full (j in i's list iff i in j's list), so a
// gather loop over i needs no atomics (docs/architecture.md, "Performance rules").

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "shard/core/parallel.hpp"
#include "shard/core/state_archive.hpp"

namespace shard {

struct PairList {
  std::vector<std::size_t> offsets;       ///< size n + 1
  std::vector<std::uint32_t> neighbours;  ///< size offsets.back()

  std::size_t particle_count() const { return offsets.empty() ? 0 : offsets.size() - 1; }
  std::size_t pair_entries() const { return neighbours.size(); }
  std::span<const std::uint32_t> of(std::size_t i) const {
    return {neighbours.data() + offsets[i], offsets[i + 1] - offsets[i]};
  }
  /// Puts the list (in its order, which decides the sums' rounding) under `prefix`, and takes it
  /// back.
  void save_state(StateArchive& archive, const std::string& prefix) const {
    archive.put(prefix + "offsets", offsets);
    archive.put(prefix + "neighbours", neighbours);
  }
  void restore_state(const StateArchive& archive, const std::string& prefix) {
    archive.get(prefix + "offsets", offsets);
    archive.get(prefix + "neighbours", neighbours);
  }
};

/// The generic gather loop over pairs: for every particle i (in parallel),
///   acc = init(i); for each neighbour j: pair(i, j, acc); finish(i, acc).
/// A pair functor that takes (i, j, k, acc) also gets the entry k of the pair in the list (to read
/// per-pair data aligned with it, such as the damage weights of damage/pair_damage.hpp).
/// Physics terms are the pair functor; the loop owns threading (docs/architecture.md, "Pair terms
/// and the pair loop").
template <class Init, class Pair, class Finish>
void for_each_particle_pairs(const PairList& pairs, Init&& init, Pair&& pair, Finish&& finish) {
  const std::size_t n = pairs.particle_count();
  const std::size_t* offsets = pairs.offsets.data();
  const std::uint32_t* neighbours = pairs.neighbours.data();
#pragma omp parallel for schedule(dynamic, 256) if (parallel_worth_pairs(pairs.pair_entries()))
  for (std::size_t i = 0; i < n; ++i) {
    auto acc = init(i);
    for (std::size_t k = offsets[i]; k < offsets[i + 1]; ++k) {
      if constexpr (std::is_invocable_v<Pair&, std::size_t, std::size_t, std::size_t,
                                        decltype(acc)&>)
        pair(i, std::size_t{neighbours[k]}, k, acc);
      else
        pair(i, std::size_t{neighbours[k]}, acc);
    }
    finish(i, acc);
  }
}

}  // namespace shard
