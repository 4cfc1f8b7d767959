#include "shard/preprocessor/clipped_volume.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace shard {

namespace {

void check_perpendicular(std::span<const MirrorPlane> planes) {
  if (planes.size() > 3) throw std::invalid_argument("mirror planes: at most three");
  for (std::size_t a = 0; a < planes.size(); ++a)
    for (std::size_t b = 0; b < a; ++b)
      if (std::abs(planes[a].normal.dot(planes[b].normal)) > 1e-9)
        throw std::invalid_argument("mirror planes must be perpendicular");
}

/// The polygon clipped to the side (x - point) . normal >= 0 (Sutherland & Hodgman 1974,
/// "Reentrant polygon clipping", Commun. ACM 17, 32): each edge that crosses the plane is cut at
/// its crossing.
std::vector<Vec<3>> clip(const std::vector<Vec<3>>& polygon, const MirrorPlane& plane) {
  std::vector<Vec<3>> clipped;
  const std::size_t n = polygon.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec<3>& a = polygon[k];
    const Vec<3>& b = polygon[(k + 1) % n];
    const double da = (a - plane.point).dot(plane.normal);
    const double db = (b - plane.point).dot(plane.normal);
    if (da >= 0.0) clipped.push_back(a);
    if ((da >= 0.0) != (db >= 0.0)) clipped.push_back(a + (da / (da - db)) * (b - a));
  }
  return clipped;
}

}  // namespace

Vec<3> common_point(std::span<const MirrorPlane> planes, const Vec<3>& x) {
  check_perpendicular(planes);
  Vec<3> o = x;
  for (const MirrorPlane& plane : planes)
    o -= (o - plane.point).dot(plane.normal) * plane.normal;
  return o;
}

double clipped_volume(const TriangleSurface& surface, std::span<const MirrorPlane> planes) {
  if (planes.empty()) return enclosed_volume(surface);
  const Vec<3> o = common_point(planes, planes.front().point);
  double six_volume = 0.0;
  std::vector<Vec<3>> polygon;
  for (const auto& [a, b, c] : surface.triangles) {
    polygon = {surface.vertices[a] - o, surface.vertices[b] - o, surface.vertices[c] - o};
    for (const MirrorPlane& plane : planes) {
      polygon = clip(polygon, {plane.point - o, plane.normal});
      if (polygon.size() < 3) break;
    }
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k)
      six_volume += polygon[0].dot(polygon[k].cross(polygon[k + 1]));
  }
  return six_volume / 6.0;
}

double clipped_area(const PlanarOutline& outline, std::span<const MirrorPlane> lines) {
  if (lines.empty()) return enclosed_area(outline);
  if (lines.size() > 2) throw std::invalid_argument("mirror lines: at most two");
  for (const MirrorPlane& line : lines)
    if (line.normal[2] != 0.0)
      throw std::invalid_argument("mirror lines: the normal must lie in the plane");
  const Vec<2> o = common_point(lines, lines.front().point).head<2>();
  double twice_area = 0.0;
  for (const std::vector<Vec<2>>& loop : outline.loops) {
    for (std::size_t k = 0; k < loop.size(); ++k) {
      // The edge's part on the modelled side of every line: a segment, or nothing.
      Vec<2> a = loop[k] - o, b = loop[(k + 1) % loop.size()] - o;
      bool kept = true;
      for (const MirrorPlane& line : lines) {
        const Vec<2> n = line.normal.head<2>();
        const double p = (line.point.head<2>() - o).dot(n);
        const double da = a.dot(n) - p, db = b.dot(n) - p;
        if (da < 0.0 && db < 0.0) {
          kept = false;
          break;
        }
        if (da < 0.0) a += (da / (da - db)) * (b - a);
        if (db < 0.0) b += (db / (db - da)) * (a - b);
      }
      if (kept) twice_area += a[0] * b[1] - a[1] * b[0];
    }
  }
  return 0.5 * twice_area;
}

}  // namespace shard
