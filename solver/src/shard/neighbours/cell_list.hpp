#pragma once
// A cell-linked list: particles binned into a uniform grid of cubic cells whose edge is at least
// reach / k for the largest interaction radius `reach`, so every partner of a particle lies in
// the (2k + 1)^Dim surrounding cells (Hockney & Eastwood, Computer Simulation Using Particles,
// 1988, section 8-4). k = 2 visits 42 % less volume than k = 1 in 3D ((5/2)^3 vs 3^3 reach^3).

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "shard/core/state_archive.hpp"
#include "shard/core/tensor_types.hpp"

namespace shard {

template <int Dim>
class CellList {
 public:
  /// Bins positions into cells of edge >= reach / cells_per_reach, so that all points within
  /// `reach` of a particle are in the cells for_each_nearby() visits. Grows the cell edge if the
  /// domain would need more than max_cells_per_particle cells per particle (sparse debris).
  void build(std::span<const Vec<Dim>> x, double reach, int cells_per_reach = 1,
             double max_cells_per_particle = 4.0);

  std::size_t cell_count() const { return cell_start_.empty() ? 0 : cell_start_.size() - 1; }
  double cell_size() const { return cell_size_; }
  const std::array<std::int64_t, Dim>& grid() const { return grid_; }
  /// Integer cell coordinates of a point.
  std::array<std::int64_t, Dim> cell_of(const Vec<Dim>& x) const;
  /// Linear index of cell coordinates (must be inside the grid).
  std::size_t linear(const std::array<std::int64_t, Dim>& c) const;
  /// Particles in a cell, by linear index.
  std::span<const std::uint32_t> particles_in(std::size_t cell) const {
    return {sorted_.data() + cell_start_[cell], cell_start_[cell + 1] - cell_start_[cell]};
  }
  /// All particles, sorted by cell: a locality-improving order for Particles::permute.
  std::span<const std::uint32_t> sorted_particles() const { return sorted_; }

  /// Calls f(j) for every particle j in the (2k + 1)^Dim cells around (and including) cell c,
  /// k = cells_per_reach.
  template <class F>
  void for_each_nearby(const std::array<std::int64_t, Dim>& c, F&& f) const;

  /// Puts the cells of the last build under `prefix` (the next reorder takes its order from
  /// them), and takes them back.
  void save_state(StateArchive& archive, const std::string& prefix) const;
  void restore_state(const StateArchive& archive, const std::string& prefix);

 private:
  Vec<Dim> origin_ = Vec<Dim>::Zero();
  double cell_size_ = 0.0;
  int reach_cells_ = 1;
  std::array<std::int64_t, Dim> grid_{};
  std::vector<std::size_t> cell_start_;
  std::vector<std::uint32_t> sorted_;
  std::vector<std::size_t> cell_of_particle_;
  std::vector<std::size_t> fill_;  ///< counting-sort cursor, kept to avoid allocating per build
};

template <int Dim>
template <class F>
void CellList<Dim>::for_each_nearby(const std::array<std::int64_t, Dim>& c, F&& f) const {
  std::array<std::int64_t, Dim> lo, hi;
  for (int d = 0; d < Dim; ++d) {
    lo[d] = c[d] > reach_cells_ ? c[d] - reach_cells_ : 0;
    hi[d] = c[d] + reach_cells_ < grid_[d] ? c[d] + reach_cells_ : grid_[d] - 1;
  }
  std::array<std::int64_t, Dim> k = lo;
  while (true) {
    for (const std::uint32_t j : particles_in(linear(k)))
      f(std::size_t{j});
    int d = 0;
    for (; d < Dim; ++d) {
      if (++k[d] <= hi[d]) break;
      k[d] = lo[d];
    }
    if (d == Dim) break;
  }
}

extern template class CellList<1>;
extern template class CellList<2>;
extern template class CellList<3>;

}  // namespace shard
