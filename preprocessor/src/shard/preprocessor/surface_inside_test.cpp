#include "shard/preprocessor/surface_inside_test.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <stdexcept>

namespace shard {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Side = CGAL::Side_of_triangle_mesh<Mesh, Kernel>;
}  // namespace

struct SurfaceInsideTest::Impl {
  Mesh mesh;
  std::unique_ptr<Side> side;
};

SurfaceInsideTest::SurfaceInsideTest(const TriangleSurface& surface)
    : impl_(std::make_unique<Impl>()) {
  Mesh& mesh = impl_->mesh;
  std::vector<Mesh::Vertex_index> vertices;
  vertices.reserve(surface.vertices.size());
  for (const Vec<3>& x : surface.vertices)
    vertices.push_back(mesh.add_vertex(Point(x[0], x[1], x[2])));
  for (const auto& t : surface.triangles) {
    if (mesh.add_face(vertices[t[0]], vertices[t[1]], vertices[t[2]]) == Mesh::null_face())
      throw std::invalid_argument(
          "inside test: the boundary triangles do not form a manifold surface");
  }
  impl_->side = std::make_unique<Side>(mesh);
}

SurfaceInsideTest::~SurfaceInsideTest() = default;

std::vector<std::uint8_t> SurfaceInsideTest::classify(std::span<const Vec<3>> points) const {
  std::vector<std::uint8_t> inside(points.size(), 0);
  if (points.empty()) return inside;
  const Side& side = *impl_->side;
  // The first query builds the AABB tree (under CGAL's own lock); later queries only read it, so
  // they may run on several threads.
  inside[0] = side(Point(points[0][0], points[0][1], points[0][2])) != CGAL::ON_UNBOUNDED_SIDE;
  const auto n = static_cast<std::ptrdiff_t>(points.size());
#pragma omp parallel for schedule(dynamic, 4096)
  for (std::ptrdiff_t i = 1; i < n; ++i) {
    const Vec<3>& x = points[i];
    inside[i] = side(Point(x[0], x[1], x[2])) != CGAL::ON_UNBOUNDED_SIDE;
  }
  return inside;
}

}  // namespace shard
