#pragma once
// The CGAL types the preprocessor's CGAL translation units share: the kernel (exact predicates,
// inexact constructions) and the halfedge surface mesh over its points. Included only by those
// translation units (triangle_mesh_reader.cpp, mesh_self_intersections.cpp,
// surface_distance.cpp, outline_distance.cpp), never by a header that other code includes.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

namespace shard::cgal {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

}  // namespace shard::cgal
