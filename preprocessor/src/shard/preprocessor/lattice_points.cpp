#include "shard/preprocessor/lattice_points.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace shard {

double lattice_point_volume(LatticeType type, double spacing) {
  const double cube = spacing * spacing * spacing;
  return type == LatticeType::cubic ? cube : cube / std::sqrt(2.0);
}

std::vector<Vec<3>> lattice_points(LatticeType type, const Vec<3>& min, const Vec<3>& max,
                                   double spacing, const LatticeLayout& layout) {
  if (!(spacing > 0.0)) throw std::invalid_argument("lattice_points: spacing must be > 0");
  if (!(max.array() >= min.array()).all())
    throw std::invalid_argument("lattice_points: max must not be below min");
  // Row and layer pitch, and the in-plane offsets of odd rows and odd layers.
  const bool hcp = type == LatticeType::hcp;
  // lattice_point_count points per direction, centred in the box: margins of half a pitch when
  // the pitch divides the length (or is fitted to it), and equal margins at both ends otherwise.
  const Vec<3> length = max - min;
  double pitch[3] = {spacing, hcp ? spacing * std::sqrt(3.0) / 2.0 : spacing,
                     hcp ? spacing * std::sqrt(2.0 / 3.0) : spacing};
  long n[3];
  Vec<3> first;
  for (int d = 0; d < 3; ++d) {
    n[d] = lattice_point_count(length[d], pitch[d], !hcp && layout.even_count[d]);
    if (!hcp && layout.fit_pitch && length[d] > 0.0)
      pitch[d] = length[d] / static_cast<double>(n[d]);
    first[d] = min[d] + 0.5 * (length[d] - static_cast<double>(n[d] - 1) * pitch[d]);
  }
  const double row = pitch[1];
  const double layer = pitch[2];
  const double candidates =
      static_cast<double>(n[0] + 1) * static_cast<double>(n[1] + 1) * static_cast<double>(n[2]);
  if (candidates > kMaxLatticePoints)
    throw std::invalid_argument("lattice_points: spacing " + std::to_string(spacing) + " m gives " +
                                std::to_string(candidates) +
                                " lattice points in the bounding box, more than this build fills "
                                "at once (" +
                                std::to_string(kMaxLatticePoints) + "): use a larger spacing");
  std::vector<Vec<3>> points;
  points.reserve(static_cast<std::size_t>(n[0] * n[1] * n[2]));
  // hcp: odd rows and layers are shifted in +x and +y; one more row and column before the first
  // keeps the region near min filled as densely as the rest.
  const long before = hcp ? 1 : 0;
  for (long k = 0; k < n[2]; ++k) {
    const bool odd_layer = hcp && k % 2 == 1;
    const double layer_dx = odd_layer ? spacing / 2.0 : 0.0;
    const double layer_dy = odd_layer ? row / 3.0 : 0.0;
    const double z = first[2] + static_cast<double>(k) * layer;
    for (long j = -before; j < n[1]; ++j) {
      const double row_dx = hcp && (j + 2) % 2 == 1 ? spacing / 2.0 : 0.0;
      const double y = first[1] + static_cast<double>(j) * row + layer_dy;
      if (y < min[1] || y > max[1]) continue;
      for (long i = -before; i < n[0]; ++i) {
        const double x = first[0] + static_cast<double>(i) * pitch[0] + row_dx + layer_dx;
        if (x < min[0] || x > max[0]) continue;
        points.emplace_back(x, y, z);
      }
    }
  }
  return points;
}

double lattice_point_area(LatticeType type, double spacing) {
  return type == LatticeType::cubic ? spacing * spacing : spacing * spacing * std::sqrt(3.0) / 2.0;
}

std::vector<Vec<2>> lattice_points_2d(LatticeType type, const Vec<2>& min, const Vec<2>& max,
                                      double spacing, const LatticeLayout& layout) {
  // The first layer of the 3D lattice over a box of no thickness (one point across it).
  LatticeLayout planar = layout;
  planar.even_count[2] = false;
  const std::vector<Vec<3>> layer = lattice_points(type, Vec<3>(min[0], min[1], 0.0),
                                                   Vec<3>(max[0], max[1], 0.0), spacing, planar);
  std::vector<Vec<2>> points;
  points.reserve(layer.size());
  for (const Vec<3>& x : layer)
    points.emplace_back(x[0], x[1]);
  return points;
}

}  // namespace shard
