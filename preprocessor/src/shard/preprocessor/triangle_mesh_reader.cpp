#include "shard/preprocessor/triangle_mesh_reader.hpp"

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <numeric>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "shard/preprocessor/cgal_surface_mesh.hpp"
#include "shard/preprocessor/geometry_error.hpp"
#include "shard/preprocessor/mesh_self_intersections.hpp"
#include "shard/preprocessor/off_file.hpp"
#include "shard/preprocessor/ply_file_check.hpp"
#include "shard/preprocessor/polygon_triangulation.hpp"
#include "shard/preprocessor/surface_inside_test.hpp"
#include "shard/preprocessor/triangle_mesh_check.hpp"

namespace shard {

namespace {

using cgal::Mesh;
using cgal::Point;
namespace PMP = CGAL::Polygon_mesh_processing;

std::string lower_extension(const std::filesystem::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

/// "STL", "OBJ", ... for messages.
std::string format_name(const std::filesystem::path& file) {
  std::string name = lower_extension(file).substr(1);
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return name;
}

}  // namespace

bool is_triangle_mesh_file(const std::filesystem::path& file) {
  const std::string extension = lower_extension(file);
  return extension == ".stl" || extension == ".obj" || extension == ".off" || extension == ".ply";
}

namespace {

/// A file's polygons as CGAL reads them, every vertex index checked.
struct PolygonSoup {
  std::string format;  ///< "STL", "OBJ", ... for messages
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> faces;
};

/// Reads the polygons of a triangle mesh file: the checks both reading modes share. Throws
/// GeometryError when the file is missing, not a triangle mesh file, empty, unreadable, holds no
/// face or has a face with a vertex index out of range.
PolygonSoup read_polygon_soup(const std::filesystem::path& file) {
  std::error_code error;
  const auto status = std::filesystem::status(file, error);
  if (status.type() == std::filesystem::file_type::not_found)
    throw GeometryError(file, "no such file");
  if (status.type() != std::filesystem::file_type::regular)
    throw GeometryError(file, "not a regular file");
  if (!is_triangle_mesh_file(file))
    throw GeometryError(file, "not a triangle mesh file (.stl, .obj, .off or .ply)");
  PolygonSoup soup{format_name(file), {}, {}};
  const std::string& format = soup.format;
  if (std::filesystem::file_size(file, error) == 0) throw GeometryError(file, "the file is empty");
  if (format == "PLY")
    if (const std::string problem = ply_file_problem(file); !problem.empty())
      throw GeometryError(file, "cannot read it as PLY: " + problem);

  // OFF through our own reader: CGAL 5.5's OFF scanner converts a negative index to an unsigned
  // one and reads a colour past its buffer (found by fuzz_mesh_off).
  bool read = false;
  if (format == "OFF") {
    OffPolygons off = read_off_file(file);
    soup.points.reserve(off.points.size());
    for (const Vec<3>& x : off.points)
      soup.points.emplace_back(x[0], x[1], x[2]);
    soup.faces = std::move(off.faces);
    read = true;
  } else {
    try {
      read = CGAL::IO::read_polygon_soup(file.string(), soup.points, soup.faces,
                                         CGAL::parameters::verbose(false));
    } catch (const std::exception& reason) {
      throw GeometryError(file, "cannot read it as " + format + ": " + reason.what());
    }
  }
  if (!read)
    throw GeometryError(file, "cannot read it as " + format +
                                  ": the file is truncated, corrupt or not in that format");
  if (soup.faces.empty() || soup.points.empty())
    throw GeometryError(file, format + " holds no complete face (empty or truncated)");
  // A NaN or infinite coordinate (a binary PLY or STL can hold one) has no place in a solid, and
  // CGAL's exact predicates abort on it (found by fuzz_mesh_ply).
  for (std::size_t k = 0; k < soup.points.size(); ++k) {
    const Point& p = soup.points[k];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      throw GeometryError(file, format + " vertex " + std::to_string(k) +
                                    " has a coordinate that is not finite (NaN or infinity)");
  }
  for (const auto& face : soup.faces)
    for (const std::size_t vertex : face)
      if (vertex >= soup.points.size())
        throw GeometryError(file, format + " has a face with vertex index " +
                                      std::to_string(vertex) + ", but only " +
                                      std::to_string(soup.points.size()) + " vertices");
  return soup;
}

}  // namespace

namespace {

/// Throws the faults of a check as one GeometryError, each described ("STL has 4 boundary edges:
/// ..."), joined by "; ", with `tail` appended.
[[noreturn]] void refuse(const std::filesystem::path& file, const std::string& format,
                         const std::vector<MeshFault>& faults, const std::string& tail) {
  std::string problem;
  for (const MeshFault& fault : faults)
    problem += (problem.empty() ? "" : "; ") + describe(fault, format);
  throw GeometryError(file, problem + tail);
}

/// Whether the faults are all of a kind the repair mends (orientation, non-manifold sheets).
bool repairable(const TopologyCheck& check) {
  if (!check.orientable) return false;
  for (const MeshFault& fault : check.faults)
    if (fault.check == "boundary edges") return false;
  return true;
}

/// Face f's corners, for messages.
Vec<3> face_centroid(const Mesh& mesh, Mesh::Face_index f) {
  Vec<3> sum = Vec<3>::Zero();
  int corners = 0;
  for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
    const Point& p = mesh.point(v);
    sum += Vec<3>(p.x(), p.y(), p.z());
    ++corners;
  }
  return sum / corners;
}

/// The polygons cut into triangles (polygon_triangulation.hpp), each triangle keeping its
/// polygon's file face id and orientation. Throws GeometryError naming the file face id of a
/// polygon that cannot be triangulated.
void triangulate_polygons(const std::filesystem::path& file, const std::string& format,
                          IndexedPolygons& polygons) {
  std::vector<std::vector<std::size_t>> triangles;
  std::vector<std::size_t> ids;
  triangles.reserve(polygons.faces.size());
  ids.reserve(polygons.faces.size());
  std::vector<Vec<3>> corners;
  for (std::size_t k = 0; k < polygons.faces.size(); ++k) {
    const std::vector<std::size_t>& face = polygons.faces[k];
    if (face.size() == 3) {
      triangles.push_back(face);
      ids.push_back(polygons.face_ids[k]);
      continue;
    }
    corners.clear();
    for (const std::size_t v : face)
      corners.push_back(polygons.points[v]);
    try {
      for (const auto& t : triangulate_polygon(corners, polygons.face_ids[k])) {
        triangles.push_back({face[t[0]], face[t[1]], face[t[2]]});
        ids.push_back(polygons.face_ids[k]);
      }
    } catch (const PolygonTriangulationError& error) {
      throw GeometryError(file, format + " has a face that cannot be triangulated: face " +
                                    std::to_string(error.face()) + ", " + error.reason());
    }
  }
  polygons.faces = std::move(triangles);
  polygons.face_ids = std::move(ids);
}

/// The self-intersection fault of the mesh (count 0 when it has none), naming file face ids;
/// `pairs` are its crossing faces, cgal::self_intersecting_faces(mesh).
MeshFault self_intersection_fault(const Mesh& mesh,
                                  const Mesh::Property_map<Mesh::Face_index, std::size_t>& source,
                                  const std::vector<std::pair<std::size_t, std::size_t>>& pairs) {
  MeshFault fault{
      "self-intersections", "pairs of faces cross, so the overlap would be left hollow", 0, {}, {}};
  fault.count = pairs.size();
  for (const auto& [f, g] : pairs) {
    for (const std::size_t k : {f, g}) {
      const Mesh::Face_index face(static_cast<Mesh::size_type>(k));
      if (fault.faces.size() >= kMeshFaultFaces) break;
      if (std::find(fault.faces.begin(), fault.faces.end(), source[face]) != fault.faces.end())
        continue;
      fault.faces.push_back(source[face]);
      fault.positions.push_back(face_centroid(mesh, face));
    }
    if (fault.faces.size() >= kMeshFaultFaces) break;
  }
  return fault;
}

/// The faces of no area of the triangle mesh (three collinear corners, an exact predicate), as a
/// fault naming file face ids (count 0 when there are none).
MeshFault flat_face_fault(const Mesh& mesh,
                          const Mesh::Property_map<Mesh::Face_index, std::size_t>& source) {
  MeshFault fault{"flat faces", "three collinear corners, no area", 0, {}, {}};
  for (const auto f : mesh.faces()) {
    const auto h = mesh.halfedge(f);
    if (!CGAL::collinear(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)),
                         mesh.point(mesh.target(mesh.next(h)))))
      continue;
    ++fault.count;
    if (fault.faces.size() < kMeshFaultFaces) {
      fault.faces.push_back(source[f]);
      fault.positions.push_back(face_centroid(mesh, f));
    }
  }
  return fault;
}

