// Geometry import: each file kind read through its library, and every kind of bad file refused
// with a GeometryError that names the file and the problem, without a crash.

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "geometry_test_support.hpp"
#include "shard/preprocessor/geometry.hpp"
#include "shard/preprocessor/geometry_error.hpp"
#include "shard/preprocessor/triangle_mesh_reader.hpp"

namespace shard {
namespace {

using test::ScratchDirectory;

/// The problem load_geometry reports for file ("" when it accepts the file).
std::string refusal(const std::filesystem::path& file, GeometryOptions options = {}) {
  try {
    load_geometry(file, options);
  } catch (const GeometryError& error) {
    EXPECT_EQ(error.file(), file);
    EXPECT_EQ(std::string(error.what()), file.string() + ": " + error.problem());
    return error.problem();
  }
  return "";
}

/// The problem load_planar_shape reports for file ("" when it accepts the file).
std::string refusal_2d(const std::filesystem::path& file) {
  try {
    load_planar_shape(file, {});
  } catch (const GeometryError& error) {
    return error.problem();
  }
  return "";
}

TEST(GeometryImport, ReadsAClosedStlBox) {
  ScratchDirectory dir;
  test::write_text(dir / "box.stl", test::stl_text(test::box_surface({0, 0, 0}, {1, 2, 3})));
  const Geometry g = load_geometry(dir / "box.stl", {});
  EXPECT_EQ(g.volume_source, VolumeSource::surface);
  EXPECT_NEAR(g.volume, 6.0, 1e-12);
  EXPECT_EQ(g.surface.vertices.size(), 8u) << "duplicate STL corners merged";
  EXPECT_FALSE(g.mesh.has_value());
}

TEST(GeometryImport, OrientsAnInwardStlOutwards) {
  ScratchDirectory dir;
  TriangleSurface box = test::box_surface({0, 0, 0}, {1, 1, 1});
  reverse_orientation(box);
  test::write_text(dir / "inward.stl", test::stl_text(box));
  EXPECT_NEAR(load_geometry(dir / "inward.stl", {}).volume, 1.0, 1e-12);
}

TEST(GeometryImport, ScaleAppliesToTheVolume) {
  ScratchDirectory dir;
  test::write_text(dir / "mm.stl", test::stl_text(test::box_surface({0, 0, 0}, {10, 20, 30})));
  GeometryOptions options;
  options.placement.scale = 0.001;  // millimetres
  const Geometry g = load_geometry(dir / "mm.stl", options);
  EXPECT_NEAR(g.volume, 6e-6, 1e-18);
  EXPECT_NEAR(bounding_box(g.surface)[1][2], 0.03, 1e-15);
}

TEST(GeometryImport, ReadsOffAndObj) {
  ScratchDirectory dir;
  const TriangleSurface box = test::box_surface({0, 0, 0}, {2, 1, 1});
  std::string off = "OFF\n8 12 0\n", obj;
  for (const Vec<3>& x : box.vertices) {
    const std::string xyz =
        std::to_string(x[0]) + " " + std::to_string(x[1]) + " " + std::to_string(x[2]) + "\n";
    off += xyz;
    obj += "v " + xyz;
  }
  for (const auto& t : box.triangles) {
    off += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) +
           "\n";
    obj += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " +
           std::to_string(t[2] + 1) + "\n";
  }
  test::write_text(dir / "box.off", off);
  test::write_text(dir / "box.obj", obj);
  EXPECT_NEAR(load_geometry(dir / "box.off", {}).volume, 2.0, 1e-12);
  EXPECT_NEAR(load_geometry(dir / "box.obj", {}).volume, 2.0, 1e-12);
}

TEST(GeometryImport, StepSolidGivesItsExactVolume) {
  ScratchDirectory dir;
  test::write_with_gmsh(dir / "sphere.step", [] { gmsh::model::occ::addSphere(0, 0, 0, 2.0); });
  GeometryOptions options;
  options.mesh_size = 0.5;
  const Geometry g = load_geometry(dir / "sphere.step", options);
  EXPECT_EQ(g.volume_source, VolumeSource::cad);
  EXPECT_NEAR(g.volume, 4.0 / 3.0 * std::numbers::pi * 8.0, 1e-6 * g.volume);
  EXPECT_FALSE(g.surface.triangles.empty());
  // The tessellated surface is inscribed: it encloses a little less than the exact solid.
  const double tessellated = enclosed_volume(g.surface);
  EXPECT_LT(std::abs(tessellated), g.volume);
  EXPECT_GT(std::abs(tessellated), 0.95 * g.volume);
}

TEST(GeometryImport, BrepWithVolumeMesh) {
  ScratchDirectory dir;
  test::write_with_gmsh(dir / "box.brep", [] { gmsh::model::occ::addBox(0, 0, 0, 1, 2, 3); });
  GeometryOptions options;
  options.mesh_size = 0.5;
  options.volume_mesh = true;
  const Geometry g = load_geometry(dir / "box.brep", options);
  ASSERT_TRUE(g.mesh.has_value());
  EXPECT_GT(g.mesh->tetrahedra.size(), 50u);
  EXPECT_NEAR(mesh_volume(*g.mesh), 6.0, 1e-9) << "flat faces: the tets fill the box exactly";
  EXPECT_NEAR(enclosed_volume(g.surface), 6.0, 1e-9);
}

TEST(GeometryImport, RefusesAMeshSizeThatWouldExhaustTheMemory) {
  ScratchDirectory dir;
  test::write_with_gmsh(dir / "box.step", [] { gmsh::model::occ::addBox(0, 0, 0, 1, 1, 1); });
  GeometryOptions options;
  options.spacing = 1e-4;  // a spacing in the wrong unit: 8.5e12 tetrahedra
  options.volume_mesh = true;
  EXPECT_NE(refusal(dir / "box.step", options).find("more than this build meshes at once"),
            std::string::npos);
  // A surface mesh for the inside test is kept at 1/100 of the diagonal whatever the spacing.
  options.volume_mesh = false;
  const Geometry g = load_geometry(dir / "box.step", options);
  EXPECT_LT(g.surface.triangles.size(), 200000u);
}

TEST(GeometryImport, GeoScriptsWithEitherKernel) {
  ScratchDirectory dir;
  // Gmsh's built-in kernel: a unit cube extruded from a point; no CAD volume, so the volume is
  // that of the tetrahedral mesh Gmsh makes (exact for flat faces).
  test::write_text(dir / "cube.geo",
                   "Point(1) = {0, 0, 0, 0.25};\n"
                   "l[] = Extrude {1, 0, 0} { Point{1}; };\n"
                   "s[] = Extrude {0, 1, 0} { Curve{l[1]}; };\n"
                   "v[] = Extrude {0, 0, 1} { Surface{s[1]}; };\n");
  const Geometry cube = load_geometry(dir / "cube.geo", {});
  EXPECT_EQ(cube.volume_source, VolumeSource::volume_mesh);
  EXPECT_NEAR(cube.volume, 1.0, 1e-12);
  // The OpenCASCADE kernel: the exact volume of the solid.
  test::write_text(dir / "ball.geo", "SetFactory(\"OpenCASCADE\");\nSphere(1) = {0, 0, 0, 1};\n");
  GeometryOptions options;
  options.spacing = 0.2;
  const Geometry ball = load_geometry(dir / "ball.geo", options);
  EXPECT_EQ(ball.volume_source, VolumeSource::cad);
  EXPECT_NEAR(ball.volume, 4.0 / 3.0 * std::numbers::pi, 1e-9);
  // A script with an error is refused with Gmsh's reason.
  test::write_text(dir / "broken.geo", "Point(1) = {0, 0;\n");
  EXPECT_NE(refusal(dir / "broken.geo").find("Gmsh cannot read it"), std::string::npos);
}

TEST(GeometryImport, RefusesAMissingFile) {
  ScratchDirectory dir;
  EXPECT_EQ(refusal(dir / "nothere.stl"), "no such file");
  EXPECT_EQ(refusal(dir / "nothere.step"), "no such file");
}

TEST(GeometryImport, RefusesAnUnknownExtension) {
  ScratchDirectory dir;
  test::write_text(dir / "part.xyz", "1 2 3\n");
  EXPECT_NE(refusal(dir / "part.xyz").find("unknown geometry file type '.xyz'"), std::string::npos);
}

TEST(GeometryImport, RefusesAnOpenStlNamingItsBoundaryEdges) {
  ScratchDirectory dir;
  TriangleSurface box = test::box_surface({0, 0, 0}, {1, 1, 1});
  box.triangles.resize(10);  // one face (two triangles) missing: a hole with 4 boundary edges
  test::write_text(dir / "open.stl", test::stl_text(box));
  EXPECT_EQ(refusal(dir / "open.stl"),
            "STL has 4 boundary edges: not a closed surface (faces 1 at (0.666667, 0.333333, "
            "0), 2 at (0.666667, 0.333333, 1), 4 at (0.666667, 0, 0.333333), 7 at (0.666667, 1, "
            "0.333333))");
}

TEST(GeometryImport, RefusesATruncatedStl) {
  ScratchDirectory dir;
  const std::string text = test::stl_text(test::box_surface({0, 0, 0}, {1, 1, 1}));
  test::write_text(dir / "truncated.stl", text.substr(0, text.size() / 2));
  const std::string problem = refusal(dir / "truncated.stl");
  EXPECT_FALSE(problem.empty());
  EXPECT_NE(problem.find("STL"), std::string::npos) << problem;
}

TEST(GeometryImport, RefusesBinaryGarbage) {
  ScratchDirectory dir;
  std::mt19937 random(12345);
  for (const char* name : {"garbage.stl", "garbage.ply", "garbage.off", "garbage.obj",
                           "garbage.step", "garbage.msh"}) {
    std::string bytes(3000, '\0');
    for (char& c : bytes)
      c = static_cast<char>(random() & 0xff);
    test::write_text(dir / name, bytes);
    EXPECT_FALSE(refusal(dir / name).empty()) << name;
  }
}

TEST(GeometryImport, RefusesAnEmptyFile) {
  ScratchDirectory dir;
  test::write_text(dir / "empty.stl", "");
  EXPECT_EQ(refusal(dir / "empty.stl"), "the file is empty");
}

TEST(GeometryImport, RefusesA2DMeshForA3DBody) {
  ScratchDirectory dir;
  test::write_with_gmsh(
      dir / "plate2d.msh", [] { gmsh::model::occ::addRectangle(0, 0, 0, 1, 1); }, 2);
  const std::string problem = refusal(dir / "plate2d.msh");
  EXPECT_NE(problem.find("holds a 2D mesh"), std::string::npos) << problem;
  EXPECT_NE(problem.find("a 3D body needs a volume mesh"), std::string::npos) << problem;
}

TEST(GeometryImport, RefusesAVolumeMeshOfPrisms) {
  ScratchDirectory dir;
  test::write_with_gmsh(
      dir / "wedges.msh",
      [] {
        const int square = gmsh::model::occ::addRectangle(0, 0, 0, 1, 1);
        gmsh::vectorpair out;
        gmsh::model::occ::extrude({{2, square}}, 0, 0, 0.5, out, {2}, {}, true);
      },
      3);
  const std::string problem = refusal(dir / "wedges.msh");
  EXPECT_NE(problem.find("the volume mesh has elements other than tetrahedra and hexahedra ("),
            std::string::npos)
      << problem;
  EXPECT_NE(problem.find("'Prism 6'"), std::string::npos) << problem;
}

TEST(GeometryImport, AreaMeshForPlaneStrain) {
  ScratchDirectory dir;
  test::write_with_gmsh(
      dir / "square.msh", [] { gmsh::model::occ::addRectangle(0, 0, 0, 2, 1); }, 2);
  GeometryOptions options;
  options.placement.scale = 0.5;
  options.placement.translate = {1.0, 0.0, 0.0};
  const PlanarShape shape = load_planar_shape(dir / "square.msh", options);
  EXPECT_EQ(shape.area_source, VolumeSource::volume_mesh);
  EXPECT_NEAR(shape.area, 0.5, 1e-12);
  double area = 0.0;
  for (const AreaMoments& m : cell_moments(shape.mesh))
    area += std::abs(m.area);
  EXPECT_NEAR(area, 0.5, 1e-12);
  // A face out of the x-y plane is refused.
  test::write_with_gmsh(dir / "tilted.step", [] {
    const int face = gmsh::model::occ::addRectangle(0, 0, 0, 1, 1);
    gmsh::model::occ::rotate({{2, face}}, 0, 0, 0, 1, 0, 0, 0.5);
  });
  EXPECT_NE(refusal_2d(dir / "tilted.step").find("not in the z = 0 plane"), std::string::npos);
  EXPECT_EQ(refusal_2d(dir / "nothere.msh"), "no such file");
}

TEST(GeometryImport, RefusesCadWithSurfacesOnly) {
  ScratchDirectory dir;
  test::write_with_gmsh(dir / "sheet.step", [] { gmsh::model::occ::addRectangle(0, 0, 0, 1, 1); });
  const std::string problem = refusal(dir / "sheet.step");
  EXPECT_NE(problem.find("no solid volume"), std::string::npos) << problem;
}

// ---- open surfaces (rigid walls) ------------------------------------------------------------

/// The problem read_open_triangle_mesh_file reports for file ("" when it accepts the file).
std::string open_refusal(const std::filesystem::path& file) {
  try {
    read_open_triangle_mesh_file(file);
  } catch (const GeometryError& error) {
    return error.problem();
  }
  return "";
}

TEST(GeometryImport, ReadsAnOpenStlThatTheClosedReaderRefuses) {
  ScratchDirectory dir;
  TriangleSurface box = test::box_surface({0, 0, 0}, {1, 1, 1});
  box.triangles.resize(10);  // a box without its lid: a die
  test::write_text(dir / "die.stl", test::stl_text(box));
  EXPECT_EQ(refusal(dir / "die.stl"),
            "STL has 4 boundary edges: not a closed surface (faces 1 at (0.666667, 0.333333, "
            "0), 2 at (0.666667, 0.333333, 1), 4 at (0.666667, 0, 0.333333), 7 at (0.666667, 1, "
            "0.333333))");
  const TriangleSurface die = read_open_triangle_mesh_file(dir / "die.stl");
  EXPECT_EQ(die.triangles.size(), 10u);
  EXPECT_EQ(die.vertices.size(), 8u) << "the STL's repeated corners merged";
}

TEST(GeometryImport, OpenReadingTakesNonManifoldSheetsAndTriangulatesPolygons) {
  ScratchDirectory dir;
  // Three quads sharing the edge (0,0,0)-(0,0,1): a non-manifold fan of sheets, as OFF polygons.
  test::write_text(dir / "fan.off",
                   "OFF\n8 3 0\n0 0 0\n0 0 1\n1 0 0\n1 0 1\n0 1 0\n0 1 1\n1 1 0\n1 1 1\n"
                   "4 0 2 3 1\n4 0 4 5 1\n4 0 6 7 1\n");
  const TriangleSurface fan = read_open_triangle_mesh_file(dir / "fan.off");
  EXPECT_EQ(fan.triangles.size(), 6u) << "each quad in two triangles";
  double area = 0.0;
  for (const auto& t : fan.triangles)
    area += 0.5 * (fan.vertices[t[1]] - fan.vertices[t[0]])
                      .cross(fan.vertices[t[2]] - fan.vertices[t[0]])
                      .norm();
  EXPECT_NEAR(area, 2.0 + std::sqrt(2.0), 1e-12) << "two unit squares and a sqrt(2) x 1 one";
  // An L-shaped (non-convex) hexagon is split inside its boundary.
  test::write_text(dir / "ell.obj",
                   "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nf 1 2 3 4 5 6\n");
  const TriangleSurface ell = read_open_triangle_mesh_file(dir / "ell.obj");
  double ell_area = 0.0;
  for (const auto& t : ell.triangles)
    ell_area += 0.5 * (ell.vertices[t[1]] - ell.vertices[t[0]])
                          .cross(ell.vertices[t[2]] - ell.vertices[t[0]])
                          .norm();
  EXPECT_EQ(ell.triangles.size(), 4u);
  EXPECT_NEAR(ell_area, 3.0, 1e-12) << "no triangle outside the L";
}

TEST(GeometryImport, OpenReadingRefusesWhatCannotBeRead) {
  ScratchDirectory dir;
  EXPECT_EQ(open_refusal(dir / "nothere.stl"), "no such file");
  test::write_text(dir / "empty.stl", "");
  EXPECT_EQ(open_refusal(dir / "empty.stl"), "the file is empty");
  test::write_text(dir / "garbage.stl", std::string(200, '\x01'));
  EXPECT_NE(open_refusal(dir / "garbage.stl").find("cannot read it as STL"), std::string::npos);
  test::write_text(dir / "wall.txt", "0 0 0\n");
  EXPECT_EQ(open_refusal(dir / "wall.txt"), "not a triangle mesh file (.stl, .obj, .off or .ply)");
}

}  // namespace
}  // namespace shard
