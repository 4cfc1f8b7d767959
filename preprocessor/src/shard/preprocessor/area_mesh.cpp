#include "shard/preprocessor/area_mesh.hpp"

#include <Eigen/LU>
#include <cmath>

namespace shard {

AreaMoments triangle_moments(const Vec<2>& a, const Vec<2>& b, const Vec<2>& c) {
  const Vec<2> u = b - a, v = c - a;
  return {0.5 * (u[0] * v[1] - u[1] * v[0]), (a + b + c) / 3.0};
}

AreaMoments quadrangle_moments(const std::array<Vec<2>, 4>& x) {
  static constexpr int corner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  const double g = 1.0 / std::sqrt(3.0);  // 2-point Gauss abscissae +-g, weights 1
  AreaMoments moments;
  Vec<2> first_moment = Vec<2>::Zero();
  for (int q = 0; q < 4; ++q) {
    const double r[2] = {corner[q][0] * g, corner[q][1] * g};
    Mat<2> J = Mat<2>::Zero();
    Vec<2> position = Vec<2>::Zero();
    for (int n = 0; n < 4; ++n) {
      const double s[2] = {1.0 + corner[n][0] * r[0], 1.0 + corner[n][1] * r[1]};
      position += s[0] * s[1] / 4.0 * x[n];
      J += x[n] * Vec<2>(corner[n][0] * s[1] / 4.0, corner[n][1] * s[0] / 4.0).transpose();
    }
    const double detJ = J.determinant();
    moments.area += detJ;
    first_moment += detJ * position;
  }
  moments.centroid = first_moment / moments.area;
  return moments;
}

std::vector<AreaMoments> cell_moments(const AreaMesh& mesh) {
  std::vector<AreaMoments> moments;
  moments.reserve(mesh.cell_count());
  for (const auto& t : mesh.triangles)
    moments.push_back(triangle_moments(mesh.nodes[t[0]], mesh.nodes[t[1]], mesh.nodes[t[2]]));
  for (const auto& q : mesh.quadrangles)
    moments.push_back(quadrangle_moments(
        {mesh.nodes[q[0]], mesh.nodes[q[1]], mesh.nodes[q[2]], mesh.nodes[q[3]]}));
  return moments;
}

}  // namespace shard