/// The connected component of each vertex (union-find over the faces' corners), numbered 0, 1,
/// ... in the order of their first vertex; `count` gets the number of components.
std::vector<std::size_t> vertex_components(const Mesh& mesh, std::size_t& count) {
  std::vector<std::size_t> parent(mesh.num_vertices());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  const auto root = [&](std::size_t v) {
    while (parent[v] != v)
      v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const auto f : mesh.faces())
    for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      parent[root(v.idx())] = root(mesh.target(mesh.halfedge(f)).idx());
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::vector<std::size_t> number(parent.size(), kNone), component(parent.size(), 0);
  count = 0;
  for (std::size_t v = 0; v < parent.size(); ++v) {
    std::size_t& n = number[root(v)];
    if (n == kNone) n = count++;
    component[v] = n;
  }
  return component;
}

/// The connected components of the mesh whose points all lie in one plane (exact predicates), as
/// a fault naming one face of each: such a component encloses no volume, and CGAL's orientation
/// of the surface assumes that none is flat (an autorefined flat tetrahedron failed its assertion
/// `orientation_3(p1, p2, p3, p4) != COPLANAR`, called by autorefinement).
MeshFault flat_component_fault(const Mesh& mesh,
                               const Mesh::Property_map<Mesh::Face_index, std::size_t>& source) {
  MeshFault fault{"flat components", "every point in one plane, no volume enclosed", 0, {}, {}};
  std::size_t count = 0;
  const std::vector<std::size_t> component = vertex_components(mesh, count);
  std::vector<std::vector<Mesh::Vertex_index>> members(count);
  for (const auto v : mesh.vertices())
    if (!mesh.is_isolated(v)) members[component[v.idx()]].push_back(v);
  std::vector<char> flat(count, 0);
  for (std::size_t r = 0; r < members.size(); ++r) {
    const auto& vertices = members[r];
    if (vertices.empty()) continue;
    const Point& a = mesh.point(vertices.front());
    std::size_t b = 1;
    while (b < vertices.size() && mesh.point(vertices[b]) == a)
      ++b;
    std::size_t c = b + 1;
    while (c < vertices.size() &&
           CGAL::collinear(a, mesh.point(vertices[b]), mesh.point(vertices[c])))
      ++c;
    bool planar = c >= vertices.size();
    if (!planar) {
      planar = true;
      for (const auto v : vertices)
        if (!CGAL::coplanar(a, mesh.point(vertices[b]), mesh.point(vertices[c]), mesh.point(v))) {
          planar = false;
          break;
        }
    }
    flat[r] = planar;
    fault.count += planar;
  }
  for (const auto f : mesh.faces()) {
    const std::size_t r = component[mesh.target(mesh.halfedge(f)).idx()];
    if (!flat[r] || fault.faces.size() >= kMeshFaultFaces) continue;
    flat[r] = 0;  // one face per component
    fault.faces.push_back(source[f]);
    fault.positions.push_back(face_centroid(mesh, f));
  }
  return fault;
}

