#pragma once
// The reference-configuration bonds of total Lagrangian SPH (docs/architecture.md, "Neighbours,
// pairs and bonds"): for every particle i, the particles j of the same continuum within the kernel
// support of the reference smoothing length, |X_i - X_j| < kappa h0_ij with h0_ij = (h0_i + h0_j) /
// 2, built once from the reference positions X and kept for the whole run. Stored as CSR (offsets +
// neighbour indices, contiguous) with, per bond, the reference kernel value W0_ij = W(|X_ij|,
// h0_ij) and gradient grad0 W_ij = grad_X_i W(X_ij, h0_ij), X_ij = X_i - X_j. The list is full (j
// in i's row iff i in j's row) and h0_ij symmetric, so grad0 W_ji = -grad0 W_ij exactly.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "shard/core/state_archive.hpp"
#include "shard/core/tensor_types.hpp"
#include "shard/kernels/kernel.hpp"

namespace shard {

template <int Dim>
struct BondList {
  static constexpr std::size_t kAllRows = static_cast<std::size_t>(-1);
  std::vector<std::size_t> offsets;       ///< size n + 1
  std::vector<std::uint32_t> neighbours;  ///< size offsets.back()
  std::vector<Vec<Dim>> dW0;              ///< grad0 W_ij per bond, 1/m^(Dim+1)
  std::vector<double> W0;                 ///< W0_ij per bond, 1/m^Dim

  std::size_t particle_count() const { return offsets.empty() ? 0 : offsets.size() - 1; }
  std::size_t bond_entries() const { return neighbours.size(); }

  /// Bonds of reference positions X with smoothing lengths h0 (both of size n), within one
  /// continuum, |X_ij| < kernel.support() h0_ij. Built with a cell list (O(n)), in parallel;
  /// the neighbours of each row are in ascending index order. With `rows` < n only the first
  /// `rows` points get rows: the points after them (the mirror images of a symmetry plane) are
  /// neighbours only, and the list is full among the first `rows` alone.
  void build(std::span<const Vec<Dim>> X, std::span<const double> h0,
             std::span<const std::int32_t> continuum, const Kernel<Dim>& kernel,
             std::size_t rows = kAllRows);

  /// After the particles were reordered so that new particle k is old particle new_to_old[k]:
  /// rows move with their particle and neighbour indices are renumbered; the order of the bonds
  /// within a row is kept, so sums over a row are bit for bit those before the reorder. The
  /// indices of neighbours without a row (>= particle_count()) stay as they are. Reuses the
  /// scratch buffers of earlier calls.
  void permute(std::span<const std::size_t> new_to_old);

  /// Puts the arrays that decide later results under `prefix` (a checkpoint), and takes them back.
  void save_state(StateArchive& archive, const std::string& prefix) const;
  void restore_state(const StateArchive& archive, const std::string& prefix);

 private:
  std::vector<std::size_t> old_to_new_, offsets_scratch_;
  std::vector<std::uint32_t> neighbours_scratch_;
  std::vector<Vec<Dim>> dW0_scratch_;
  std::vector<double> W0_scratch_;
};

extern template struct BondList<1>;
extern template struct BondList<2>;
extern template struct BondList<3>;

}  // namespace shard
