#pragma once
// Reordering per-particle and per-bond arrays after the particles are re-sorted for locality
// (Simulation::reorder_for_locality): new particle k is old particle new_to_old[k]. The scratch
// array is the caller's, kept between calls, so a reorder allocates only when an array grows.

#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

#include "shard/core/parallel.hpp"

namespace shard {

/// a[k] <- a[new_to_old[k]] for one value per particle. Entries after the particles' (a is
/// longer than new_to_old: total-lagrangian's reference images) keep their place.
template <class T>
void permute_per_particle(std::vector<T>& a, std::vector<T>& scratch,
                          std::span<const std::size_t> new_to_old) {
  scratch.resize(a.size());
  const std::size_t n = new_to_old.size();
  for (std::size_t k = 0; k < n; ++k)
    scratch[k] = a[new_to_old[k]];
  if (a.size() > n)
    std::copy(a.begin() + static_cast<std::ptrdiff_t>(n), a.end(),
              scratch.begin() + static_cast<std::ptrdiff_t>(n));
  a.swap(scratch);
}

/// For values stored per entry of a CSR list whose rows move with their particle and keep their
/// order within the row (BondList::permute): row k of the result is old row new_to_old[k].
template <class T>
void permute_per_entry(std::vector<T>& a, std::vector<T>& scratch,
                       std::span<const std::size_t> old_offsets,
                       std::span<const std::size_t> new_offsets,
                       std::span<const std::size_t> new_to_old) {
  scratch.resize(a.size());
#pragma omp parallel for schedule(static) if (parallel_worth(new_to_old.size()))
  for (std::size_t k = 0; k < new_to_old.size(); ++k) {
    const std::size_t old = new_to_old[k];
    std::copy(a.begin() + static_cast<std::ptrdiff_t>(old_offsets[old]),
              a.begin() + static_cast<std::ptrdiff_t>(old_offsets[old + 1]),
              scratch.begin() + static_cast<std::ptrdiff_t>(new_offsets[k]));
  }
  a.swap(scratch);
}

}  // namespace shard
