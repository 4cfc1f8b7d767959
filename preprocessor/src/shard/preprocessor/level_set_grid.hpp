#pragma once
// A body's level set sampled on a uniform background grid (Zhu, Zhang & Hu 2021, Comput. Phys.
// Commun. 258, 107276, section 2.2, where the level set is held on a Cartesian mesh): the signed
// distance phi at every node of a box (in 2D or 3D), from which the particle relaxation
// (particle_relaxation.hpp) interpolates the distance and normal of a particle, and the fraction
// of each node's cell that lies outside the body, over which it integrates the kernel beyond the
// surface.

#include <vector>

#include "shard/preprocessor/signed_distance.hpp"
#include "shard/preprocessor/uniform_grid.hpp"

namespace shard {

/// The level set of a body in Dim = 2 or 3 dimensions (LevelSetGrid: 3D).
template <int Dim>
class BasicLevelSetGrid {
 public:
  /// Samples surface at the nodes of BasicUniformGrid(min, max, step); threaded with OpenMP.
  /// Throws as BasicUniformGrid does.
  BasicLevelSetGrid(const BasicSignedDistance<Dim>& surface, const Vec<Dim>& min,
                    const Vec<Dim>& max, double step);

  const BasicUniformGrid<Dim>& grid() const { return grid_; }
  double step() const { return grid_.step(); }
  /// phi at x, interpolated multilinearly from the nodes (x clamped into the grid), and its
  /// gradient, normalised, in normal (the outward normal).
  double distance(const Vec<Dim>& x, Vec<Dim>& normal) const;

  /// Calls f(y, outside) for every node within reach of x whose cell (of volume step^Dim about
  /// it) lies at least partly outside the body: outside = clamp(1/2 + phi / step, 0, 1), the
  /// fraction of the cell that the tangent plane (2D: line) at distance phi leaves outside when
  /// it is parallel to a face, and y the centroid of that part, (step/2 - phi) / 2 along the
  /// normal from the node (the node itself for a cell wholly outside). The centroid keeps the
  /// midpoint rule's second order in the cut cells.
  template <class F>
  void for_each_outside_node(const Vec<Dim>& x, double reach, F&& f) const;

 private:
  using Shift = Eigen::Matrix<float, Dim, 1>;
  BasicUniformGrid<Dim> grid_;
  std::vector<double> phi_;
  std::vector<float> outside_;
  std::vector<Shift> shift_;  ///< from the node to the centroid of its outside part
};

using LevelSetGrid = BasicLevelSetGrid<3>;

template <int Dim>
template <class F>
void BasicLevelSetGrid<Dim>::for_each_outside_node(const Vec<Dim>& x, double reach, F&& f) const {
  typename BasicUniformGrid<Dim>::Index lo, hi;
  grid_.range(x, reach, lo, hi);
  for (int d = 0; d < Dim; ++d)
    if (lo[d] > hi[d]) return;
  const double reach2 = reach * reach;
  // The nodes of [lo, hi], the first index fastest (for 3D: k, then j, then i innermost).
  typename BasicUniformGrid<Dim>::Index i = lo;
  while (true) {
    const auto node = static_cast<std::size_t>(grid_.index(i));
    const float outside = outside_[node];
    if (outside != 0.0f) {
      const Vec<Dim> y = grid_.node(i) + shift_[node].template cast<double>();
      if ((x - y).squaredNorm() < reach2) f(y, static_cast<double>(outside));
    }
    int d = 0;
    while (d < Dim && i[d] == hi[d]) {
      i[d] = lo[d];
      ++d;
    }
    if (d == Dim) break;
    ++i[d];
  }
}

}  // namespace shard
