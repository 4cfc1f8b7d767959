#include "shard/preprocessor/lattice_points.hpp"

#include <cmath>
#include <stdexcept>

namespace shard {

double lattice_point_volume(LatticeType type, double spacing) {
  const double cube = spacing * spacing * spacing;
  return type == LatticeType::cubic ? cube : cube / std::sqrt(2.0);
}

std::vector<Vec<3>> lattice_points(LatticeType type, const Vec<3>& min, const Vec<3>& max,
                                   double spacing) {
  if (!(spacing > 0.0)) throw std::invalid_argument("lattice_points: spacing must be > 0");
  if (!(max.array() >= min.array()).all())
    throw std::invalid_argument("lattice_points: max must not be below min");
  // Row and layer pitch, and the in-plane offsets of odd rows and odd layers.
  const bool hcp = type == LatticeType::hcp;
  const double row = hcp ? spacing * std::sqrt(3.0) / 2.0 : spacing;
  const double layer = hcp ? spacing * std::sqrt(2.0 / 3.0) : spacing;
  const Vec<3> first = min + Vec<3>::Constant(spacing / 2.0);
  const auto count = [&](int d, double pitch) {
    return static_cast<long>(std::floor((max[d] - first[d]) / pitch)) + 1;
  };
  const long nx = count(0, spacing), ny = count(1, row), nz = count(2, layer);
  std::vector<Vec<3>> points;
  if (nx <= 0 || ny <= 0 || nz <= 0) return points;
  points.reserve(static_cast<std::size_t>(nx * ny * nz));
  for (long k = 0; k < nz; ++k) {
    const bool odd_layer = hcp && k % 2 == 1;
    const double layer_dx = odd_layer ? spacing / 2.0 : 0.0;
    const double layer_dy = odd_layer ? row / 3.0 : 0.0;
    const double z = first[2] + static_cast<double>(k) * layer;
    // Odd rows and layers are shifted in +x and +y; one more row and column before the first
    // keeps the region near min filled as densely as the rest.
    for (long j = hcp ? -1 : 0; j < ny; ++j) {
      const double row_dx = hcp && (j + 2) % 2 == 1 ? spacing / 2.0 : 0.0;
      const double y = first[1] + static_cast<double>(j) * row + layer_dy;
      if (y < min[1] || y > max[1]) continue;
      for (long i = hcp ? -1 : 0; i < nx; ++i) {
        const double x = first[0] + static_cast<double>(i) * spacing + row_dx + layer_dx;
        if (x < min[0] || x > max[0]) continue;
        points.emplace_back(x, y, z);
      }
    }
  }
  return points;
}

}  // namespace shard
