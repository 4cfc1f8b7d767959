#include "shard/preprocessor/planar_inside_test.hpp"

#include <algorithm>
#include <map>
#include <numeric>

namespace shard {

std::vector<std::array<Vec<2>, 2>> boundary_edges(const AreaMesh& mesh) {
  std::map<std::pair<int, int>, int> count;
  const auto add = [&](int a, int b) { ++count[{std::min(a, b), std::max(a, b)}]; };
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k)
      add(t[k], t[(k + 1) % 3]);
  for (const auto& q : mesh.quadrangles)
    for (int k = 0; k < 4; ++k)
      add(q[k], q[(k + 1) % 4]);
  std::vector<std::array<Vec<2>, 2>> edges;
  for (const auto& [edge, n] : count)
    if (n == 1) edges.push_back({mesh.nodes[edge.first], mesh.nodes[edge.second]});
  return edges;
}

std::vector<std::uint8_t> classify_inside(std::span<const std::array<Vec<2>, 2>> edges,
                                          std::span<const Vec<2>> points) {
  std::vector<std::uint8_t> inside(points.size(), 0);
  // Points grouped by row (equal y), each row sorted by x.
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return points[a][1] < points[b][1] ||
           (points[a][1] == points[b][1] && points[a][0] < points[b][0]);
  });
  std::vector<double> crossings;
  for (std::size_t first = 0; first < order.size();) {
    const double y = points[order[first]][1];
    std::size_t last = first;
    while (last < order.size() && points[order[last]][1] == y)
      ++last;
    crossings.clear();
    for (const auto& [a, b] : edges) {
      const bool a_below = a[1] <= y, b_below = b[1] <= y;
      if (a_below == b_below) continue;  // y not in [min, max) of the edge's y
      crossings.push_back(a[0] + (y - a[1]) / (b[1] - a[1]) * (b[0] - a[0]));
    }
    std::sort(crossings.begin(), crossings.end());
    std::size_t passed = 0;  // crossings left of the current point
    for (std::size_t k = first; k < last; ++k) {
      const double x = points[order[k]][0];
      while (passed < crossings.size() && crossings[passed] < x)
        ++passed;
      inside[order[k]] = passed % 2 == 1;
    }
    first = last;
  }
  return inside;
}

}  // namespace shard