/// Turns outward every part (connected component) that crosses another part and encloses a
/// negative volume (its faces turned inward, consistently): autorefinement keeps the boundary of
/// the union of what the faces' orientation says is inside, so such a part would be taken for a
/// cavity and cut out of the parts it crosses. A part that crosses nothing keeps its orientation
/// (orient_to_bound_a_volume later decides whether it bounds a cavity). Returns how many turned.
std::size_t turn_crossing_parts_outward(
    Mesh& mesh, const std::vector<std::pair<std::size_t, std::size_t>>& crossing) {
  std::size_t count = 0;
  const std::vector<std::size_t> component = vertex_components(mesh, count);
  const auto part = [&](Mesh::Face_index f) {
    return component[mesh.target(mesh.halfedge(f)).idx()];
  };
  std::vector<char> crosses(count, 0);
  for (const auto& [f, g] : crossing) {
    const std::size_t a = part(Mesh::Face_index(static_cast<Mesh::size_type>(f)));
    const std::size_t b = part(Mesh::Face_index(static_cast<Mesh::size_type>(g)));
    if (a != b) crosses[a] = crosses[b] = 1;
  }
  // Six times each part's signed volume, by the divergence theorem over its triangles.
  std::vector<double> volume(count, 0.0);
  for (const auto f : mesh.faces()) {
    const auto h = mesh.halfedge(f);
    const Point& a = mesh.point(mesh.source(h));
    const Point& b = mesh.point(mesh.target(h));
    const Point& c = mesh.point(mesh.target(mesh.next(h)));
    volume[part(f)] += a.x() * (b.y() * c.z() - b.z() * c.y()) -
                       a.y() * (b.x() * c.z() - b.z() * c.x()) +
                       a.z() * (b.x() * c.y() - b.y() * c.x());
  }
  std::vector<Mesh::Face_index> inward;
  std::size_t turned = 0;
  for (std::size_t r = 0; r < count; ++r)
    turned += crosses[r] && volume[r] < 0.0;
  if (turned == 0) return 0;
  for (const auto f : mesh.faces())
    if (crosses[part(f)] && volume[part(f)] < 0.0) inward.push_back(f);
  PMP::reverse_face_orientations(inward, mesh);
  return turned;
}

