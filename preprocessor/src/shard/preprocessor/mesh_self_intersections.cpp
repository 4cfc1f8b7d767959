#include "shard/preprocessor/mesh_self_intersections.hpp"

#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>

#include <iterator>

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

bool autorefine_self_intersections(Mesh& mesh) {
  return PMP::experimental::autorefine_and_remove_self_intersections(mesh);
}

std::size_t remove_flat_faces(Mesh& mesh) {
  const std::size_t before = mesh.number_of_faces();
  PMP::remove_degenerate_faces(mesh);
  mesh.collect_garbage();
  return before - mesh.number_of_faces();
}

}  // namespace shard::cgal
