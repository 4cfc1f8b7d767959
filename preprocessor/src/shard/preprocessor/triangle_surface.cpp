#include "shard/preprocessor/triangle_surface.hpp"

#include <Eigen/Geometry>
#include <stdexcept>
#include <utility>

namespace shard {

std::array<Vec<3>, 2> bounding_box(const TriangleSurface& surface) {
  if (surface.vertices.empty())
    throw std::invalid_argument("bounding_box: surface has no vertices");
  Vec<3> min = surface.vertices.front();
  Vec<3> max = min;
  for (const Vec<3>& x : surface.vertices) {
    min = min.cwiseMin(x);
    max = max.cwiseMax(x);
  }
  return {min, max};
}

double enclosed_volume(const TriangleSurface& surface) {
  // Each term is six times the signed volume of the tetrahedron (origin, a, b, c); summing about
  // the centroid of the vertices rather than the origin keeps the terms small (less round-off for
  // shapes far from the origin).
  Vec<3> centre = Vec<3>::Zero();
  for (const Vec<3>& x : surface.vertices)
    centre += x;
  if (!surface.vertices.empty()) centre /= static_cast<double>(surface.vertices.size());
  double six_volume = 0.0;
  for (const auto& t : surface.triangles) {
    const Vec<3> a = surface.vertices[t[0]] - centre;
    const Vec<3> b = surface.vertices[t[1]] - centre;
    const Vec<3> c = surface.vertices[t[2]] - centre;
    six_volume += a.dot(b.cross(c));
  }
  return six_volume / 6.0;
}

void reverse_orientation(TriangleSurface& surface) {
  for (auto& t : surface.triangles)
    std::swap(t[1], t[2]);
}

}  // namespace shard