/// Removes each outward part (connected component of positive volume) that lies inside another
/// outward part, and returns how many went. Only after parts were moved apart: one that touched
/// another from inside (its face on the other's) is moved wholly inside it or across its surface,
/// and inside it, crossing nothing, it would be taken for a cavity (orient_to_bound_a_volume turns
/// a nested part inward), where the union the parts stand for has none. A part turned inward in
/// the file is a cavity and stays. The inside test is CGAL's (surface_inside_test.hpp) on one
/// corner of the part against each other part.
std::size_t remove_parts_inside_others(Mesh& mesh) {
  std::size_t count = 0;
  const std::vector<std::size_t> component = vertex_components(mesh, count);
  if (count < 2) return 0;
  std::vector<TriangleSurface> parts(count);
  std::vector<int> index(mesh.num_vertices(), -1);
  for (const auto v : mesh.vertices()) {
    if (mesh.is_isolated(v)) continue;
    TriangleSurface& part = parts[component[v.idx()]];
    index[v.idx()] = static_cast<int>(part.vertices.size());
    const Point& x = mesh.point(v);
    part.vertices.emplace_back(x.x(), x.y(), x.z());
  }
  for (const auto f : mesh.faces()) {
    std::array<int, 3> triangle{};
    int corner = 0;
    for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      triangle[corner++] = index[v.idx()];
    parts[component[mesh.target(mesh.halfedge(f)).idx()]].triangles.push_back(triangle);
  }
  std::vector<char> inside(count, 0);
  for (std::size_t r = 0; r < count; ++r) {
    if (parts[r].triangles.empty() || enclosed_volume(parts[r]) <= 0.0) continue;
    const SurfaceInsideTest test(parts[r]);
    for (std::size_t c = 0; c < count; ++c)
      if (c != r && !inside[c] && !parts[c].triangles.empty() && enclosed_volume(parts[c]) > 0.0 &&
          test.classify(std::span(parts[c].vertices.data(), 1))[0] != 0)
        inside[c] = 1;
  }
  std::size_t removed = 0;
  for (std::size_t c = 0; c < count; ++c)
    removed += inside[c];
  if (removed == 0) return 0;
  std::vector<Mesh::Face_index> faces;
  for (const auto f : mesh.faces())
    if (inside[component[mesh.target(mesh.halfedge(f)).idx()]]) faces.push_back(f);
  for (const auto f : faces)
    CGAL::Euler::remove_face(mesh.halfedge(f), mesh);
  mesh.collect_garbage();
  return removed;
}

