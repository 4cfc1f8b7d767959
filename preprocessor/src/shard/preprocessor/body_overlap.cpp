#include "shard/preprocessor/body_overlap.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace shard {

namespace {

/// A cell of a uniform grid, hashed.
template <int Dim>
struct CellHash {
  std::size_t operator()(const std::array<long, Dim>& c) const {
    std::size_t h = 0;
    for (int d = 0; d < Dim; ++d)
      h = h * 73856093u ^ static_cast<std::size_t>(c[d]) * 19349663u;
    return h;
  }
};

}  // namespace

template <int Dim>
void check_bodies_do_not_overlap(std::span<const Vec<Dim>> x, std::span<const double> size,
                                 std::span<const int> body, const std::vector<std::string>& names) {
  if (x.empty() || std::all_of(body.begin(), body.end(), [&](int b) { return b == body[0]; }))
    return;
  // Grid cells as large as the largest reach, so that every close pair is in neighbouring cells.
  const double cell = 0.5 * *std::max_element(size.begin(), size.end());
  if (!(cell > 0.0)) return;
  using Cell = std::array<long, Dim>;
  std::unordered_map<Cell, std::vector<int>, CellHash<Dim>> grid;
  const auto cell_of = [&](const Vec<Dim>& p) {
    Cell c;
    for (int d = 0; d < Dim; ++d)
      c[d] = static_cast<long>(std::floor(p[d] / cell));
    return c;
  };
  for (std::size_t i = 0; i < x.size(); ++i)
    grid[cell_of(x[i])].push_back(static_cast<int>(i));

  int offsets = 1;
  for (int d = 0; d < Dim; ++d)
    offsets *= 3;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Cell home = cell_of(x[i]);
    for (int o = 0; o < offsets; ++o) {
      Cell c = home;
      for (int d = 0, rest = o; d < Dim; ++d, rest /= 3)
        c[d] += rest % 3 - 1;
      const auto found = grid.find(c);
      if (found == grid.end()) continue;
      for (const int j : found->second) {
        if (body[j] == body[i]) continue;
        const double reach = 0.5 * std::min(size[i], size[j]);
        const double distance = (x[j] - x[i]).norm();
        if (distance < reach) {
          std::ostringstream message;
          message << "bodies '" << names[body[i]] << "' and '" << names[body[j]]
                  << "' overlap: a particle of '" << names[body[i]] << "' at (" << x[i].transpose()
                  << ") m is " << distance << " m from one of '" << names[body[j]]
                  << "', less than half their size (" << reach << " m)";
          throw std::invalid_argument(message.str());
        }
      }
    }
  }
}

template void check_bodies_do_not_overlap<1>(std::span<const Vec<1>>, std::span<const double>,
                                             std::span<const int>, const std::vector<std::string>&);
template void check_bodies_do_not_overlap<2>(std::span<const Vec<2>>, std::span<const double>,
                                             std::span<const int>, const std::vector<std::string>&);
template void check_bodies_do_not_overlap<3>(std::span<const Vec<3>>, std::span<const double>,
                                             std::span<const int>, const std::vector<std::string>&);

}  // namespace shard
