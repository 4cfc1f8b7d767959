#include "shard/preprocessor/mesh_self_intersections.hpp"

#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <CGAL/exceptions.h>

#include <array>
#include <iterator>
#include <stdexcept>
#include <string>

namespace shard::cgal {

namespace PMP = CGAL::Polygon_mesh_processing;

std::vector<std::pair<std::size_t, std::size_t>> self_intersecting_faces(const Mesh& mesh) {
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
  PMP::self_intersections(faces(mesh), mesh, std::back_inserter(pairs));
  std::vector<std::pair<std::size_t, std::size_t>> crossing;
  for (const auto& [f, g] : pairs)
    if (f != g) crossing.emplace_back(f.idx(), g.idx());
  return crossing;
}

namespace {

/// The corners of face f.
std::array<Point, 3> corners(const Mesh& mesh, Mesh::Face_index f) {
  const auto h = mesh.halfedge(f);
  return {mesh.point(mesh.source(h)), mesh.point(mesh.target(h)),
          mesh.point(mesh.target(mesh.next(h)))};
}

/// Whether a corner of `a` that is no corner of `b` lies in b's plane (an exact predicate).
bool touches(const std::array<Point, 3>& a, const std::array<Point, 3>& b) {
  for (const Point& p : a) {
    const bool shared = p == b[0] || p == b[1] || p == b[2];
    if (!shared && CGAL::orientation(b[0], b[1], b[2], p) == CGAL::COPLANAR) return true;
  }
  return false;
}

}  // namespace

std::vector<std::pair<std::size_t, std::size_t>> degenerate_crossings(
    const Mesh& mesh, const std::vector<std::pair<std::size_t, std::size_t>>& pairs) {
  std::vector<std::pair<std::size_t, std::size_t>> degenerate;
  for (const auto& [f, g] : pairs) {
    const auto a = corners(mesh, Mesh::Face_index(static_cast<Mesh::size_type>(f)));
    const auto b = corners(mesh, Mesh::Face_index(static_cast<Mesh::size_type>(g)));
    if (touches(a, b) || touches(b, a)) degenerate.emplace_back(f, g);
  }
  return degenerate;
}

bool autorefine_self_intersections(Mesh& mesh) {
  try {
    return PMP::experimental::autorefine_and_remove_self_intersections(mesh);
  } catch (const CGAL::Failure_exception& failure) {
    throw std::runtime_error("CGAL's autorefinement failed: " + failure.expression() + " (" +
                             failure.filename() + ":" + std::to_string(failure.line_number()) +
                             ")");
  } catch (const std::runtime_error& failure) {
    throw std::runtime_error(std::string("CGAL's autorefinement failed: ") + failure.what());
  }
}

std::size_t remove_flat_faces(Mesh& mesh) {
  const std::size_t before = mesh.number_of_faces();
  PMP::remove_degenerate_faces(mesh);
  mesh.collect_garbage();
  return before - mesh.number_of_faces();
}

}  // namespace shard::cgal