/// The parts of a surface moved apart so that where they touch (faces in one plane, an edge or a
/// corner on a face) they cross in general position, or no longer meet, which CGAL 5.5's
/// autorefinement handles (cgal::degenerate_crossings). Part c > 0 (the connected components in
/// the order of their first vertex) is moved by c * step along one of a few fixed directions,
/// none in a coordinate plane; step is 1e-6 of the surface's bounding-box diagonal, so that the
/// volume changes by about 1e-6 of itself. The moved surface, with the largest move, or nothing
/// when the surface is one part or no direction tried puts every crossing in general position.
struct MovedParts {
  Mesh mesh;
  std::size_t parts = 0;      ///< how many parts moved
  double largest_move = 0.0;  ///< in the file's units
};
std::optional<MovedParts> move_touching_parts(const Mesh& mesh) {
  std::size_t count = 0;
  const std::vector<std::size_t> component = vertex_components(mesh, count);
  if (count < 2) return std::nullopt;
  CGAL::Bbox_3 box;
  for (const auto v : mesh.vertices())
    box += mesh.point(v).bbox();
  const double diagonal =
      std::hypot(box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin());
  const double step = 1e-6 * diagonal;
  // Directions whose components are independent irrationals, so that no plane of an
  // axis-aligned or simple rational part stays parallel to the move.
  const std::array<std::array<double, 3>, 3> directions{{{1.0, std::sqrt(2.0), std::sqrt(3.0)},
                                                         {std::sqrt(5.0), -1.0, std::sqrt(7.0)},
                                                         {-std::sqrt(3.0), std::sqrt(11.0), 1.0}}};
  for (const auto& d : directions) {
    const double norm = std::hypot(d[0], d[1], d[2]);
    MovedParts moved{mesh, count - 1, 0.0};
    for (const auto v : moved.mesh.vertices()) {
      const double shift = static_cast<double>(component[v.idx()]) * step / norm;
      const Point& x = moved.mesh.point(v);
      moved.mesh.point(v) = Point(x.x() + shift * d[0], x.y() + shift * d[1], x.z() + shift * d[2]);
    }
    moved.largest_move = static_cast<double>(count - 1) * step;
    if (cgal::degenerate_crossings(moved.mesh, cgal::self_intersecting_faces(moved.mesh)).empty())
      return moved;
  }
  return std::nullopt;
}

/// The source id of a face that autorefinement made (no face of the file).
constexpr std::size_t kNewFace = kMeshFaultNewFace;

/// The triangle mesh as polygons on vertex indices, each face with its source id, for the
/// topology checks (triangle_mesh_check.hpp).
IndexedPolygons mesh_polygons(const Mesh& mesh,
                              const Mesh::Property_map<Mesh::Face_index, std::size_t>& source) {
  IndexedPolygons polygons;
  std::vector<std::size_t> index(mesh.num_vertices(), 0);
  for (const auto v : mesh.vertices()) {
    index[v.idx()] = polygons.points.size();
    const Point& p = mesh.point(v);
    polygons.points.emplace_back(p.x(), p.y(), p.z());
  }
  for (const auto f : mesh.faces()) {
    std::vector<std::size_t>& face = polygons.faces.emplace_back();
    for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      face.push_back(index[v.idx()]);
    polygons.face_ids.push_back(source[f]);
  }
  return polygons;
}

