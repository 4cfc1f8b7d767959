#include "shard/neighbours/bond_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "shard/core/parallel.hpp"
#include "shard/neighbours/cell_list.hpp"

namespace shard {

template <int Dim>
void BondList<Dim>::build(std::span<const Vec<Dim>> X, std::span<const double> h0,
                          std::span<const std::int32_t> continuum, const Kernel<Dim>& kernel,
                          std::size_t rows) {
  const std::size_t points = X.size();
  if (h0.size() != points || continuum.size() != points)
    throw std::invalid_argument("BondList::build: X, h0 and continuum differ in length");
  const std::size_t n = std::min(rows, points);
  const double kappa = Kernel<Dim>::support();
  const double h_max = points == 0 ? 0.0 : *std::max_element(h0.begin(), h0.end());
  CellList<Dim> cells;
  cells.build(X, kappa * h_max, 2);

  // Two passes over the same candidates: count, then fill after the prefix sum.
  auto for_each_bond = [&](std::size_t i, auto&& f) {
    cells.for_each_nearby(cells.cell_of(X[i]), [&](std::size_t j) {
      if (j == i || continuum[j] != continuum[i]) return;
      const double r = (X[i] - X[j]).norm();
      if (r < kappa * 0.5 * (h0[i] + h0[j])) f(j, r);
    });
  };
  offsets.assign(n + 1, 0);
#pragma omp parallel for schedule( \
    dynamic, 256) if (parallel_worth_pairs(n * kBondsPerParticleEstimate <Dim>))
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t count = 0;
    for_each_bond(i, [&](std::size_t, double) { ++count; });
    offsets[i + 1] = count;
  }
  for (std::size_t i = 0; i < n; ++i)
    offsets[i + 1] += offsets[i];
  neighbours.resize(offsets[n]);
  dW0.resize(offsets[n]);
  W0.resize(offsets[n]);
#pragma omp parallel for schedule( \
    dynamic, 256) if (parallel_worth_pairs(n * kBondsPerParticleEstimate <Dim>))
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t k = offsets[i];
    for_each_bond(i,
                  [&](std::size_t j, double) { neighbours[k++] = static_cast<std::uint32_t>(j); });
    std::sort(neighbours.begin() + static_cast<std::ptrdiff_t>(offsets[i]),
              neighbours.begin() + static_cast<std::ptrdiff_t>(offsets[i + 1]));
    for (k = offsets[i]; k < offsets[i + 1]; ++k) {
      const std::size_t j = neighbours[k];
      const Vec<Dim> X_ij = X[i] - X[j];
      const double r = X_ij.norm(), h_ij = 0.5 * (h0[i] + h0[j]);
      W0[k] = kernel.value(r, h_ij);
      dW0[k] = kernel.gradient(X_ij, r, h_ij);
    }
  }
}

template <int Dim>
void BondList<Dim>::permute(std::span<const std::size_t> new_to_old) {
  const std::size_t n = particle_count();
  if (new_to_old.size() != n)
    throw std::invalid_argument("BondList::permute: the order has the wrong length");
  old_to_new_.resize(n);
  for (std::size_t k = 0; k < n; ++k)
    old_to_new_[new_to_old[k]] = k;
  offsets_scratch_.resize(n + 1);
  offsets_scratch_[0] = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t old = new_to_old[k];
    offsets_scratch_[k + 1] = offsets_scratch_[k] + (offsets[old + 1] - offsets[old]);
  }
  neighbours_scratch_.resize(neighbours.size());
  dW0_scratch_.resize(dW0.size());
  W0_scratch_.resize(W0.size());
#pragma omp parallel for schedule(static) if (parallel_worth(n))
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t old = new_to_old[k];
    std::size_t to = offsets_scratch_[k];
    for (std::size_t from = offsets[old]; from < offsets[old + 1]; ++from, ++to) {
      const std::size_t j = neighbours[from];
      neighbours_scratch_[to] = static_cast<std::uint32_t>(j < n ? old_to_new_[j] : j);
      dW0_scratch_[to] = dW0[from];
      W0_scratch_[to] = W0[from];
    }
  }
  offsets.swap(offsets_scratch_);
  neighbours.swap(neighbours_scratch_);
  dW0.swap(dW0_scratch_);
  W0.swap(W0_scratch_);
}

template <int Dim>
void BondList<Dim>::save_state(StateArchive& archive, const std::string& prefix) const {
  archive.put(prefix + "offsets", offsets);
  archive.put(prefix + "neighbours", neighbours);
  archive.put(prefix + "dW0", dW0);
  archive.put(prefix + "W0", W0);
}

template <int Dim>
void BondList<Dim>::restore_state(const StateArchive& archive, const std::string& prefix) {
  archive.get(prefix + "offsets", offsets);
  archive.get(prefix + "neighbours", neighbours);
  archive.get(prefix + "dW0", dW0);
  archive.get(prefix + "W0", W0);
}

template struct BondList<1>;
template struct BondList<2>;
template struct BondList<3>;

}  // namespace shard
