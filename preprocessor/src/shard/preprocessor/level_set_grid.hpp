#pragma once
// A body's level set sampled on a uniform background grid (Zhu, Zhang & Hu 2021, Comput. Phys.
// Commun. 258, 107276, section 2.2, where the level set is held on a Cartesian mesh): the signed
// distance phi at every node of a box, from which the particle relaxation
// (particle_relaxation.hpp) interpolates the distance and normal of a particle, and the fraction
// of each node's cell that lies outside the body, over which it integrates the kernel beyond the
// surface.

#include <vector>

#include "shard/preprocessor/signed_distance.hpp"
#include "shard/preprocessor/uniform_grid.hpp"

namespace shard {

class LevelSetGrid {
 public:
  /// Samples surface at the nodes of UniformGrid(min, max, step); threaded with OpenMP. Throws
  /// as UniformGrid does.
  LevelSetGrid(const SignedDistance& surface, const Vec<3>& min, const Vec<3>& max, double step);

  const UniformGrid& grid() const { return grid_; }
  double step() const { return grid_.step(); }
  /// phi at x, interpolated trilinearly from the nodes (x clamped into the grid), and its
  /// gradient, normalised, in normal (the outward normal).
  double distance(const Vec<3>& x, Vec<3>& normal) const;

  /// Calls f(y, outside) for every node within reach of x whose cell (of volume step^3 about it)
  /// lies at least partly outside the body: outside = clamp(1/2 + phi / step, 0, 1), the
  /// fraction of the cell that the tangent plane at distance phi leaves outside when it is
  /// parallel to a face, and y the centroid of that part, (step/2 - phi) / 2 along the normal
  /// from the node (the node itself for a cell wholly outside). The centroid keeps the midpoint
  /// rule's second order in the cut cells.
  template <class F>
  void for_each_outside_node(const Vec<3>& x, double reach, F&& f) const;

 private:
  UniformGrid grid_;
  std::vector<double> phi_;
  std::vector<float> outside_;
  std::vector<Eigen::Vector3f> shift_;  ///< from the node to the centroid of its outside part
};

template <class F>
void LevelSetGrid::for_each_outside_node(const Vec<3>& x, double reach, F&& f) const {
  std::int64_t lo[3], hi[3];
  grid_.range(x, reach, lo, hi);
  const double reach2 = reach * reach;
  for (std::int64_t k = lo[2]; k <= hi[2]; ++k)
    for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
      for (std::int64_t i = lo[0]; i <= hi[0]; ++i) {
        const auto node = static_cast<std::size_t>(grid_.index(i, j, k));
        const float outside = outside_[node];
        if (outside == 0.0f) continue;
        const Vec<3> y = grid_.node(i, j, k) + shift_[node].cast<double>();
        if ((x - y).squaredNorm() < reach2) f(y, static_cast<double>(outside));
      }
}

}  // namespace shard