/// The pairs of crossing faces that are not in general position (cgal::degenerate_crossings), as
/// a fault naming file face ids (count 0 when every crossing is in general position); `crossing`
/// are the mesh's crossing faces, cgal::self_intersecting_faces(mesh).
MeshFault degenerate_crossing_fault(
    const Mesh& mesh, const Mesh::Property_map<Mesh::Face_index, std::size_t>& source,
    const std::vector<std::pair<std::size_t, std::size_t>>& crossing) {
  MeshFault fault{"degenerate self-intersections",
                  "pairs of crossing faces where a corner of one lies in the other's plane (faces "
                  "overlapping in one plane, an edge or a corner on a face), which autorefinement "
                  "(CGAL 5.5) does not handle",
                  0,
                  {},
                  {}};
  const auto pairs = cgal::degenerate_crossings(mesh, crossing);
  fault.count = pairs.size();
  for (const auto& [f, g] : pairs)
    for (const std::size_t k : {f, g}) {
      const Mesh::Face_index face(static_cast<Mesh::size_type>(k));
      if (fault.faces.size() >= kMeshFaultFaces) break;
      if (std::find(fault.faces.begin(), fault.faces.end(), source[face]) != fault.faces.end())
        continue;
      fault.faces.push_back(source[face]);
      fault.positions.push_back(face_centroid(mesh, face));
    }
  return fault;
}

/// Refuses the mesh a repair step made (`step`: "the removal of faces of no area",
/// "autorefinement") unless it is still a closed, manifold, consistently oriented surface
/// without faces of no area or flat components: CGAL's repair functions assume it of their input
/// and do not promise it of their output.
void check_repaired(const std::filesystem::path& file, const std::string& format, const Mesh& mesh,
                    const Mesh::Property_map<Mesh::Face_index, std::size_t>& source,
                    const std::string& step) {
  const std::string tail = " (left after " + step + ": cannot be repaired)";
  if (const TopologyCheck topology = check_topology(mesh_polygons(mesh, source));
      !topology.faults.empty())
    refuse(file, format, topology.faults, tail);
  if (const MeshFault flat = flat_face_fault(mesh, source); flat.count > 0)
    refuse(file, format, {flat}, tail);
  if (const MeshFault flat = flat_component_fault(mesh, source); flat.count > 0)
    refuse(file, format, {flat}, tail);
}

const char* const kRepairHint = "; shard fill --repair (case file: repair = true) repairs it";

}  // namespace

