#include "shard/preprocessor/volume_mesh.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

namespace shard {

CellMoments tetrahedron_moments(const Vec<3>& a, const Vec<3>& b, const Vec<3>& c,
                                const Vec<3>& d) {
  return {(b - a).dot((c - a).cross(d - a)) / 6.0, (a + b + c + d) / 4.0};
}

CellMoments hexahedron_moments(const std::array<Vec<3>, 8>& x) {
  // Reference coordinates of the nodes (xi, eta, zeta) in {-1, 1}^3, in Gmsh's order.
  static constexpr int corner[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                       {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  const double g = 1.0 / std::sqrt(3.0);  // 2-point Gauss abscissae +-g, weights 1
  CellMoments moments;
  Vec<3> first_moment = Vec<3>::Zero();
  for (int q = 0; q < 8; ++q) {
    const double r[3] = {corner[q][0] * g, corner[q][1] * g, corner[q][2] * g};
    Mat<3> J = Mat<3>::Zero();  // J(i, k) = d x_i / d r_k
    Vec<3> position = Vec<3>::Zero();
    for (int n = 0; n < 8; ++n) {
      const double s[3] = {1.0 + corner[n][0] * r[0], 1.0 + corner[n][1] * r[1],
                           1.0 + corner[n][2] * r[2]};
      const double N = s[0] * s[1] * s[2] / 8.0;
      const Vec<3> dN(corner[n][0] * s[1] * s[2] / 8.0, corner[n][1] * s[0] * s[2] / 8.0,
                      corner[n][2] * s[0] * s[1] / 8.0);
      position += N * x[n];
      J += x[n] * dN.transpose();
    }
    const double detJ = J.determinant();
    moments.volume += detJ;
    first_moment += detJ * position;
  }
  moments.centroid = first_moment / moments.volume;
  return moments;
}

std::vector<CellMoments> cell_moments(const VolumeMesh& mesh) {
  std::vector<CellMoments> moments;
  moments.reserve(mesh.cell_count());
  for (const auto& t : mesh.tetrahedra)
    moments.push_back(tetrahedron_moments(mesh.nodes[t[0]], mesh.nodes[t[1]], mesh.nodes[t[2]],
                                          mesh.nodes[t[3]]));
  for (const auto& h : mesh.hexahedra) {
    std::array<Vec<3>, 8> x;
    for (int n = 0; n < 8; ++n)
      x[n] = mesh.nodes[h[n]];
    moments.push_back(hexahedron_moments(x));
  }
  return moments;
}

double mesh_volume(const VolumeMesh& mesh) {
  double volume = 0.0;
  for (const CellMoments& m : cell_moments(mesh))
    volume += m.volume;
  return volume;
}

namespace {

/// A face as a list of 3 or 4 node indices, outward for a positively oriented cell.
using Face = std::array<int, 4>;  // [3] == -1 for a triangle

/// Faces sorted by their node sets: a face seen twice is interior.
struct FaceKey {
  std::array<int, 4> sorted;
  bool operator<(const FaceKey& other) const { return sorted < other.sorted; }
};

FaceKey key_of(const Face& face) {
  FaceKey key{face};
  std::sort(key.sorted.begin(), key.sorted.end());
  return key;
}

}  // namespace

TriangleSurface boundary_surface(const VolumeMesh& mesh) {
  std::map<FaceKey, std::pair<Face, int>> faces;  // key -> (oriented face, number of cells)
  const auto add = [&](Face face, bool inverted) {
    if (inverted) std::reverse(face.begin(), face.begin() + (face[3] < 0 ? 3 : 4));
    auto [it, inserted] = faces.try_emplace(key_of(face), face, 0);
    ++it->second.second;
  };
  for (const auto& t : mesh.tetrahedra) {
    const bool inverted =
        tetrahedron_moments(mesh.nodes[t[0]], mesh.nodes[t[1]], mesh.nodes[t[2]], mesh.nodes[t[3]])
            .volume < 0.0;
    add({t[0], t[2], t[1], -1}, inverted);
    add({t[0], t[1], t[3], -1}, inverted);
    add({t[0], t[3], t[2], -1}, inverted);
    add({t[1], t[2], t[3], -1}, inverted);
  }
  for (const auto& h : mesh.hexahedra) {
    std::array<Vec<3>, 8> x;
    for (int n = 0; n < 8; ++n)
      x[n] = mesh.nodes[h[n]];
    const bool inverted = hexahedron_moments(x).volume < 0.0;
    add({h[0], h[3], h[2], h[1]}, inverted);
    add({h[4], h[5], h[6], h[7]}, inverted);
    add({h[0], h[1], h[5], h[4]}, inverted);
    add({h[1], h[2], h[6], h[5]}, inverted);
    add({h[2], h[3], h[7], h[6]}, inverted);
    add({h[3], h[0], h[4], h[7]}, inverted);
  }
  TriangleSurface surface;
  std::unordered_map<int, int> new_index;
  const auto vertex = [&](int node) {
    const auto [it, inserted] = new_index.try_emplace(node, static_cast<int>(new_index.size()));
    if (inserted) surface.vertices.push_back(mesh.nodes[node]);
    return it->second;
  };
  for (const auto& [key, entry] : faces) {
    const auto& [face, count] = entry;
    if (count != 1) continue;
    surface.triangles.push_back({vertex(face[0]), vertex(face[1]), vertex(face[2])});
    if (face[3] >= 0)
      surface.triangles.push_back({vertex(face[0]), vertex(face[2]), vertex(face[3])});
  }
  return surface;
}

}  // namespace shard
