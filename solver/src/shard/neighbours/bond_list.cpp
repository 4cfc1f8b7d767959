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
  dW0_scale.resize(offsets[n]);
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
      const double r = (X[i] - X[j]).norm(), h_ij = 0.5 * (h0[i] + h0[j]);
      // The scalar of Kernel::gradient, (dW/dr) / r, computed as it computes it.
      dW0_scale[k] = r > 0.0 ? kernel.derivative(r, h_ij) / r : 0.0;
    }
  }
}

namespace {
/// values, one per bond entry of the rows `offsets`, rearranged into the rows `new_offsets` of
/// the reordered particles (new row k is old row new_to_old[k]), through a buffer of its own.
template <class T>
void permute_rows(std::vector<T>& values, std::span<const std::size_t> offsets,
                  std::span<const std::size_t> new_offsets,
                  std::span<const std::size_t> new_to_old) {
  std::vector<T> moved(values.size());
  const std::size_t n = new_to_old.size();
#pragma omp parallel for schedule(static) if (parallel_worth(n))
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t old = new_to_old[k];
    std::copy(values.begin() + static_cast<std::ptrdiff_t>(offsets[old]),
              values.begin() + static_cast<std::ptrdiff_t>(offsets[old + 1]),
              moved.begin() + static_cast<std::ptrdiff_t>(new_offsets[k]));
  }
  values.swap(moved);
}
}  // namespace

template <int Dim>
void BondList<Dim>::permute(std::span<const std::size_t> new_to_old,
                            std::span<std::vector<double>* const> with_bonds) {
  const std::size_t n = particle_count();
  if (new_to_old.size() != n)
    throw std::invalid_argument("BondList::permute: the order has the wrong length");
  for (const std::vector<double>* values : with_bonds)
    if (values->size() != bond_entries())
      throw std::invalid_argument("BondList::permute: a per-bond array has the wrong length");
  std::vector<std::size_t> old_to_new(n), new_offsets(n + 1);
  for (std::size_t k = 0; k < n; ++k)
    old_to_new[new_to_old[k]] = k;
  new_offsets[0] = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t old = new_to_old[k];
    new_offsets[k + 1] = new_offsets[k] + (offsets[old + 1] - offsets[old]);
  }
  permute_rows(neighbours, offsets, new_offsets, new_to_old);
  const std::size_t entries = neighbours.size();
#pragma omp parallel for schedule(static) if (parallel_worth(entries))
  for (std::size_t k = 0; k < entries; ++k)
    if (neighbours[k] < n) neighbours[k] = static_cast<std::uint32_t>(old_to_new[neighbours[k]]);
  permute_rows(dW0_scale, offsets, new_offsets, new_to_old);
  for (std::vector<double>* values : with_bonds)
    permute_rows(*values, offsets, new_offsets, new_to_old);
  offsets.swap(new_offsets);
}

template <int Dim>
void BondList<Dim>::save_state(StateArchive& archive, const std::string& prefix) const {
  archive.put(prefix + "offsets", offsets);
  archive.put(prefix + "neighbours", neighbours);
  archive.put(prefix + "dW0_scale", dW0_scale);
}

template <int Dim>
void BondList<Dim>::restore_state(const StateArchive& archive, const std::string& prefix) {
  // Checkpoints of builds before the scalar reference gradient stored the vectors grad0 W and
  // W0 per bond; their bonds cannot be taken back bit for bit.
  if (!archive.contains(prefix + "dW0_scale") && archive.contains(prefix + "dW0"))
    throw StateArchiveError(
        "the checkpoint's bonds are in the format of an older Shard (" + prefix +
        "dW0: a reference gradient vector per bond), which this build does not restart: run the "
        "case again from the start");
  archive.get(prefix + "offsets", offsets);
  archive.get(prefix + "neighbours", neighbours);
  archive.get(prefix + "dW0_scale", dW0_scale);
}

template struct BondList<1>;
template struct BondList<2>;
template struct BondList<3>;

}  // namespace shard