TriangleSurface read_triangle_mesh_file(const std::filesystem::path& file, bool repair,
                                        MeshRepairReport* report) {
  PolygonSoup soup = read_polygon_soup(file);
  const std::string& format = soup.format;
  MeshRepairReport changes;

  // STL stores each triangle's corners separately: merge them, then drop the faces that have no
  // three distinct corners and faces repeated; each face keeps its file id for messages.
  changes.merged_points = PMP::merge_duplicate_points_in_polygon_soup(soup.points, soup.faces);
  IndexedPolygons polygons;
  polygons.points.reserve(soup.points.size());
  for (const Point& p : soup.points)
    polygons.points.emplace_back(p.x(), p.y(), p.z());
  polygons.faces = std::move(soup.faces);
  polygons.face_ids.resize(polygons.faces.size());
  std::iota(polygons.face_ids.begin(), polygons.face_ids.end(), std::size_t{0});
  const PolygonCleaning cleaning = clean_polygons(polygons, repair);
  changes.degenerate_faces = cleaning.degenerate_faces;
  changes.duplicate_faces = cleaning.duplicate_faces;
  changes.shared_faces = cleaning.shared_faces;
  if (polygons.faces.empty())
    throw GeometryError(file, format + " holds only degenerate faces (no area)");

  // Topology: closed, manifold, consistently oriented. The repair separates sheets that meet at
  // an edge or a point (CGAL's orient_polygon_soup duplicates their points) and turns the faces
  // against their neighbours; a hole or a non-orientable surface cannot be repaired.
  TopologyCheck topology = check_topology(polygons);
  if (!topology.faults.empty() && !repair)
    refuse(file, format, topology.faults, repairable(topology) ? kRepairHint : "");
  if (!topology.faults.empty()) {
    if (!repairable(topology))
      refuse(file, format, topology.faults, " (cannot be repaired: holes are not filled)");
    std::vector<Point> points;
    points.reserve(polygons.points.size());
    for (const Vec<3>& x : polygons.points)
      points.emplace_back(x[0], x[1], x[2]);
    if (!topology.faces_to_flip.empty()) {
      for (const std::size_t k : topology.faces_to_flip)
        std::reverse(polygons.faces[k].begin(), polygons.faces[k].end());
      changes.reoriented_faces = topology.faces_to_flip.size();
    }
    const std::size_t before = points.size();
    PMP::orient_polygon_soup(points, polygons.faces);
    changes.split_vertices = points.size() - before;
    polygons.points.clear();
    for (const Point& p : points)
      polygons.points.emplace_back(p.x(), p.y(), p.z());
    topology = check_topology(polygons);
    if (!topology.faults.empty())
      refuse(file, format, topology.faults, " (left after the repair: cannot be repaired)");
  }

  // Polygons cut into triangles by our own ear clipping (CGAL 5.5's triangulation of a face has
  // preconditions a Release build does not check: fuzz_mesh_obj). A diagonal can only break the
  // topology checked above by joining two corners that an edge of another face already joins:
  // checked again on the triangles, naming the file's faces.
  triangulate_polygons(file, format, polygons);
  if (const TopologyCheck triangles = check_topology(polygons); !triangles.faults.empty())
    refuse(file, format, triangles.faults, " (once its polygons are triangulated)");

  Mesh mesh;
  {
    std::vector<Point> points;
    points.reserve(polygons.points.size());
    for (const Vec<3>& x : polygons.points)
      points.emplace_back(x[0], x[1], x[2]);
    PMP::polygon_soup_to_polygon_mesh(points, polygons.faces, mesh);
  }
  auto source = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:source", kNewFace).first;
  for (const auto f : mesh.faces())
    source[f] = polygons.face_ids[f.idx()];
  if (repair && flat_face_fault(mesh, source).count > 0) {
    try {
      changes.flat_faces = cgal::remove_flat_faces(mesh);
    } catch (const std::exception& failure) {  // CGAL's assertions, where compiled in
      throw GeometryError(file, format +
                                    " has faces of no area that the repair could not "
                                    "remove: " +
                                    failure.what());
    }
    if (mesh.number_of_faces() == 0)
      throw GeometryError(file,
                          format + " holds only faces of no area (the repair removed them all)");
    check_repaired(file, format, mesh, source, "the removal of faces of no area");
  }
  // A face of no area is a self-intersection to CGAL (self_intersections reports it paired with
  // itself), and its orientation of the surface below assumes there is none: it failed an
  // assertion in a Debug build (fuzz_mesh_ply) and decides on a collinear projection in Release.
  if (const MeshFault flat = flat_face_fault(mesh, source); flat.count > 0)
    refuse(file, format, {flat},
           repair ? " (left after the repair: cannot be repaired)" : kRepairHint);
  // A component in one plane (a flattened solid) fails assertions of CGAL's autorefinement and
  // orientation, which assume that each component bounds some volume.
  if (const MeshFault flat = flat_component_fault(mesh, source); flat.count > 0)
    refuse(file, format, {flat}, "");

  // Crossing faces: a ray-parity inside test leaves their overlap hollow, and the divergence
  // theorem counts it twice.
  const auto crossing_pairs = cgal::self_intersecting_faces(mesh);
  const MeshFault crossing = self_intersection_fault(mesh, source, crossing_pairs);
  if (crossing.count > 0) {
    if (!repair) refuse(file, format, {crossing}, kRepairHint);
    changes.self_intersections = crossing.count;
    changes.turned_parts = turn_crossing_parts_outward(mesh, crossing_pairs);
    // CGAL 5.5's autorefinement fails on contacts that are not crossings in general position
    // (faces in one plane, a corner or an edge on another face): the parts are moved apart by a
    // millionth of the size first, and a surface that is one part, or whose parts still touch so,
    // is refused before autorefinement is called.
    if (const MeshFault contact = degenerate_crossing_fault(mesh, source, crossing_pairs);
        contact.count > 0) {
      std::optional<MovedParts> moved = move_touching_parts(mesh);
      if (!moved)
        refuse(file, format, {contact},
               " (cannot be repaired: move or scale one of the parts by a small amount so that "
               "they cross)");
      mesh = std::move(moved->mesh);
      source = mesh.property_map<Mesh::Face_index, std::size_t>("f:source").first;
      changes.moved_parts = moved->parts;
      changes.largest_move = moved->largest_move;
    }
    bool removed = false;
    try {
      removed = cgal::autorefine_self_intersections(mesh);
    } catch (const std::runtime_error& failure) {
      refuse(file, format, {crossing},
             std::string(" (cannot be repaired: ") + failure.what() + ")");
    }
    if (!removed)
      refuse(file, format, {crossing},
             " (cannot be repaired: autorefinement could not remove every intersection)");
    mesh.collect_garbage();
    const MeshFault left =
        self_intersection_fault(mesh, source, cgal::self_intersecting_faces(mesh));
    if (left.count > 0)
      refuse(file, format, {left}, " (left after autorefinement: cannot be repaired)");
    check_repaired(file, format, mesh, source, "autorefinement");
    if (changes.moved_parts > 0) changes.absorbed_parts = remove_parts_inside_others(mesh);
  }
  changes.faces_after = mesh.number_of_faces();
  if (report) *report = changes;
  // Each connected component outward, or inward when it bounds a cavity of another.
  PMP::orient_to_bound_a_volume(mesh);

  TriangleSurface surface;
  surface.vertices.reserve(mesh.number_of_vertices());
  std::vector<int> index(mesh.num_vertices(), -1);
  for (const auto v : mesh.vertices()) {
    index[v.idx()] = static_cast<int>(surface.vertices.size());
    const Point& p = mesh.point(v);
    surface.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  surface.triangles.reserve(mesh.number_of_faces());
  for (const auto f : mesh.faces()) {
    std::array<int, 3> triangle{};
    int corner = 0;
    for (const auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      triangle[corner++] = index[v.idx()];
    surface.triangles.push_back(triangle);
  }
  const double volume = enclosed_volume(surface);
  if (volume == 0.0) throw GeometryError(file, format + " encloses no volume");
  if (volume < 0.0) reverse_orientation(surface);
  return surface;
}

TriangleSurface read_open_triangle_mesh_file(const std::filesystem::path& file) {
  PolygonSoup soup = read_polygon_soup(file);
  // STL stores each triangle's corners separately: one vertex per position. Faces are kept as
  // they are (degenerate ones too: the rigid surface names them).
  PMP::merge_duplicate_points_in_polygon_soup(soup.points, soup.faces);
  TriangleSurface surface;
  surface.vertices.reserve(soup.points.size());
  for (const Point& p : soup.points)
    surface.vertices.emplace_back(p.x(), p.y(), p.z());
  for (std::size_t k = 0; k < soup.faces.size(); ++k) {
    const auto& face = soup.faces[k];
    if (face.size() < 3)
      throw GeometryError(file, soup.format + " face " + std::to_string(k) + " has " +
                                    std::to_string(face.size()) + " vertices: not a polygon");
    if (face.size() == 3) {
      surface.triangles.push_back(
          {static_cast<int>(face[0]), static_cast<int>(face[1]), static_cast<int>(face[2])});
      continue;
    }
    // A polygon of more vertices: cut into triangles inside its boundary (polygon_triangulation
    // .hpp), so that a polygon that is not convex is split correctly. One that repeats a vertex,
    // crosses itself or has no normal is refused (CGAL's triangulation of such a polygon failed
    // assertions, or in a Release build linked null halfedges: fuzz_mesh_obj, _off).
    std::vector<Vec<3>> corners;
    corners.reserve(face.size());
    for (const std::size_t v : face)
      corners.push_back(surface.vertices[v]);
    try {
      for (const auto& t : triangulate_polygon(corners, k))
        surface.triangles.push_back({static_cast<int>(face[t[0]]), static_cast<int>(face[t[1]]),
                                     static_cast<int>(face[t[2]])});
    } catch (const PolygonTriangulationError& error) {
      throw GeometryError(file, soup.format + " " + error.what());
    }
  }
  return surface;
}

}  // namespace shard
