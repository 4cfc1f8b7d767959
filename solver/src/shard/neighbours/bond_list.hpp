#pragma once
// The reference-configuration bonds of total Lagrangian SPH (docs/architecture.md, "Neighbours,
// pairs and bonds"): for every particle i, the particles j of the same continuum within the kernel
// support of the reference smoothing length, |X_i - X_j| < kappa h0_ij with h0_ij = (h0_i + h0_j) /
// 2, built once from the reference positions X and kept for the whole run. Stored as CSR (offsets +
// neighbour indices, contiguous) with, per bond, the scalar of the reference kernel gradient
// grad0 W_ij = grad_X_i W(X_ij, h0_ij) = g_ij X_ij, g_ij = (dW/dr)(|X_ij|, h0_ij) / |X_ij| and
// X_ij = X_i - X_j: the gradient is g_ij times the bond's reference vector, which its users have
// at hand (they hold X), so one double per bond stands for a Dim-vector (docs/performance.md,
// "Memory"). g_ij X_ij is the very product Kernel::gradient forms, so the gradient is the same to
// the last bit. The list is full (j in i's row iff i in j's row) and |X_ij| and h0_ij are
// symmetric, so g_ji = g_ij and grad0 W_ji = -grad0 W_ij exactly.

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
  std::vector<double> dW0_scale;          ///< g_ij per bond, 1/m^(Dim+2) (0 where X_ij = 0)

  std::size_t particle_count() const { return offsets.empty() ? 0 : offsets.size() - 1; }
  std::size_t bond_entries() const { return neighbours.size(); }
  /// grad0 W_ij of bond entry k, given its X_ij = X_i - X_j (X the positions of build()).
  Vec<Dim> reference_gradient(std::size_t k, const Vec<Dim>& X_ij) const {
    return dW0_scale[k] * X_ij;
  }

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
  /// indices of neighbours without a row (>= particle_count()) stay as they are. `with_bonds`:
  /// the caller's own per-bond arrays (of bond_entries() values each), which move with the
  /// bonds. One array is moved at a time, through a buffer that is freed afterwards, so that a
  /// reorder adds at most one array to the resident memory, and only while it runs.
  void permute(std::span<const std::size_t> new_to_old,
               std::span<std::vector<double>* const> with_bonds = {});

  /// Puts the arrays that decide later results under `prefix` (a checkpoint), and takes them back.
  void save_state(StateArchive& archive, const std::string& prefix) const;
  void restore_state(const StateArchive& archive, const std::string& prefix);
};

extern template struct BondList<1>;
extern template struct BondList<2>;
extern template struct BondList<3>;

}  // namespace shard
