#include "shard/neighbours/neighbour_search.hpp"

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
  cells_.build(p.x, kappa * h_max + skin_);

  // Two passes over the cells: count, prefix-sum, fill. Each particle's list is independent.
  pairs_.offsets.assign(n + 1, 0);
#pragma omp parallel for schedule(dynamic, 512)
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t count = 0;
    cells_.for_each_nearby(cells_.cell_of(p.x[i]), [&](std::size_t j) {
      if (within_reach(p, i, j, kappa, skin_)) ++count;
    });
    pairs_.offsets[i + 1] = count;
  }
  std::partial_sum(pairs_.offsets.begin(), pairs_.offsets.end(), pairs_.offsets.begin());
  pairs_.neighbours.resize(pairs_.offsets[n]);
#pragma omp parallel for schedule(dynamic, 512)
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t k = pairs_.offsets[i];
    cells_.for_each_nearby(cells_.cell_of(p.x[i]), [&](std::size_t j) {
      if (within_reach(p, i, j, kappa, skin_))
        pairs_.neighbours[k++] = static_cast<std::uint32_t>(j);
    });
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
