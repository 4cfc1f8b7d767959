#include "shard/neighbours/cell_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "shard/core/parallel.hpp"

namespace shard {

template <int Dim>
void CellList<Dim>::build(std::span<const Vec<Dim>> x, double reach, int cells_per_reach,
                          double max_cells_per_particle) {
  const std::size_t n = x.size();
  Vec<Dim> lo = Vec<Dim>::Constant(std::numeric_limits<double>::max());
  Vec<Dim> hi = Vec<Dim>::Constant(std::numeric_limits<double>::lowest());
  for (const auto& xi : x) {
    lo = lo.cwiseMin(xi);
    hi = hi.cwiseMax(xi);
  }
  if (n == 0) lo = hi = Vec<Dim>::Zero();
  const Vec<Dim> extent = (hi - lo).cwiseMax(0.0);

  // Once the cell edge has to grow past the reach, one ring of cells suffices again.
  reach_cells_ = std::max(1, cells_per_reach);
  cell_size_ = reach / reach_cells_ * (1.0 + 1e-12);  // k cells span at least the reach
  const double max_cells = std::max(1.0, max_cells_per_particle * static_cast<double>(n));
  while (true) {
    double cells = 1.0;
    for (int d = 0; d < Dim; ++d)
      cells *= std::floor(extent[d] / cell_size_) + 1.0;
    if (cells <= max_cells) break;
    cell_size_ *= std::pow(cells / max_cells, 1.0 / Dim) * 1.0001;
  }
  while (reach_cells_ > 1 && cell_size_ * (reach_cells_ - 1) >= reach)
    --reach_cells_;
  origin_ = lo;
  std::size_t total = 1;
  for (int d = 0; d < Dim; ++d) {
    grid_[d] = static_cast<std::int64_t>(std::floor(extent[d] / cell_size_)) + 1;
    total *= static_cast<std::size_t>(grid_[d]);
  }

  // Counting sort of particles by cell.
  cell_of_particle_.resize(n);
  cell_start_.assign(total + 1, 0);
#pragma omp parallel for schedule(static) if (parallel_worth(n))
  for (std::size_t i = 0; i < n; ++i)
    cell_of_particle_[i] = linear(cell_of(x[i]));
  for (std::size_t i = 0; i < n; ++i)
    ++cell_start_[cell_of_particle_[i] + 1];
  for (std::size_t c = 0; c < total; ++c)
    cell_start_[c + 1] += cell_start_[c];
  sorted_.resize(n);
  fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    sorted_[fill_[cell_of_particle_[i]]++] = static_cast<std::uint32_t>(i);
}

template <int Dim>
std::array<std::int64_t, Dim> CellList<Dim>::cell_of(const Vec<Dim>& x) const {
  std::array<std::int64_t, Dim> c;
  for (int d = 0; d < Dim; ++d) {
    const auto k = static_cast<std::int64_t>(std::floor((x[d] - origin_[d]) / cell_size_));
    c[d] = std::clamp<std::int64_t>(k, 0, grid_[d] - 1);
  }
  return c;
}

template <int Dim>
std::size_t CellList<Dim>::linear(const std::array<std::int64_t, Dim>& c) const {
  std::size_t index = 0;
  for (int d = Dim - 1; d >= 0; --d)
    index = index * static_cast<std::size_t>(grid_[d]) + c[d];
  return index;
}

template <int Dim>
void CellList<Dim>::save_state(StateArchive& archive, const std::string& prefix) const {
  archive.put_value(prefix + "origin", origin_);
  archive.put_value(prefix + "cell_size", cell_size_);
  archive.put_value(prefix + "reach_cells", reach_cells_);
  archive.put_value(prefix + "grid", grid_);
  archive.put(prefix + "cell_start", cell_start_);
  archive.put(prefix + "sorted", sorted_);
  archive.put(prefix + "cell_of_particle", cell_of_particle_);
}

template <int Dim>
void CellList<Dim>::restore_state(const StateArchive& archive, const std::string& prefix) {
  origin_ = archive.get_value<Vec<Dim>>(prefix + "origin");
  cell_size_ = archive.get_value<double>(prefix + "cell_size");
  reach_cells_ = archive.get_value<int>(prefix + "reach_cells");
  grid_ = archive.get_value<std::array<std::int64_t, Dim>>(prefix + "grid");
  archive.get(prefix + "cell_start", cell_start_);
  archive.get(prefix + "sorted", sorted_);
  archive.get(prefix + "cell_of_particle", cell_of_particle_);
}

template class CellList<1>;
template class CellList<2>;
template class CellList<3>;

}  // namespace shard
