// The case-file reader on primitive shapes (box, plate, cylinder, sphere, disc, annulus): every
// value read back, defaults, and each refusal located at its key (docs/case-file.md); and the
// spacing of a particle set's body, which its file stores.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "case_reader_test_support.hpp"
#include "shard/case/particle_set_header.hpp"
#include "shard/io/hdf5_support.hpp"

namespace shard {
namespace {

using namespace case_testing;

/// A case of this dimension with one body of the given shape (an inline table) on line 9.
std::string shape_case(int dimension, std::string_view shape) {
  return "[run]\ndimension = " + std::to_string(dimension) +
         "\nend_time = 1e-3\n[[materials]]\nname = \"gas\"\n[[bodies]]\nname = \"a\"\nmaterial = "
         "\"gas\"\nshape = " +
         std::string(shape) + "\nspacing = 0.001\ndensity = 1\npressure = 1\n";
}

ShapeSpec read_shape_of(int dimension, std::string_view shape) {
  return read_case_string(shape_case(dimension, shape), "case.toml").bodies.at(0).shape;
}

/// Expects the shape to be refused at line 9 for key (bodies[0].shape.KEY) with problem_part.
void expect_shape_refused(int dimension, std::string_view shape, const std::string& key,
                          const std::string& problem_part) {
  expect_refused(shape_case(dimension, shape), 9, "bodies[0].shape." + key, problem_part);
}

// ---- values ---------------------------------------------------------------------------------

TEST(CaseReaderShapes, ReadsACylinder) {
  const ShapeSpec shape = read_shape_of(
      3,
      R"({ type = "cylinder", centre = [1, 2, 3], axis = "x", radius = 0.0032, length = 0.0324, )"
      R"(inner_radius = 0.001, fill = "polar" })");
  EXPECT_EQ(shape.type, ShapeType::cylinder);
  EXPECT_EQ(shape.centre, (std::array<double, 3>{1, 2, 3}));
  EXPECT_FALSE(shape.centre_at_base);
  EXPECT_EQ(shape.axis, (std::array<double, 3>{1, 0, 0}));
  EXPECT_EQ(shape.radius, 0.0032);
  EXPECT_EQ(shape.length, 0.0324);
  EXPECT_EQ(shape.inner_radius, 0.001);
  EXPECT_EQ(shape.fill, FillMethod::polar);
}

TEST(CaseReaderShapes, ReadsACylinderByItsBaseAlongADirection) {
  const ShapeSpec shape = read_shape_of(
      3, R"({ type = "cylinder", base_centre = [0, 0, 0.001], axis = [0, 3, 4], radius = 1, )"
         R"(length = 2 })");
  EXPECT_TRUE(shape.centre_at_base);
  EXPECT_EQ(shape.centre, (std::array<double, 3>{0, 0, 0.001}));
  EXPECT_NEAR(shape.axis[0], 0.0, 1e-15);
  EXPECT_NEAR(shape.axis[1], 0.6, 1e-15);
  EXPECT_NEAR(shape.axis[2], 0.8, 1e-15);
  EXPECT_EQ(shape.inner_radius, 0.0);
  EXPECT_EQ(shape.fill, FillMethod::lattice);
  // The axis defaults to z.
  EXPECT_EQ(
      read_shape_of(3, R"({ type = "cylinder", centre = [0, 0, 0], radius = 1, length = 2 })").axis,
      (std::array<double, 3>{0, 0, 1}));
}

TEST(CaseReaderShapes, ReadsASphereADiscAndAnAnnulus) {
  const ShapeSpec sphere = read_shape_of(
      3,
      R"({ type = "sphere", centre = [0, 1, 2], radius = 0.5, inner_radius = 0.25, fill = "hcp" })");
  EXPECT_EQ(sphere.type, ShapeType::sphere);
  EXPECT_EQ(sphere.centre, (std::array<double, 3>{0, 1, 2}));
  EXPECT_EQ(sphere.radius, 0.5);
  EXPECT_EQ(sphere.inner_radius, 0.25);
  EXPECT_EQ(sphere.fill, FillMethod::hcp);

  const ShapeSpec disc = read_shape_of(2, R"({ type = "disc", centre = [-1, 1], radius = 0.2 })");
  EXPECT_EQ(disc.type, ShapeType::disc);
  EXPECT_EQ(disc.centre, (std::array<double, 3>{-1, 1, 0}));
  EXPECT_EQ(disc.radius, 0.2);
  EXPECT_EQ(disc.inner_radius, 0.0);

  const ShapeSpec annulus = read_shape_of(
      2, R"({ type = "annulus", centre = [0.05, 0], inner_radius = 0.03, outer_radius = 0.04, )"
         R"(fill = "polar" })");
  EXPECT_EQ(annulus.type, ShapeType::annulus);
  EXPECT_EQ(annulus.centre, (std::array<double, 3>{0.05, 0, 0}));
  EXPECT_EQ(annulus.radius, 0.04);
  EXPECT_EQ(annulus.inner_radius, 0.03);
  EXPECT_EQ(annulus.fill, FillMethod::polar);
}

TEST(CaseReaderShapes, ReadsPlatesIn3DAnd2D) {
  const ShapeSpec plate = read_shape_of(
      3, R"({ type = "plate", centre = [0, 0, -0.005], normal = "y", lengths = [0.2, 0.1], )"
         R"(thickness = 0.01, fill = "hcp" })");
  EXPECT_EQ(plate.type, ShapeType::plate);
  EXPECT_EQ(plate.centre, (std::array<double, 3>{0, 0, -0.005}));
  EXPECT_EQ(plate.axis, (std::array<double, 3>{0, 1, 0}));
  EXPECT_EQ(plate.size, (std::array<double, 3>{0.2, 0.1, 0.01}));
  EXPECT_EQ(plate.fill, FillMethod::hcp);
  EXPECT_EQ(read_shape_of(3, R"({ type = "plate", centre = [0, 0, 0], lengths = [1, 2], )"
                             R"(thickness = 0.1 })")
                .axis,
            (std::array<double, 3>{0, 0, 1}))
      << "normal defaults to z";

  const ShapeSpec rectangle =
      read_shape_of(2, R"({ type = "plate", centre = [1, 2], size = [0.5, 0.25] })");
  EXPECT_EQ(rectangle.size, (std::array<double, 3>{0.5, 0.25, 0}));
  EXPECT_EQ(rectangle.fill, FillMethod::lattice);
}

TEST(CaseReaderShapes, ReadsABoxFill) {
  EXPECT_EQ(read_shape_of(2, R"({ min = [0, 0], max = [1, 1], fill = "hcp" })").fill,
            FillMethod::hcp);
  EXPECT_EQ(read_shape_of(1, R"({ min = [0], max = [1], fill = "lattice" })").fill,
            FillMethod::lattice);
}

// ---- refusals -------------------------------------------------------------------------------

TEST(CaseReaderShapes, RefusesShapesInADimensionTheyDoNotFill) {
  expect_shape_refused(2, R"({ type = "cylinder", centre = [0, 0], radius = 1, length = 1 })",
                       "type",
                       "type = 'cylinder' fills 3D bodies only (run.dimension = 2); in 2D use "
                       "type = 'disc' or 'annulus'");
  expect_shape_refused(1, R"({ type = "sphere", centre = [0], radius = 1 })", "type",
                       "type = 'sphere' fills 3D bodies only (run.dimension = 1)");
  expect_shape_refused(3, R"({ type = "disc", centre = [0, 0, 0], radius = 1 })", "type",
                       "type = 'disc' fills 2D bodies only (run.dimension = 3); in 3D use type = "
                       "'cylinder'");
  expect_shape_refused(
      3, R"({ type = "annulus", centre = [0, 0, 0], inner_radius = 1, outer_radius = 2 })", "type",
      "in 3D use type = 'cylinder' with inner_radius (a tube)");
  expect_shape_refused(1, R"({ type = "plate", centre = [0], size = [1] })", "type",
                       "type = 'plate' fills 2D and 3D bodies only (run.dimension = 1); in 1D use "
                       "type = 'box'");
}

TEST(CaseReaderShapes, RefusesKeysOfOtherTypes) {
  expect_shape_refused(3, R"({ type = "sphere", centre = [0, 0, 0], radius = 1, length = 2 })",
                       "length",
                       "not a key of type = 'sphere' shapes (they take 'centre', 'radius', "
                       "'inner_radius' or 'fill')");
  expect_shape_refused(2, R"({ type = "disc", centre = [0, 0], radius = 1, inner_radius = 0.5 })",
                       "inner_radius",
                       "not a key of type = 'disc' shapes (they take 'centre', 'radius' or "
                       "'fill'); a ring is type = 'annulus'");
  expect_shape_refused(2, R"({ type = "annulus", centre = [0, 0], radius = 1 })", "radius",
                       "not a key of type = 'annulus' shapes");
  expect_shape_refused(
      3, R"({ type = "cylinder", centre = [0, 0, 0], radius = 1, length = 1, min = [0, 0, 0] })",
      "min", "not a key of type = 'cylinder' shapes");
  expect_shape_refused(3, R"({ type = "plate", centre = [0, 0, 0], size = [1, 1] })", "size",
                       "not a key of 3D type = 'plate' shapes (they take 'centre', 'normal', "
                       "'lengths', 'thickness' or 'fill')");
  expect_shape_refused(2, R"({ type = "plate", centre = [0, 0], size = [1, 1], thickness = 1 })",
                       "thickness",
                       "not a key of 2D type = 'plate' shapes (they take 'centre', 'size' or "
                       "'fill')");
  expect_shape_refused(2, R"({ min = [0, 0], max = [1, 1], radius = 1 })", "radius",
                       "not a key of type = 'box' shapes (they take 'min', 'max' or 'fill')");
  expect_shape_refused(3, R"({ type = "sphere", centre = [0, 0, 0], radus = 1 })", "radus",
                       "unknown key; did you mean 'radius'?");
}

TEST(CaseReaderShapes, RefusesMissingValues) {
  expect_shape_refused(3, R"({ type = "cylinder", radius = 1, length = 1 })", "centre",
                       "missing required value: give centre or base_centre");
  expect_shape_refused(3, R"({ type = "cylinder", centre = [0, 0, 0], length = 1 })", "radius",
                       "missing required value");
  expect_shape_refused(3, R"({ type = "cylinder", centre = [0, 0, 0], radius = 1 })", "length",
                       "missing required value");
  expect_shape_refused(2, R"({ type = "annulus", centre = [0, 0], outer_radius = 1 })",
                       "inner_radius", "missing required value");
  expect_shape_refused(2, R"({ type = "disc", radius = 1 })", "centre", "missing required value");
  expect_shape_refused(3, R"({ type = "plate", centre = [0, 0, 0], lengths = [1, 1] })",
                       "thickness", "missing required value");
}

TEST(CaseReaderShapes, RefusesBadRadiiAndLengths) {
  expect_shape_refused(3, R"({ type = "sphere", centre = [0, 0, 0], radius = 0 })", "radius",
                       "must be > 0 (got 0)");
  expect_shape_refused(2, R"({ type = "disc", centre = [0, 0], radius = -0.1 })", "radius",
                       "must be > 0 (got -0.1)");
  expect_shape_refused(3,
                       R"({ type = "sphere", centre = [0, 0, 0], radius = 1, inner_radius = 1 })",
                       "inner_radius", "must be < radius (got 1 >= 1)");
  expect_shape_refused(
      3, R"({ type = "cylinder", centre = [0, 0, 0], radius = 1, length = 1, inner_radius = -1 })",
      "inner_radius", "must be >= 0 (got -1)");
  expect_shape_refused(
      2, R"({ type = "annulus", centre = [0, 0], inner_radius = 0.05, outer_radius = 0.04 })",
      "inner_radius", "must be < outer_radius (got 0.05 >= 0.04)");
  expect_shape_refused(
      2, R"({ type = "annulus", centre = [0, 0], inner_radius = 0, outer_radius = 0.04 })",
      "inner_radius", "must be > 0 (got 0)");
  expect_shape_refused(3, R"({ type = "cylinder", centre = [0, 0, 0], radius = 1, length = 0 })",
                       "length", "must be > 0 (got 0)");
  expect_shape_refused(3,
                       R"({ type = "plate", centre = [0, 0, 0], lengths = [1, 0], thickness = 1 })",
                       "lengths[1]", "must be > 0 (got 0)");
  expect_shape_refused(
      3, R"({ type = "plate", centre = [0, 0, 0], lengths = [1, 1, 1], thickness = 1 })", "lengths",
      "expected 2 numbers (the lengths along the two in-plane axes), got 3");
  expect_shape_refused(2, R"({ type = "plate", centre = [0, 0], size = [1] })", "size",
                       "expected 2 numbers (the sizes in x and y), got 1");
  expect_shape_refused(2, R"({ type = "plate", centre = [0, 0], size = [-1, 1] })", "size[0]",
                       "must be > 0 (got -1)");
  expect_shape_refused(3, R"({ type = "sphere", centre = [0, 0], radius = 1 })", "centre",
                       "expected 3 numbers, one per dimension (run.dimension = 3), got 2");
}

TEST(CaseReaderShapes, RefusesBadAxes) {
  const auto cylinder = [](std::string_view axis) {
    return R"({ type = "cylinder", centre = [0, 0, 0], radius = 1, length = 1, axis = )" +
           std::string(axis) + " }";
  };
  expect_shape_refused(3, cylinder(R"("w")"), "axis", "unknown axis 'w'");
  expect_shape_refused(3, cylinder(R"("xy")"), "axis", "unknown axis 'xy'");
  expect_shape_refused(3, cylinder("[0, 0, 0]"), "axis", "must not be the zero vector");
  expect_shape_refused(3, cylinder("[0, 1]"), "axis", "expected 3 numbers");
  expect_shape_refused(3, cylinder("1"), "axis",
                       "expected 'x', 'y' or 'z' or an array of 3 numbers, got an integer");
  expect_shape_refused(
      3,
      R"({ type = "plate", centre = [0, 0, 0], normal = [0, 0, 1], lengths = [1, 1], )"
      R"(thickness = 1 })",
      "normal", "expected 'x', 'y' or 'z', got an array");
  expect_shape_refused(3,
                       R"({ type = "plate", centre = [0, 0, 0], normal = "q", )"
                       R"(lengths = [1, 1], thickness = 1 })",
                       "normal", "unknown axis 'q'; known: 'x', 'y' or 'z'");
}

TEST(CaseReaderShapes, RefusesBothCentres) {
  expect_shape_refused(3,
                       R"({ type = "cylinder", centre = [0, 0, 0], base_centre = [0, 0, 0], )"
                       R"(radius = 1, length = 1 })",
                       "base_centre", "give either centre or base_centre, not both");
}

TEST(CaseReaderShapes, ReadsTheRelaxedFillOfSpheresCylindersDiscsAndAnnuli) {
  EXPECT_EQ(
      read_shape_of(3, R"({ type = "sphere", centre = [0, 0, 0], radius = 1, fill = "relaxed" })")
          .fill,
      FillMethod::relaxed);
  EXPECT_EQ(read_shape_of(3, R"({ type = "cylinder", centre = [0, 0, 0], axis = "z", )"
                             R"(radius = 1, length = 2, fill = "relaxed" })")
                .fill,
            FillMethod::relaxed);
  EXPECT_EQ(
      read_shape_of(2, R"({ type = "disc", centre = [0, 0], radius = 1, fill = "relaxed" })").fill,
      FillMethod::relaxed);
  EXPECT_EQ(read_shape_of(2, R"({ type = "annulus", centre = [0, 0], inner_radius = 0.5, )"
                             R"(outer_radius = 1, fill = "relaxed" })")
                .fill,
            FillMethod::relaxed);
}

TEST(CaseReaderShapes, RefusesFillMethodsTheShapeDoesNotTake) {
  expect_shape_refused(3, R"({ type = "sphere", centre = [0, 0, 0], radius = 1, fill = "mesh" })",
                       "fill",
                       "fill = 'mesh' is not for type = 'sphere' shapes (they take 'lattice', "
                       "'hcp', 'polar' or 'relaxed')");
  // The relaxed fill is not for boxes (a lattice fits them).
  expect_shape_refused(3, R"({ min = [0, 0, 0], max = [1, 1, 1], fill = "relaxed" })", "fill",
                       "fill = 'relaxed' is not for type = 'box' shapes");
  expect_shape_refused(2, R"({ type = "disc", centre = [0, 0], radius = 1, fill = "mesh" })",
                       "fill",
                       "fill = 'mesh' is not for type = 'disc' shapes (they take 'lattice', "
                       "'hcp', 'polar' or 'relaxed')");
  expect_shape_refused(2, R"({ type = "disc", centre = [0, 0], radius = 1, fill = "polra" })",
                       "fill", "unknown fill method 'polra'; did you mean 'polar'?");
  expect_shape_refused(1, R"({ min = [0], max = [1], fill = "hcp" })", "fill",
                       "fill = 'hcp' is not for 1D type = 'box' shapes (they take 'lattice')");
  expect_shape_refused(2, R"({ type = "plate", centre = [0, 0], size = [1, 1], fill = "polar" })",
                       "fill", "is not for type = 'plate' shapes");
}

/// A file with just the header of a particle set (case/particle_set_header.hpp) filled at
/// spacing, of format `version`, its format string stored as `storage`.
std::filesystem::path write_particle_set_header(
    const std::string& name, double spacing, std::int64_t version = kParticleSetVersion,
    hdf5::StringStorage storage = hdf5::StringStorage::fixed) {
  const std::filesystem::path path = temporary_path(name);
  // Version 2 sets are in the HDF5 1.8 format (version 1 ones were not: the older format).
  const hdf5::Handle access = version >= 2 ? hdf5::checksummed_format_access()
                                           : hdf5::Handle(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  const hdf5::Handle file =
      hdf5::checked(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()), H5Fclose,
                    "cannot create " + path.string());
  hdf5::write_attribute(file.get(), "format", kParticleSetFormat, storage);
  hdf5::write_attribute(file.get(), "format_version", version);
  hdf5::write_attribute(file.get(), "spacing", spacing);
  return path;
}

/// A 3D case whose body is the particle set at path, with the body's keys `extra` after it.
std::string particle_set_case(const std::filesystem::path& path, std::string_view extra) {
  return "[run]\ndimension = 3\nend_time = 1e-3\n[[materials]]\nname = \"gas\"\n[[bodies]]\n"
         "name = \"a\"\nmaterial = \"gas\"\nshape = { type = \"particles\", path = \"" +
         path.string() + "\" }\ndensity = 1\npressure = 1\n" + std::string(extra);
}

TEST(CaseReaderShapes, AParticleSetGivesItsBodyTheSpacingItWasFilledAt) {
  const auto set = write_particle_set_header("set.h5", 0.002);
  EXPECT_EQ(read_case_string(particle_set_case(set, ""), "case.toml").bodies.at(0).spacing, 0.002);
  EXPECT_EQ(read_case_string(particle_set_case(set, "spacing = 0.002\n"), "case.toml")
                .bodies.at(0)
                .spacing,
            0.002);
  const std::string other = particle_set_case(set, "spacing = 0.001\n");
  expect_refused_at(other, "spacing = 0.001", "bodies[0].spacing",
                    "set.h5' was filled at spacing 0.002 m, not 0.001 (leave "
                    "spacing out to take the set's)");
  // A mesh fill stores no spacing: the case gives it.
  const auto mesh = write_particle_set_header("mesh.h5", 0.0);
  expect_refused_at(particle_set_case(mesh, ""), "[[bodies]]", "bodies[0].spacing",
                    "missing required value");
  EXPECT_EQ(read_case_string(particle_set_case(mesh, "spacing = 0.003\n"), "case.toml")
                .bodies.at(0)
                .spacing,
            0.003);
}

// Version 1 stored variable-length strings, which a damaged file can crash HDF5 on
// (case/particle_set_header.hpp): refused with what to do; version 2 with such a string is damaged.
TEST(CaseReaderShapes, RefusesAVersion1ParticleSetAndAVariableLengthString) {
  const auto old = write_particle_set_header("old.h5", 0.001, 1, hdf5::StringStorage::variable);
  expect_refused_at(particle_set_case(old, ""), "shape =", "bodies[0].shape.path",
                    "particle set format version 1, written by an older shard fill, is no longer "
                    "read: fill the shape again with shard fill");
  const auto damaged = write_particle_set_header("damaged.h5", 0.001, kParticleSetVersion,
                                                 hdf5::StringStorage::variable);
  expect_refused_at(particle_set_case(damaged, ""), "shape =", "bodies[0].shape.path",
                    "attribute format is a variable-length string, which this format does not "
                    "store (damaged)");
}

TEST(CaseReaderShapes, RefusesAParticleSetFileThatIsNone) {
  const auto path = temporary_path("not-a-set.h5");
  {
    std::ofstream out(path);
    out << "solid box\nendsolid box\n";
  }
  expect_refused_at(particle_set_case(path, "spacing = 0.001\n"), "shape =", "bodies[0].shape.path",
                    "cannot open particle set file");
}

}  // namespace
}  // namespace shard
