#include "shard/preprocessor/surface_distance.hpp"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Side_of_triangle_mesh.h>

#include <Eigen/Geometry>

#include <stdexcept>
#include <vector>

#include "shard/preprocessor/cgal_surface_mesh.hpp"

namespace shard {

namespace {
using cgal::Kernel;
using cgal::Mesh;
using cgal::Point;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
using Side = CGAL::Side_of_triangle_mesh<Mesh, Kernel>;
}  // namespace

struct SurfaceDistance::Impl {
  Mesh mesh;
  std::vector<Vec<3>> face_normals;  ///< outward unit normals, by face index
  std::unique_ptr<Tree> tree;
  std::unique_ptr<Side> side;
};

SurfaceDistance::SurfaceDistance(const TriangleSurface& surface) : impl_(std::make_unique<Impl>()) {
  Mesh& mesh = impl_->mesh;
  std::vector<Mesh::Vertex_index> vertices;
  vertices.reserve(surface.vertices.size());
  for (const Vec<3>& x : surface.vertices)
    vertices.push_back(mesh.add_vertex(Point(x[0], x[1], x[2])));
  impl_->face_normals.reserve(surface.triangles.size());
  for (const auto& t : surface.triangles) {
    if (mesh.add_face(vertices[t[0]], vertices[t[1]], vertices[t[2]]) == Mesh::null_face())
      throw std::invalid_argument(
          "signed distance: the boundary triangles do not form a manifold surface");
    const Vec<3>& a = surface.vertices[t[0]];
    const Vec<3> n = (surface.vertices[t[1]] - a).cross(surface.vertices[t[2]] - a);
    impl_->face_normals.push_back(n.norm() > 0.0 ? Vec<3>(n.normalized()) : Vec<3>::Zero());
  }
  impl_->tree = std::make_unique<Tree>(faces(mesh).first, faces(mesh).second, mesh);
  impl_->tree->build();
  impl_->tree->accelerate_distance_queries();
  impl_->side = std::make_unique<Side>(mesh);
  // The inside test builds its own tree at its first query (under CGAL's lock): do it here, so
  // that later queries from several threads only read it.
  const Vec<3>& x0 = surface.vertices.front();
  (*impl_->side)(Point(x0[0], x0[1], x0[2]));
}

SurfaceDistance::~SurfaceDistance() = default;

double SurfaceDistance::operator()(const Vec<3>& x, Vec<3>& normal) const {
  const Point q(x[0], x[1], x[2]);
  const auto [closest, face] = impl_->tree->closest_point_and_primitive(q);
  const Vec<3> p(closest.x(), closest.y(), closest.z());
  const double distance = (x - p).norm();
  const bool outside = (*impl_->side)(q) == CGAL::ON_UNBOUNDED_SIDE;
  const Vec<3>& face_normal = impl_->face_normals[static_cast<std::size_t>(face.idx())];
  if (distance > 1e-12 * (1.0 + p.norm()))
    normal = (outside ? 1.0 : -1.0) * (x - p) / distance;
  else
    normal = face_normal;
  return outside ? distance : -distance;
}

}  // namespace shard
