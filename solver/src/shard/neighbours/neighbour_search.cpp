#include "shard/neighbours/neighbour_search.hpp"

#include <omp.h>
#include <algorithm>
#include <numeric>

namespace shard {

namespace {

/// Whether (i, j) interact: same continuum and r_ij < kappa h_ij + skin.
template <int Dim>
bool within_reach(const Particles<Dim>& p, std::size_t i, std::size_t j, double kappa,
                  double skin) {
  if (i == j || p.continuum[i] != p.continuum[j]) return false;
  const double reach = kappa * 0.5 * (p.h[i] + p.h[j]) + skin;
  return (p.x[i] - p.x[j]).squaredNorm() < reach * reach;
}

}  // namespace

template <int Dim>
bool NeighbourSearch<Dim>::skin_exceeded(const Particles<Dim>& p) const {
  const std::size_t n = p.size();
  if (n != x_at_build_.size()) return true;
  double max_displacement2 = 0.0, max_growth = 0.0;
#pragma omp parallel for reduction(max : max_displacement2, max_growth) schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    max_displacement2 = std::max(max_displacement2, (p.x[i] - x_at_build_[i]).squaredNorm());
    max_growth = std::max(max_growth, p.h[i] - h_at_build_[i]);
  }
  return 2.0 * std::sqrt(max_displacement2) + settings_.kappa * max_growth > skin_;
}

template <int Dim>
bool NeighbourSearch<Dim>::update(const Particles<Dim>& particles) {
  if (rebuilds_ > 0 && !skin_exceeded(particles)) return false;
  rebuild(particles);
  return true;
}

template <int Dim>
void NeighbourSearch<Dim>::rebuild(const Particles<Dim>& p) {
  const std::size_t n = p.size();
  const double kappa = settings_.kappa;
  double h_min = std::numeric_limits<double>::max(), h_max = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    h_min = std::min(h_min, p.h[i]);
    h_max = std::max(h_max, p.h[i]);
  }
  if (n == 0) h_min = h_max = 1.0;
  skin_ = settings_.skin_fraction * kappa * h_min;
  cells_.build(p.x, kappa * h_max + skin_, settings_.cells_per_reach);

  // One pass over the cells: each thread takes one contiguous block of particles (static
  // schedule), appends their neighbours to its own list and records the counts; the lists are
  // then copied into place after a prefix sum of the counts.
  const int threads = omp_get_max_threads();
  thread_lists_.resize(threads);
  thread_first_.assign(threads, n);
  pairs_.offsets.assign(n + 1, 0);
#pragma omp parallel
  {
    // The list and the first index live on this thread's stack while it fills them: vector
    // headers side by side in thread_lists_ would share a cache line (false sharing).
    const int t = omp_get_thread_num();
    std::vector<std::uint32_t> list = std::move(thread_lists_[t]);
    list.clear();
    std::size_t first = n;
#pragma omp for schedule(static) nowait
    for (std::size_t i = 0; i < n; ++i) {
      if (first == n) first = i;
      const std::size_t before = list.size();
      cells_.for_each_nearby(cells_.cell_of(p.x[i]), [&](std::size_t j) {
        if (within_reach(p, i, j, kappa, skin_)) list.push_back(static_cast<std::uint32_t>(j));
      });
      pairs_.offsets[i + 1] = list.size() - before;
    }
    thread_first_[t] = first;
    thread_lists_[t] = std::move(list);
  }
  std::partial_sum(pairs_.offsets.begin(), pairs_.offsets.end(), pairs_.offsets.begin());
  pairs_.neighbours.resize(pairs_.offsets[n]);
#pragma omp parallel for schedule(static, 1)
  for (int t = 0; t < threads; ++t) {
    if (thread_first_[t] == n) continue;
    std::copy(
        thread_lists_[t].begin(), thread_lists_[t].end(),
        pairs_.neighbours.begin() + static_cast<std::ptrdiff_t>(pairs_.offsets[thread_first_[t]]));
  }
  x_at_build_.assign(p.x.begin(), p.x.end());
  h_at_build_.assign(p.h.begin(), p.h.end());
  ++rebuilds_;
}

template <int Dim>
PairList brute_force_pairs(const Particles<Dim>& p, double kappa, double skin) {
  const std::size_t n = p.size();
  PairList pairs;
  pairs.offsets.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (within_reach(p, i, j, kappa, skin))
        pairs.neighbours.push_back(static_cast<std::uint32_t>(j));
    }
    pairs.offsets[i + 1] = pairs.neighbours.size();
  }
  return pairs;
}

template class NeighbourSearch<1>;
template class NeighbourSearch<2>;
template class NeighbourSearch<3>;
template PairList brute_force_pairs(const Particles<1>&, double, double);
template PairList brute_force_pairs(const Particles<2>&, double, double);
template PairList brute_force_pairs(const Particles<3>&, double, double);

}  // namespace shard
