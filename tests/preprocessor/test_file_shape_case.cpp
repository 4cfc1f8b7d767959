// Case files with geometry-file shapes: read with located errors, resolved against the case
// file's directory, and built into a model whose masses add up to density times the exact volume;
// overlapping bodies and unusable files are refused.

#include <gtest/gtest.h>

#include <iostream>
#include <numbers>
#include <numeric>

#include "geometry_test_support.hpp"
#include "shard/case/case_reader.hpp"
#include "shard/io/hdf5_support.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/preprocessor/geometry_error.hpp"
#include "shard/preprocessor/particle_set_file.hpp"
#include "shard/preprocessor/shape_fill.hpp"

namespace shard {
namespace {

using test::ScratchDirectory;

std::string case_text(const std::string& dimension, const std::string& bodies) {
  return "[run]\ndimension = " + dimension +
         "\nend_time = 1e-6\n\n[[materials]]\nname = \"gas\"\n\n" + bodies;
}

std::string body(const std::string& name, const std::string& shape, double spacing = 0.1) {
  return "[[bodies]]\nname = \"" + name +
         "\"\nmaterial = \"gas\"\nspacing = " + std::to_string(spacing) +
         "\ndensity = 2.0\npressure = 1e5\nshape = " + shape + "\n\n";
}

/// The message read_case_file refuses the case with ("" if it accepts it).
std::string case_error(const std::filesystem::path& file) {
  try {
    read_case_file(file);
  } catch (const CaseError& error) {
    return error.what();
  }
  return "";
}

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

double total_mass(const Model<3>& model) {
  return std::accumulate(model.particles.m.begin(), model.particles.m.end(), 0.0);
}

TEST(FileShapeCase, ReadsAndResolvesAgainstTheCaseDirectory) {
  ScratchDirectory dir;
  std::filesystem::create_directories(dir / "geometry");
  test::write_text(dir / "geometry/box.stl",
                   test::stl_text(test::box_surface({0, 0, 0}, {10, 10, 20})));
  test::write_text(dir / "case.toml",
                   case_text("3", body("block",
                                       "{ type = \"file\", path = \"geometry/box.stl\", scale = "
                                       "0.01, fill = \"hcp\", translate = [1, 2, 3], rotate_deg = "
                                       "[0, 0, 90], mesh_size = 0.05 }",
                                       0.02)));
  const CaseSpec spec = read_case_file(dir / "case.toml");
  const ShapeSpec& shape = spec.bodies.at(0).shape;
  EXPECT_EQ(shape.type, ShapeType::file);
  EXPECT_EQ(shape.path, dir / "geometry/box.stl");
  EXPECT_EQ(shape.scale, 0.01);
  EXPECT_EQ(shape.fill, FillMethod::hcp);
  EXPECT_EQ(shape.translate, (std::array<double, 3>{1, 2, 3}));
  EXPECT_EQ(shape.rotate_deg, (std::array<double, 3>{0, 0, 90}));
  EXPECT_EQ(shape.mesh_size, 0.05);

  const Model<3> model = build_model<3>(spec);
  EXPECT_NEAR(total_mass(model), 2.0 * 0.1 * 0.1 * 0.2, 1e-12) << "density x exact volume";
  for (const Vec<3>& x : model.particles.x) {
    // Turned by 90 degrees about z: the box spans x in [1 - 0.1, 1], y in [2, 2.1].
    ASSERT_GE(x[0], 0.9);
    ASSERT_LE(x[0], 1.0);
    ASSERT_GE(x[1], 2.0);
    ASSERT_LE(x[1], 2.1);
    ASSERT_GE(x[2], 3.0);
    ASSERT_LE(x[2], 3.2);
  }
}

TEST(FileShapeCase, CadBodyAndBoxBodyTogether) {
  ScratchDirectory dir;
  test::write_with_gmsh(dir / "ball.step", [] { gmsh::model::occ::addSphere(0, 0, 0, 10.0); });
  test::write_text(
      dir / "case.toml",
      case_text("3",
                body("ball", "{ type = \"file\", path = \"ball.step\", scale = 0.001 }", 0.001) +
                    body("floor", "{ min = [-0.02, -0.02, -0.015], max = [0.02, 0.02, -0.011] }",
                         0.002)));
  const Model<3> model = build_model<3>(read_case_file(dir / "case.toml"));
  ASSERT_EQ(model.body_names.size(), 2u);
  double ball = 0.0;
  for (std::size_t i = 0; i < model.particles.size(); ++i)
    if (model.particles.body[i] == 0) ball += model.particles.m[i];
  EXPECT_NEAR(ball, 2.0 * 4.0 / 3.0 * std::numbers::pi * 1e-6, 1e-6 * ball);
}

// A sphere STL (R = 1 m at 0.2 m) filled "relaxed" in a case with the symmetry plane x = 0: the
// builder hands the plane to the fill, which relaxes the half x > 0 with the plane as a mirror, so
// the body's mass is its density times half the enclosed volume exactly (a whole relaxed without
// the plane and cut would keep the particles' kernel volumes, not half the sphere's), and no
// particle is behind or within a quarter spacing of the plane.
TEST(FileShapeCase, RelaxedFileOnASymmetryPlaneRelaxesTheModelledHalf) {
  ScratchDirectory dir;
  test::write_text(dir / "sphere.stl", test::stl_text(test::icosphere(1.0, 3)));
  const std::string plane =
      "[[boundaries]]\ntype = \"symmetry-plane\"\npoint = [0, 0, 0]\nnormal = [1, 0, 0]\n";
  const std::filesystem::path file = dir / "case.toml";
  test::write_text(file, case_text("3", body("ball",
                                             "{ type = \"file\", path = \"sphere.stl\", fill = "
                                             "\"relaxed\" }",
                                             0.2) +
                                            plane));
  BuildReport report;
  const Model<3> model = build_model<3>(read_case_file(file), &report);
  const double volume = enclosed_volume(load_geometry(dir / "sphere.stl", {}).surface);
  EXPECT_NEAR(total_mass(model), 2.0 * 0.5 * volume, 1e-12 * volume);
  ASSERT_EQ(report.relaxations.size(), 1u);
  EXPECT_GT(report.relaxations[0].report.iterations, 0);
  for (const Vec<3>& x : model.particles.x)
    EXPECT_GT(x[0], 0.25 * 0.2);
}

TEST(FileShapeCase, MeshFillGivesCellMasses) {
  ScratchDirectory dir;
  test::write_with_gmsh(dir / "bar.step", [] { gmsh::model::occ::addBox(0, 0, 0, 1, 0.2, 0.2); });
  test::write_text(dir / "case.toml",
                   case_text("3", body("bar",
                                       "{ type = \"file\", path = \"bar.step\", fill = "
                                       "\"mesh\" }",
                                       0.05)));
  const Model<3> model = build_model<3>(read_case_file(dir / "case.toml"));
  EXPECT_GT(model.particles.size(), 100u);
  EXPECT_NEAR(total_mass(model), 2.0 * 0.04, 1e-12);
}

TEST(FileShapeCase, ParticleSetFromShardFill) {
  ScratchDirectory dir;
  test::write_text(dir / "box.stl", test::stl_text(test::box_surface({0, 0, 0}, {1, 1, 1})));
  const ShapeFill fill = fill_lattice(load_geometry(dir / "box.stl", {}), LatticeType::cubic, 0.25);
  write_particle_set(dir / "box.h5", fill, {"box.stl", "lattice", 1.0, "closed surface"}, false);
  test::write_text(dir / "case.toml",
                   case_text("3", body("set",
                                       "{ type = \"particles\", path = \"box.h5\", translate = "
                                       "[10, 0, 0], rotate_deg = [0, 0, 90] }",
                                       0.25)));
  const Model<3> model = build_model<3>(read_case_file(dir / "case.toml"));
  ASSERT_EQ(model.particles.size(), 64u);
  EXPECT_NEAR(total_mass(model), 2.0, 1e-12);
  // (0.125, 0.125, 0.125) turned by 90 degrees about z, then moved by 10 in x.
  EXPECT_TRUE(model.particles.x[0].isApprox(Vec<3>(9.875, 0.125, 0.125), 1e-12))
      << model.particles.x[0].transpose();
}

TEST(FileShapeCase, ParticleSetGivesItsSpacing) {
  ScratchDirectory dir;
  test::write_text(dir / "box.stl", test::stl_text(test::box_surface({0, 0, 0}, {1, 1, 1})));
  const ShapeFill fill = fill_lattice(load_geometry(dir / "box.stl", {}), LatticeType::cubic, 0.25);
  write_particle_set(dir / "box.h5", fill, {"box.stl", "lattice", 1.0, "closed surface"}, false);
  const std::string head = case_text("3", "");
  const std::string set_body =
      "[[bodies]]\nname = \"set\"\nmaterial = \"gas\"\ndensity = 2.0\npressure = 1e5\nshape = "
      "{ type = \"particles\", path = \"box.h5\" }\n";
  // Without spacing the body takes the set's, which the contacts and walls then use.
  test::write_text(dir / "case.toml", head + set_body);
  const CaseSpec spec = read_case_file(dir / "case.toml");
  EXPECT_EQ(spec.bodies.at(0).spacing, 0.25);
  EXPECT_EQ(spec.bodies.at(0).shape.particle_set_spacing, 0.25);
  EXPECT_EQ(build_model<3>(spec).particles.size(), 64u);
  // The same spacing is taken; another is refused at the key.
  test::write_text(dir / "case.toml", head + set_body + "spacing = 0.25\n");
  EXPECT_EQ(read_case_file(dir / "case.toml").bodies.at(0).spacing, 0.25);
  test::write_text(dir / "case.toml", head + set_body + "spacing = 0.1\n");
  EXPECT_EQ(case_error(dir / "case.toml"),
            (dir / "case.toml").string() +
                ":14:11: bodies[0].spacing: the particle set 'box.h5' was filled at spacing 0.25 "
                "m, not 0.1 (leave spacing out to take the set's)");
  // A file that is not a particle set is refused at its path: an HDF5 file of another kind, and
  // a file that is not HDF5 at all.
  {
    // In the HDF5 1.8 format, as Shard writes its files (an older format is refused before its
    // attributes are read: case/particle_set_header.cpp).
    const hdf5::Handle access = hdf5::checksummed_format_access();
    const hdf5::Handle file = hdf5::checked(
        H5Fcreate((dir / "other.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()), H5Fclose,
        "test");
    hdf5::write_attribute(file.get(), "format", "shard-result");
  }
  test::write_text(dir / "case.toml", replace_all(head + set_body, "box.h5", "other.h5"));
  EXPECT_EQ(case_error(dir / "case.toml"),
            (dir / "case.toml").string() +
                ":13:38: bodies[0].shape.path: " + (dir / "other.h5").string() +
                ": not a Shard particle set (no format = 'shard-particle-set' attribute)");
  test::write_text(dir / "case.toml", replace_all(head + set_body, "box.h5", "box.stl"));
  EXPECT_NE(case_error(dir / "case.toml")
                .find(":13:38: bodies[0].shape.path: cannot open particle set file " +
                      (dir / "box.stl").string()),
            std::string::npos)
      << case_error(dir / "case.toml");
}

TEST(FileShapeCase, MeshFilledParticleSetNeedsTheCaseSpacing) {
  ScratchDirectory dir;
  test::write_text(dir / "box.stl", test::stl_text(test::box_surface({0, 0, 0}, {1, 1, 1})));
  ShapeFill fill = fill_lattice(load_geometry(dir / "box.stl", {}), LatticeType::cubic, 0.25);
  fill.spacing = 0.0;  // as a mesh fill stores it
  write_particle_set(dir / "box.h5", fill, {"box.stl", "mesh", 1.0, "closed surface"}, false);
  const std::string text = case_text("3", "") +
                           "[[bodies]]\nname = \"set\"\nmaterial = \"gas\"\ndensity = 2.0\n"
                           "pressure = 1e5\nshape = { type = \"particles\", path = \"box.h5\" }\n";
  test::write_text(dir / "case.toml", text);
  EXPECT_EQ(case_error(dir / "case.toml"),
            (dir / "case.toml").string() + ":8:1: bodies[0].spacing: missing required value");
  test::write_text(dir / "case.toml", text + "spacing = 0.3\n");
  EXPECT_EQ(read_case_file(dir / "case.toml").bodies.at(0).spacing, 0.3);
}

TEST(FileShapeCase, PlaneStrainBodyFromA2DMesh) {
  ScratchDirectory dir;
  // A 40 mm x 20 mm plate with a 5 mm hole, meshed by Gmsh in millimetres, and the same face as
  // STEP for Gmsh to mesh at the body's spacing.
  const auto plate = [] {
    test::add_plate_with_hole(40, 20, 20, 10, 5);
    gmsh::option::setNumber("Mesh.MeshSizeMax", 1.0);
  };
  test::write_with_gmsh(dir / "plate.msh", plate, 2);
  test::write_with_gmsh(dir / "plate.step", plate);
  for (const std::string file : {"plate.msh", "plate.step"}) {
    test::write_text(dir / "case.toml",
                     case_text("2", body("plate",
                                         "{ type = \"file\", path = \"" + file +
                                             "\", scale = 0.001, fill = \"mesh\", translate = "
                                             "[1, 2] }",
                                         0.001)));
    const Model<2> model = build_model<2>(read_case_file(dir / "case.toml"));
    EXPECT_GT(model.particles.size(), 500u) << file;
    double mass = 0.0;
    for (std::size_t i = 0; i < model.particles.size(); ++i) {
      mass += model.particles.m[i];
      const Vec<2> local = model.particles.x[i] - Vec<2>(1.0, 2.0);
      ASSERT_GE(local[0], 0.0);
      ASSERT_LE(local[0], 0.04);
      ASSERT_GE(local[1], 0.0);
      ASSERT_LE(local[1], 0.02);
      ASSERT_GT((local - Vec<2>(0.02, 0.01)).norm(), 0.005) << "a particle in the hole";
    }
    // Density x area per unit thickness; the straight-sided triangles cut the hole's arc.
    const double exact = 2.0 * (0.04 * 0.02 - std::numbers::pi * 0.005 * 0.005);
    EXPECT_NEAR(mass, exact, 1e-3 * exact) << file;
  }
}

TEST(FileShapeCase, PlaneStrainLatticeFillsWithin1Percent) {
  ScratchDirectory dir;
  // A disk of radius 10 mm with a 4 mm hole, as a STEP face: exact area from OpenCASCADE.
  test::write_with_gmsh(dir / "ring.step", [] {
    const int disk = gmsh::model::occ::addDisk(0, 0, 0, 10, 10);
    const int hole = gmsh::model::occ::addDisk(0, 0, 0, 4, 4);
    gmsh::vectorpair out;
    std::vector<gmsh::vectorpair> map;
    gmsh::model::occ::cut({{2, disk}}, {{2, hole}}, out, map);
  });
  const double exact = std::numbers::pi * (1e-4 - 1.6e-5);
  GeometryOptions options;
  options.placement.scale = 0.001;
  options.spacing = 5e-4;
  const PlanarShape shape = load_planar_shape(dir / "ring.step", options);
  EXPECT_EQ(shape.area_source, VolumeSource::cad);
  EXPECT_NEAR(shape.area, exact, 1e-9 * exact);
  for (const LatticeType type : {LatticeType::cubic, LatticeType::hcp}) {
    const AreaFill fill = fill_area_lattice(shape, type, 2.5e-4);  // 40 per outer radius
    EXPECT_NEAR(fill.raw_area, exact, 0.01 * exact);
    std::cout << "[ info ] ring " << (type == LatticeType::cubic ? "square" : "hexagonal") << ": "
              << fill.x.size() << " particles, lattice area error "
              << (fill.raw_area - exact) / exact << "\n";
    EXPECT_NEAR(std::accumulate(fill.area.begin(), fill.area.end(), 0.0), exact, 1e-10 * exact);
    for (const Vec<2>& x : fill.x) {
      ASSERT_LE(x.norm(), 0.010);
      // The hole's polygon is inscribed in its circle: sagitta (0.5 mm)^2 / (8 x 4 mm) < 1e-5 m.
      ASSERT_GE(x.norm(), 0.004 - 1e-5);
    }
  }
  // Through the case file: density x exact area.
  test::write_text(dir / "case.toml",
                   case_text("2", body("ring",
                                       "{ type = \"file\", path = \"ring.step\", scale = "
                                       "0.001, fill = \"hcp\" }",
                                       2.5e-4)));
  const Model<2> model = build_model<2>(read_case_file(dir / "case.toml"));
  EXPECT_NEAR(std::accumulate(model.particles.m.begin(), model.particles.m.end(), 0.0), 2.0 * exact,
              1e-10 * exact);
}

// A 2D plate 40 mm x 20 mm with a hole of radius 5 mm at its centre, as a STEP face, filled
// "relaxed" in a plane-strain case with the symmetry plane (a line) x = 20 mm through the hole:
// the builder hands the line to the fill, which relaxes the half x > 20 mm in the outline with the
// line as a mirror. The mass is the density times half the exact (CAD) area, to the asymmetry of
// Gmsh's polygon of the hole between the halves (its whole deficit against the circle is about 0.13
// mm^2, 2e-4 of the half plate's area); no particle is in the hole, behind the line or within a
// quarter spacing of it; the report carries the relaxation.
TEST(FileShapeCase, PlaneStrainRelaxedFileOnASymmetryLineRelaxesTheModelledHalf) {
  ScratchDirectory dir;
  test::write_with_gmsh(dir / "plate.step", [] { test::add_plate_with_hole(40, 20, 20, 10, 5); });
  const std::string line =
      "[[boundaries]]\ntype = \"symmetry-plane\"\npoint = [0.02, 0]\nnormal = [1, 0]\n";
  test::write_text(dir / "case.toml",
                   case_text("2", body("plate",
                                       "{ type = \"file\", path = \"plate.step\", scale = "
                                       "0.001, fill = \"relaxed\" }",
                                       5e-4) +
                                      line));
  BuildReport report;
  const Model<2> model = build_model<2>(read_case_file(dir / "case.toml"), &report);
  const double half = 0.5 * (0.04 * 0.02 - std::numbers::pi * 0.005 * 0.005);
  EXPECT_NEAR(std::accumulate(model.particles.m.begin(), model.particles.m.end(), 0.0), 2.0 * half,
              2e-4 * 2.0 * half);
  ASSERT_EQ(report.relaxations.size(), 1u);
  const RelaxationReport& r = report.relaxations[0].report;
  EXPECT_GT(r.iterations, 0);
  EXPECT_LT(r.surface_after.rms, r.surface_before.rms);
  std::cout << "[ info ] relaxed half plate: " << model.particles.size() << " particles, "
            << r.iterations << " iterations, " << r.seconds << " s, surface error RMS "
            << r.surface_before.rms << " -> " << r.surface_after.rms << ", kernel area error "
            << r.volume_error << "\n";
  for (const Vec<2>& x : model.particles.x) {
    EXPECT_GT(x[0], 0.02 + 0.25 * 5e-4);
    EXPECT_LE(x[0], 0.04);
    EXPECT_GE(x[1], 0.0);
    EXPECT_LE(x[1], 0.02);
    // The hole's polygon is inscribed in its circle: sagitta (0.5 mm)^2 / (8 x 5 mm) < 1e-5 m.
    EXPECT_GE((x - Vec<2>(0.02, 0.01)).norm(), 0.005 - 1e-5);
  }
}

TEST(FileShapeCase, PlaneStrainRefusesVolumesAndStl) {
  ScratchDirectory dir;
  test::write_with_gmsh(
      dir / "cube.msh", [] { gmsh::model::occ::addBox(0, 0, 0, 1, 1, 1); }, 3);
  test::write_text(dir / "box.stl", test::stl_text(test::box_surface({0, 0, 0}, {1, 1, 1})));
  for (const std::string file : {"cube.msh", "box.stl"}) {
    test::write_text(
        dir / "case.toml",
        case_text("2", body("a", "{ type = \"file\", path = \"" + file + "\", fill = \"mesh\" }")));
    const CaseSpec spec = read_case_file(dir / "case.toml");
    try {
      build_model<2>(spec);
      FAIL() << file << " was accepted for a 2D body";
    } catch (const GeometryError& error) {
      EXPECT_EQ(error.file(), dir / file);
      EXPECT_NE(error.problem().find("a 2D"), std::string::npos) << error.what();
    }
  }
}

TEST(FileShapeCase, RefusesOverlappingBodies) {
  ScratchDirectory dir;
  test::write_text(dir / "box.stl", test::stl_text(test::box_surface({0, 0, 0}, {1, 1, 1})));
  test::write_text(
      dir / "case.toml",
      case_text("3", body("a", "{ type = \"file\", path = \"box.stl\" }") +
                         body("b", "{ min = [0.5, 0.5, 0.5], max = [1.5, 1.5, 1.5] }")));
  try {
    build_model<3>(read_case_file(dir / "case.toml"));
    FAIL() << "overlapping bodies were accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("bodies 'a' and 'b' overlap"), std::string::npos)
        << error.what();
  }
}

TEST(FileShapeCase, TouchingBodiesAreNotAnOverlap) {
  ScratchDirectory dir;
  test::write_text(dir / "box.stl", test::stl_text(test::box_surface({0, 0, 0}, {1, 1, 1})));
  test::write_text(dir / "case.toml",
                   case_text("3", body("a", "{ type = \"file\", path = \"box.stl\" }") +
                                      body("b", "{ min = [1, 0, 0], max = [2, 1, 1] }", 0.05)));
  EXPECT_NO_THROW(build_model<3>(read_case_file(dir / "case.toml")));
}

TEST(FileShapeCase, A2DMeshForA3DBodyIsRefusedWhenBuilding) {
  ScratchDirectory dir;
  test::write_with_gmsh(
      dir / "sheet.msh", [] { gmsh::model::occ::addRectangle(0, 0, 0, 1, 1); }, 2);
  test::write_text(dir / "case.toml",
                   case_text("3", body("a", "{ type = \"file\", path = \"sheet.msh\" }")));
  const CaseSpec spec = read_case_file(dir / "case.toml");
  try {
    build_model<3>(spec);
    FAIL() << "a 2D mesh was accepted for a 3D body";
  } catch (const GeometryError& error) {
    EXPECT_EQ(error.file(), dir / "sheet.msh");
    EXPECT_NE(error.problem().find("holds a 2D mesh"), std::string::npos) << error.what();
  }
}

TEST(FileShapeCase, RepairKeyMendsAFlippedFaceAndIsForTriangleMeshesOnly) {
  ScratchDirectory dir;
  TriangleSurface box = test::box_surface({0, 0, 0}, {1, 1, 1});
  std::swap(box.triangles[3][1], box.triangles[3][2]);  // one face turned inwards
  test::write_text(dir / "flipped.stl", test::stl_text(box));
  test::write_text(dir / "part.step", "not read: the key is refused first\n");
  const auto case_with = [&](const std::string& shape) {
    test::write_text(dir / "case.toml", case_text("3", body("a", shape)));
    return dir / "case.toml";
  };
  // Without the key the mesh check refuses the file; with it the body has the box's mass.
  const CaseSpec plain = read_case_file(case_with("{ type = \"file\", path = \"flipped.stl\" }"));
  EXPECT_FALSE(plain.bodies.at(0).shape.repair);
  EXPECT_THROW(build_model<3>(plain), GeometryError);
  const CaseSpec spec =
      read_case_file(case_with("{ type = \"file\", path = \"flipped.stl\", repair = true }"));
  EXPECT_TRUE(spec.bodies.at(0).shape.repair);
  EXPECT_NEAR(total_mass(build_model<3>(spec)), 2.0 * 1.0, 1e-12) << "density x the box's volume";
  const std::string error =
      case_error(case_with("{ type = \"file\", path = \"part.step\", repair = true }"));
  EXPECT_NE(error.find("bodies[0].shape.repair: repairs the STL, OBJ, OFF and PLY files of 3D "
                       "bodies only, not 'part.step'"),
            std::string::npos)
      << error;
}

TEST(FileShapeCase, LocatedErrors) {
  ScratchDirectory dir;
  test::write_text(dir / "box.stl", test::stl_text(test::box_surface({0, 0, 0}, {1, 1, 1})));
  const auto refused = [&](const std::string& dimension, const std::string& shape) {
    test::write_text(dir / "case.toml", case_text(dimension, body("a", shape)));
    return case_error(dir / "case.toml");
  };
  const std::string file = (dir / "case.toml").string();
  EXPECT_EQ(refused("3", "{ type = \"file\", path = \"nothere.stl\" }"),
            file + ":14:33: bodies[0].shape.path: no such file 'nothere.stl' (looked for " +
                (dir / "nothere.stl").string() + ")");
  EXPECT_EQ(refused("3", "{ type = \"file\", path = \"box.stl\", sacle = 0.001 }"),
            file + ":14:44: bodies[0].shape.sacle: unknown key; did you mean 'scale'?");
  EXPECT_EQ(refused("3", "{ type = \"file\", path = \"box.stl\", fill = \"hpc\" }"),
            file + ":14:51: bodies[0].shape.fill: unknown fill method 'hpc'; did you mean 'hcp'?");
  EXPECT_EQ(refused("3", "{ type = \"file\", path = \"box.stl\", min = [0, 0, 0] }"),
            file +
                ":14:50: bodies[0].shape.min: not a key of type = 'file' shapes (they take 'path', "
                "'scale', 'fill', 'translate', 'rotate_deg', 'mesh_size' or 'repair')");
  EXPECT_EQ(refused("3", "{ min = [0, 0, 0], max = [1, 1, 1], path = \"box.stl\" }"),
            file +
                ":14:52: bodies[0].shape.path: not a key of type = 'box' shapes (they take 'min', "
                "'max' or 'fill')");
  EXPECT_EQ(refused("3", "{ type = \"particles\", path = \"box.stl\", scale = 2 }"),
            file +
                ":14:57: bodies[0].shape.scale: not a key of type = 'particles' shapes (they take "
                "'path', 'translate' or 'rotate_deg')");
  EXPECT_EQ(refused("3", "{ type = \"file\", path = \"box.stl\", scale = 0 }"),
            file + ":14:52: bodies[0].shape.scale: must be > 0 (got 0)");
  EXPECT_EQ(refused("3", "{ type = \"file\" }"),
            file + ":14:9: bodies[0].shape.path: missing required value");
  EXPECT_EQ(refused("1", "{ type = \"file\", path = \"box.stl\" }"),
            file +
                ":14:18: bodies[0].shape.type: type = 'file' fills 2D and 3D bodies only "
                "(run.dimension = 1)");
  EXPECT_EQ(refused("2", "{ type = \"particles\", path = \"box.stl\" }"),
            file +
                ":14:18: bodies[0].shape.type: type = 'particles' fills 3D bodies only "
                "(run.dimension = 2)");
  EXPECT_EQ(refused("2",
                    "{ type = \"file\", path = \"box.stl\", fill = \"mesh\", rotate_deg = "
                    "[0, 0] }"),
            file +
                ":14:72: bodies[0].shape.rotate_deg: 2D bodies from files are not rotated (3D "
                "only)");
  EXPECT_EQ(refused("3", "{ type = \"file\", path = \"box.stl\", translate = [1, 2] }"),
            file +
                ":14:56: bodies[0].shape.translate: expected 3 numbers, one per dimension "
                "(run.dimension = 3), got 2");
}

}  // namespace
}  // namespace shard
