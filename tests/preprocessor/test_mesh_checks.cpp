// The mesh checks of STL/OBJ/OFF/PLY bodies (docs/preprocessor.md, "Mesh checks"): each fault --
// self-intersection, hole, face turned against its neighbours, non-manifold edge and vertex -- is
// refused naming the check, the count and the faces (file ids, centroids); the repair mends what
// it can (orientation, crossing solids), says what it changed, and the repaired shape has the
// volume of the intended solid; what it cannot mend (holes, solids touching along an edge or at
// a corner) is still refused, saying so.

#include <gtest/gtest.h>

#include <string>

#include "geometry_test_support.hpp"
#include "shard/preprocessor/geometry.hpp"
#include "shard/preprocessor/geometry_error.hpp"
#include "shard/preprocessor/shape_fill.hpp"
#include "shard/preprocessor/triangle_mesh_check.hpp"

namespace shard {
namespace {

using test::ScratchDirectory;

/// The surfaces' triangles as one surface (its vertices not merged: the reader merges them).
TriangleSurface join(const TriangleSurface& a, const TriangleSurface& b) {
  TriangleSurface s = a;
  const int offset = static_cast<int>(s.vertices.size());
  s.vertices.insert(s.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto t : b.triangles) {
    for (int& v : t)
      v += offset;
    s.triangles.push_back(t);
  }
  return s;
}

/// The problem load_geometry refuses file with ("" when it accepts it).
std::string refusal(const std::filesystem::path& file, bool repair = false) {
  GeometryOptions options;
  options.repair = repair;
  try {
    load_geometry(file, options);
  } catch (const GeometryError& error) {
    EXPECT_EQ(error.file(), file);
    return error.problem();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

Geometry repaired(const std::filesystem::path& file) {
  GeometryOptions options;
  options.repair = true;
  return load_geometry(file, options);
}

TEST(MeshChecks, RefusesTwoOverlappingBoxesAndAutorefinesThemIntoTheirUnion) {
  ScratchDirectory dir;
  // [0,1]^3 and [0.5,1.5]^3 as one STL: the second box's faces cross the first's.
  const TriangleSurface boxes = join(test::box_surface({0, 0, 0}, {1, 1, 1}),
                                     test::box_surface({0.5, 0.5, 0.5}, {1.5, 1.5, 1.5}));
  test::write_text(dir / "overlap.stl", test::stl_text(boxes));
  const std::string problem = refusal(dir / "overlap.stl");
  EXPECT_TRUE(contains(problem, "STL has ")) << problem;
  EXPECT_TRUE(contains(problem,
                       " self-intersections: pairs of faces cross, so the overlap would "
                       "be left hollow (faces "))
      << problem;
  EXPECT_TRUE(contains(problem, "shard fill --repair (case file: repair = true) repairs it"))
      << problem;
  // Face ids are the file's (0..23), each followed by its centroid.
  EXPECT_TRUE(contains(problem, " at (")) << problem;

  const Geometry geometry = repaired(dir / "overlap.stl");
  // The union: 1 + 1 - 0.5^3, exact for the autorefined surface (the sum, 2, without repair).
  EXPECT_NEAR(geometry.volume, 1.875, 1e-12);
  EXPECT_GT(geometry.repair.self_intersections, 0u);
  EXPECT_TRUE(contains(geometry.repair.summary(), "resolved by autorefinement"));
  // The lattice fill now fills the overlap: 0.05 divides every side, so the lattice volume is
  // the union's exactly (each point of the union inside, none hollow).
  const ShapeFill fill = fill_shape(geometry, FillMethod::lattice, 0.05);
  EXPECT_NEAR(fill.raw_volume, 1.875, 1e-9);
}

TEST(MeshChecks, RefusesAHoleNamingItsFacesEvenWhenRepairing) {
  ScratchDirectory dir;
  TriangleSurface box = test::box_surface({0, 0, 0}, {1, 1, 1});
  box.triangles.erase(box.triangles.begin() + 2, box.triangles.begin() + 4);  // face z = 1
  test::write_text(dir / "open.stl", test::stl_text(box));
  const std::string problem = refusal(dir / "open.stl");
  EXPECT_TRUE(contains(problem, "STL has 4 boundary edges: not a closed surface (faces "))
      << problem;
  EXPECT_FALSE(contains(problem, "--repair")) << "a hole is not repairable: " << problem;
  const std::string repair = refusal(dir / "open.stl", true);
  EXPECT_TRUE(contains(repair, "STL has 4 boundary edges")) << repair;
  EXPECT_TRUE(contains(repair, "cannot be repaired")) << repair;
}

TEST(MeshChecks, RefusesAFlippedFaceAndRepairReorientsIt) {
  ScratchDirectory dir;
  TriangleSurface box = test::box_surface({0, 0, 0}, {1, 1, 1});
  std::swap(box.triangles[5][1], box.triangles[5][2]);  // face 5 turned inwards
  test::write_text(dir / "flipped.stl", test::stl_text(box));
  const std::string problem = refusal(dir / "flipped.stl");
  const Vec<3> c = (box.vertices[box.triangles[5][0]] + box.vertices[box.triangles[5][1]] +
                    box.vertices[box.triangles[5][2]]) /
                   3.0;
  std::ostringstream at;
  at.precision(6);
  at << "(face 5 at (" << c[0] << ", " << c[1] << ", " << c[2] << "))";
  EXPECT_EQ(problem,
            "STL has 1 inconsistently oriented face: faces turned against their neighbours " +
                at.str() + "; shard fill --repair (case file: repair = true) repairs it");
  const Geometry geometry = repaired(dir / "flipped.stl");
  EXPECT_NEAR(geometry.volume, 1.0, 1e-12);
  EXPECT_EQ(geometry.repair.reoriented_faces, 1u);
  EXPECT_EQ(geometry.repair.faces_after, 12u);
  EXPECT_EQ(geometry.repair.summary(), "1 face reoriented");
}

TEST(MeshChecks, RefusesANonManifoldEdgeAndRepairsItIntoTheTwoSolids) {
  ScratchDirectory dir;
  // Two boxes that share the edge x = y = 1, 0 <= z <= 1: four faces on it.
  const TriangleSurface boxes =
      join(test::box_surface({0, 0, 0}, {1, 1, 1}), test::box_surface({1, 1, 0}, {2, 2, 1}));
  test::write_text(dir / "edge.stl", test::stl_text(boxes));
  const std::string problem = refusal(dir / "edge.stl");
  EXPECT_TRUE(
      contains(problem, "STL has 1 non-manifold edge: shared by more than two faces (faces "))
      << problem;
  // Separated at the edge, the two solids still touch along it, which autorefinement (CGAL 5.5)
  // does not handle; the repair moves the second apart by 1e-6 of the size, so that they no
  // longer touch, and says so. The volume is the two boxes' to the move's order.
  const Geometry geometry = repaired(dir / "edge.stl");
  EXPECT_NEAR(geometry.volume, 2.0, 1e-5);
  EXPECT_EQ(geometry.repair.moved_parts, 1u);
  EXPECT_TRUE(contains(geometry.repair.summary(), "1 part moved by up to "))
      << geometry.repair.summary();
}

TEST(MeshChecks, RefusesANonManifoldVertexAndRepairsItIntoTheTwoSolids) {
  ScratchDirectory dir;
  // Two boxes touching at the corner (1, 1, 1) only.
  const TriangleSurface boxes =
      join(test::box_surface({0, 0, 0}, {1, 1, 1}), test::box_surface({1, 1, 1}, {2, 2, 2}));
  test::write_text(dir / "corner.off", [&] {
    std::string text = "OFF\n" + std::to_string(boxes.vertices.size()) + " " +
                       std::to_string(boxes.triangles.size()) + " 0\n";
    for (const Vec<3>& x : boxes.vertices)
      text += std::to_string(x[0]) + " " + std::to_string(x[1]) + " " + std::to_string(x[2]) + "\n";
    for (const auto& t : boxes.triangles)
      text += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " +
              std::to_string(t[2]) + "\n";
    return text;
  }());
  const std::string problem = refusal(dir / "corner.off");
  EXPECT_TRUE(contains(problem,
                       "OFF has 1 non-manifold vertex: separate sheets of faces meet at "
                       "a point (faces "))
      << problem;
  // Separated at the corner, and moved apart by 1e-6 of the size, as the edge above.
  const Geometry geometry = repaired(dir / "corner.off");
  EXPECT_NEAR(geometry.volume, 2.0, 1e-5);
  EXPECT_EQ(geometry.repair.moved_parts, 1u);
}

TEST(MeshChecks, RepairOfASoundMeshChangesNothing) {
  ScratchDirectory dir;
  test::write_text(dir / "box.stl", test::stl_text(test::box_surface({0, 0, 0}, {1, 2, 3})));
  const Geometry geometry = repaired(dir / "box.stl");
  EXPECT_NEAR(geometry.volume, 6.0, 1e-12);
  EXPECT_EQ(geometry.repair.summary(), "nothing to repair");
  EXPECT_EQ(geometry.repair.faces_after, 12u);
}

TEST(MeshChecks, CleaningDropsDegenerateAndRepeatedFacesAndUnusedPoints) {
  IndexedPolygons p;
  p.points = {Vec<3>(0, 0, 0), Vec<3>(1, 0, 0), Vec<3>(0, 1, 0), Vec<3>(5, 5, 5)};
  p.faces = {{0, 1, 2}, {0, 0, 1}, {2, 1, 0}, {1, 2, 2, 1}};
  p.face_ids = {0, 1, 2, 3};
  const PolygonCleaning cleaning = clean_polygons(p);
  EXPECT_EQ(cleaning.degenerate_faces, 2u);
  EXPECT_EQ(cleaning.duplicate_faces, 1u);
  EXPECT_EQ(cleaning.unused_points, 1u);
  ASSERT_EQ(p.faces.size(), 1u);
  EXPECT_EQ(p.face_ids, std::vector<std::size_t>{0});
  EXPECT_EQ(p.points.size(), 3u);
  // One triangle alone: three boundary edges, one face listed once.
  const TopologyCheck check = check_topology(p);
  ASSERT_EQ(check.faults.size(), 1u);
  EXPECT_EQ(check.faults[0].check, "boundary edges");
  EXPECT_EQ(check.faults[0].count, 3u);
  EXPECT_EQ(check.faults[0].faces, std::vector<std::size_t>{0});
}

}  // namespace
}  // namespace shard
