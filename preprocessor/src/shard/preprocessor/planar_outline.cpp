#include "shard/preprocessor/planar_outline.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>

namespace shard {

namespace {

double cross(const Vec<2>& a, const Vec<2>& b) {
  return a[0] * b[1] - a[1] * b[0];
}

/// Counts every edge of a cell (nodes in its order) under its unordered key, and remembers its
/// direction with the cell on the left: as given for a counter-clockwise cell, reversed otherwise.
template <std::size_t N>
void add_cell_edges(const AreaMesh& mesh, const std::array<int, N>& cell,
                    std::map<std::pair<int, int>, std::pair<int, std::pair<int, int>>>& edges) {
  double twice_area = 0.0;
  for (std::size_t k = 0; k < N; ++k)
    twice_area += cross(mesh.nodes[cell[k]], mesh.nodes[cell[(k + 1) % N]]);
  for (std::size_t k = 0; k < N; ++k) {
    int a = cell[k], b = cell[(k + 1) % N];
    if (twice_area < 0.0) std::swap(a, b);
    auto& [count, directed] = edges[{std::min(a, b), std::max(a, b)}];
    ++count;
    directed = {a, b};
  }
}

/// "(x, y) m", a node's place as messages give it.
std::string at(const AreaMesh& mesh, int node) {
  const Vec<2>& x = mesh.nodes[static_cast<std::size_t>(node)];
  return "(" + std::to_string(x[0]) + ", " + std::to_string(x[1]) + ") m";
}

}  // namespace

PlanarOutline outline_of(const AreaMesh& mesh) {
  std::map<std::pair<int, int>, std::pair<int, std::pair<int, int>>> edges;
  for (const auto& t : mesh.triangles)
    add_cell_edges(mesh, t, edges);
  for (const auto& q : mesh.quadrangles)
    add_cell_edges(mesh, q, edges);
  // The boundary edge leaving each node, and how many arrive at it.
  std::map<int, int> next;
  std::map<int, int> arriving;
  for (const auto& [key, value] : edges) {
    const auto& [count, directed] = value;
    if (count != 1) continue;
    const auto [a, b] = directed;
    const bool leaves_once = next.emplace(a, b).second;
    if (!leaves_once || ++arriving[b] > 1)
      throw std::invalid_argument(
          "the 2D mesh's boundary is not a set of separate closed outlines: the node at " +
          at(mesh, leaves_once ? b : a) + " has two boundary edges " +
          (leaves_once ? "arriving" : "leaving") + " (outlines touching at a node?)");
  }
  if (next.empty()) throw std::invalid_argument("the 2D mesh has no boundary edges");
  PlanarOutline outline;
  while (!next.empty()) {
    std::vector<Vec<2>> loop;
    const int first = next.begin()->first;
    int node = first;
    do {
      const auto found = next.find(node);
      if (found == next.end())
        throw std::invalid_argument("the 2D mesh's boundary does not close at the node at " +
                                    at(mesh, node));
      loop.push_back(mesh.nodes[static_cast<std::size_t>(node)]);
      node = found->second;
      next.erase(found);
    } while (node != first);
    outline.loops.push_back(std::move(loop));
  }
  return outline;
}

double enclosed_area(const PlanarOutline& outline) {
  double twice_area = 0.0;
  for (const std::vector<Vec<2>>& loop : outline.loops)
    for (std::size_t k = 0; k < loop.size(); ++k)
      twice_area += cross(loop[k], loop[(k + 1) % loop.size()]);
  return 0.5 * twice_area;
}

}  // namespace shard
