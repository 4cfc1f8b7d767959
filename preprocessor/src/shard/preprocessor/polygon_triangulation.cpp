#include "shard/preprocessor/polygon_triangulation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include <Eigen/Geometry>

namespace shard {

namespace {

/// A corner projected on the polygon's plane.
struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

/// Twice the signed area of the triangle (a, b, c): positive when it turns counter-clockwise.
double orientation(const Point2& a, const Point2& b, const Point2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

int sign(double value) {
  return (value > 0.0) - (value < 0.0);
}

/// Whether p, known to be on the line through a and b, lies on the segment [a, b].
bool within(const Point2& a, const Point2& b, const Point2& p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

/// Whether the segments [a, b] and [c, d] share a point (crossing, touching or overlapping).
bool segments_meet(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const int o1 = sign(orientation(a, b, c));
  const int o2 = sign(orientation(a, b, d));
  const int o3 = sign(orientation(c, d, a));
  const int o4 = sign(orientation(c, d, b));
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && within(a, b, c)) || (o2 == 0 && within(a, b, d)) ||
         (o3 == 0 && within(c, d, a)) || (o4 == 0 && within(c, d, b));
}

/// Whether p lies inside the counter-clockwise triangle (a, b, c) or on its boundary.
bool in_triangle(const Point2& a, const Point2& b, const Point2& c, const Point2& p) {
  return orientation(a, b, p) >= 0.0 && orientation(b, c, p) >= 0.0 && orientation(c, a, p) >= 0.0;
}

/// The first pair of edges of the projected polygon that meet other than at their shared corner
/// (two edges that cross or touch, or two consecutive edges that fold back onto each other), as
/// the positions of their first corners; {n, n} when the polygon is simple. O(n^2).
std::pair<std::size_t, std::size_t> meeting_edges(const std::vector<Point2>& p) {
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& a = p[i];
    const Point2& b = p[(i + 1) % n];
    for (std::size_t j = i + 1; j < n; ++j) {
      const Point2& c = p[j];
      const Point2& d = p[(j + 1) % n];
      if (j == i + 1 || (i == 0 && j == n - 1)) {
        // Consecutive edges share one corner s; they overlap when the other two ends lie on the
        // same side of s along one line.
        const Point2& s = j == i + 1 ? b : a;
        const Point2& e = j == i + 1 ? a : b;
        const Point2& f = j == i + 1 ? d : c;
        if (orientation(e, s, f) == 0.0 &&
            (e.x - s.x) * (f.x - s.x) + (e.y - s.y) * (f.y - s.y) > 0.0)
          return {i, j};
        continue;
      }
      if (segments_meet(a, b, c, d)) return {i, j};
    }
  }
  return {n, n};
}

}  // namespace

Vec<3> newell_normal(const std::vector<Vec<3>>& corners) {
  Vec<3> normal = Vec<3>::Zero();
  if (corners.empty()) return normal;
  // Relative to the first corner: the same sum for a closed polygon, with less cancellation.
  const Vec<3>& origin = corners.front();
  for (std::size_t i = 0; i < corners.size(); ++i)
    normal += (corners[i] - origin).cross(corners[(i + 1) % corners.size()] - origin);
  return normal;
}

std::vector<std::array<std::size_t, 3>> triangulate_polygon(const std::vector<Vec<3>>& corners,
                                                            std::size_t face) {
  const std::size_t n = corners.size();
  if (n < 3)
    throw PolygonTriangulationError(face,
                                    "it has " + std::to_string(n) + " corners, fewer than three");
  const Vec<3> normal = newell_normal(corners);
  if (!normal.allFinite())
    throw PolygonTriangulationError(face, "its normal is not finite (coordinates too large)");
  if (normal.isZero(0.0))
    throw PolygonTriangulationError(
        face, "its normal is zero (its corners are collinear or its turns cancel)");

  // Project across the normal's dominant axis onto the two others, in the order that makes the
  // projection turn counter-clockwise (its signed area is half the normal's dominant component).
  int axis = 0;
  normal.cwiseAbs().maxCoeff(&axis);
  int u = (axis + 1) % 3;
  int v = (axis + 2) % 3;
  if (normal[axis] < 0.0) std::swap(u, v);
  const Vec<3>& origin = corners.front();
  std::vector<Point2> p(n);
  for (std::size_t k = 0; k < n; ++k) {
    p[k] = {corners[k][u] - origin[u], corners[k][v] - origin[v]};
    if (!std::isfinite(p[k].x) || !std::isfinite(p[k].y))
      throw PolygonTriangulationError(face, "its normal is not finite (coordinates too large)");
  }

  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return p[a].x < p[b].x || (p[a].x == p[b].x && p[a].y < p[b].y);
  });
  for (std::size_t k = 1; k < n; ++k)
    if (p[order[k - 1]].x == p[order[k]].x && p[order[k - 1]].y == p[order[k]].y)
      throw PolygonTriangulationError(
          face, "its corners " + std::to_string(std::min(order[k - 1], order[k])) + " and " +
                    std::to_string(std::max(order[k - 1], order[k])) +
                    " (0-based) coincide once projected on its plane");
  if (const auto [i, j] = meeting_edges(p); i < n)
    throw PolygonTriangulationError(
        face, "its edges " + std::to_string(i) + " and " + std::to_string(j) +
                  " (0-based, edge k from corner k) cross or overlap once projected on its "
                  "plane: not a simple polygon");

  // Ear clipping (Eberly 2002, section 2): the corners left form a doubly linked list; a corner
  // is an ear when it is strictly convex and no other corner left lies in the triangle of it and
  // its neighbours, boundary included. Eberly tests the reflex corners only; testing every corner
  // left (the same O(n^2) in all) also keeps a convex corner on the diagonal from being cut
  // through. Clipping an ear changes only its two neighbours' state; no triangle is degenerate.
  std::vector<std::size_t> prev(n), next(n);
  for (std::size_t k = 0; k < n; ++k) {
    prev[k] = (k + n - 1) % n;
    next[k] = (k + 1) % n;
  }
  std::vector<char> convex(n), ear(n, 0);
  const auto update_convex = [&](std::size_t k) {
    convex[k] = orientation(p[prev[k]], p[k], p[next[k]]) > 0.0;
  };
  const auto update_ear = [&](std::size_t k) {
    ear[k] = 0;
    if (!convex[k]) return;
    const std::size_t a = prev[k], c = next[k];
    for (std::size_t r = next[c]; r != a; r = next[r])
      if (in_triangle(p[a], p[k], p[c], p[r])) return;
    ear[k] = 1;
  };
  for (std::size_t k = 0; k < n; ++k)
    update_convex(k);
  for (std::size_t k = 0; k < n; ++k)
    update_ear(k);

  std::vector<std::array<std::size_t, 3>> triangles;
  triangles.reserve(n - 2);
  std::size_t cursor = 0;
  for (std::size_t remaining = n; remaining > 3; --remaining) {
    std::size_t k = cursor;
    std::size_t visited = 0;
    while (!ear[k] && visited < remaining) {
      k = next[k];
      ++visited;
    }
    if (!ear[k])
      throw PolygonTriangulationError(
          face, "no ear is found (the polygon is too nearly degenerate once projected)");
    const std::size_t a = prev[k], c = next[k];
    triangles.push_back({a, k, c});
    next[a] = c;
    prev[c] = a;
    update_convex(a);
    update_convex(c);
    update_ear(a);
    update_ear(c);
    cursor = c;
  }
  const std::size_t a = prev[cursor], c = next[cursor];
  if (orientation(p[a], p[cursor], p[c]) <= 0.0)
    throw PolygonTriangulationError(
        face, "no ear is found (the polygon is too nearly degenerate once projected)");
  triangles.push_back({a, cursor, c});
  return triangles;
}

}  // namespace shard
