// The case reader's [[boundaries]]: rigid planes, rigid surfaces (2D polylines, 3D triangle mesh
// files), fixed and prescribed-velocity particle sets, their values and their located refusals
// (docs/case-file.md, "[[boundaries]]").
#include <gtest/gtest.h>

#include <fstream>

#include "case_reader_test_support.hpp"

namespace shard {
namespace {

using namespace case_testing;

std::string with_boundary(std::string_view entry) {
  return std::string(minimal_case) + "\n[[boundaries]]\n" + std::string(entry);
}

TEST(CaseReaderBoundaries, TakesARigidPlaneWithFriction) {
  const CaseSpec spec = read_case_string(
      with_boundary("type = \"rigid-plane\"\npoint = [0, -1]\nnormal = [0, 2]\nvelocity = [0, "
                    "3]\nfriction = 0.2\nbodies = [\"block\"]\n"),
      "case.toml");
  ASSERT_EQ(spec.boundaries.size(), 1u);
  const BoundarySpec& b = spec.boundaries[0];
  EXPECT_EQ(b.type, BoundaryType::rigid_plane);
  EXPECT_EQ(b.point[1], -1.0);
  EXPECT_EQ(b.normal[1], 2.0);
  EXPECT_EQ(b.velocity[1], 3.0);
  EXPECT_EQ(b.friction, 0.2);
  EXPECT_EQ(b.bodies, std::vector<std::string>{"block"});
}

TEST(CaseReaderBoundaries, TakesPrescribedVelocitySetsWithRegionAndComponents) {
  const CaseSpec spec = read_case_string(
      with_boundary("type = \"prescribed-velocity\"\nbody = \"block\"\nvelocity = [1, 0]\n"
                    "components = [\"x\"]\nregion = { min = [0, 0], max = [0.2, 2] }\n"),
      "case.toml");
  const BoundarySpec& b = spec.boundaries.at(0);
  EXPECT_EQ(b.body, "block");
  EXPECT_EQ(b.velocity[0], 1.0);
  EXPECT_TRUE(b.components[0]);
  EXPECT_FALSE(b.components[1]);
  ASSERT_TRUE(b.region_min && b.region_max);
  EXPECT_EQ((*b.region_max)[0], 0.2);
  const CaseSpec fixed =
      read_case_string(with_boundary("type = \"fixed\"\nbody = \"block\"\n"), "case.toml");
  EXPECT_FALSE(fixed.boundaries.at(0).region_min.has_value()) << "no region: the whole body";
}

TEST(CaseReaderBoundaries, RefusesAnUnknownTypeOrAKeyOfAnotherType) {
  const std::string unknown = with_boundary("type = \"rigid-wall\"\n");
  expect_refused_at(unknown, "rigid-wall", "boundaries[0].type",
                    "unknown boundary type 'rigid-wall'");
  const std::string other = with_boundary("type = \"fixed\"\nbody = \"block\"\nfriction = 0.1\n");
  expect_refused_at(other, "friction", "boundaries[0].friction", "not a key of type = 'fixed'");
}

TEST(CaseReaderBoundaries, RefusesAZeroNormalAndNegativeFriction) {
  const std::string zero =
      with_boundary("type = \"rigid-plane\"\npoint = [0, 0]\nnormal = [0, 0]\n");
  expect_refused_at(zero, "normal", "boundaries[0].normal", "must not be zero");
  const std::string friction =
      with_boundary("type = \"rigid-plane\"\npoint = [0, 0]\nnormal = [0, 1]\nfriction = -1\n");
  expect_refused_at(friction, "friction", "boundaries[0].friction", "must be >= 0");
}

TEST(CaseReaderBoundaries, RefusesUnknownBodiesAndComponents) {
  const std::string body = with_boundary("type = \"fixed\"\nbody = \"blok\"\n");
  expect_refused_at(body, "blok", "boundaries[0].body", "did you mean 'block'?");
  const std::string plane_body = with_boundary(
      "type = \"rigid-plane\"\npoint = [0, 0]\nnormal = [0, 1]\nbodies = [\"wall\"]\n");
  expect_refused_at(plane_body, "bodies = [", "boundaries[0].bodies[0]", "unknown body 'wall'");
  const std::string component =
      with_boundary("type = \"fixed\"\nbody = \"block\"\ncomponents = [\"z\"]\n");
  expect_refused_at(component, "components", "boundaries[0].components[0]",
                    "unknown component 'z'");
}

TEST(CaseReaderBoundaries, RefusesMissingValuesAndAnEmptyRegion) {
  const std::string no_velocity =
      with_boundary("type = \"prescribed-velocity\"\nbody = \"block\"\n");
  expect_refused_at(no_velocity, "[[boundaries]]", "boundaries[0].velocity",
                    "missing required value");
  const std::string region = with_boundary(
      "type = \"fixed\"\nbody = \"block\"\nregion = { min = [0, 1], max = [1, 1] }\n");
  expect_refused_at(region, "region", "boundaries[0].region.max", "must exceed min");
}

// ---- rigid surfaces ---------------------------------------------------------------------

/// The minimal case in 3D (or 1D), with a boundary entry.
std::string with_boundary_in(int dimension, std::string_view entry) {
  std::string text =
      replace(minimal_case, "dimension = 2", "dimension = " + std::to_string(dimension));
  text = replace(text, "shape = { min = [0, 0], max = [1, 2] }",
                 dimension == 3 ? "shape = { min = [0, 0, 0], max = [1, 2, 1] }"
                                : "shape = { min = [0], max = [1] }");
  return text + "\n[[boundaries]]\n" + std::string(entry);
}

/// An (empty) file at a fresh temporary path, for the reader to find.
std::filesystem::path existing_file(const std::string& name) {
  const std::filesystem::path path = temporary_path(name);
  std::ofstream(path) << "solid wall\nendsolid wall\n";
  return path;
}

TEST(CaseReaderBoundaries, TakesA2DPolylineSurface) {
  const CaseSpec spec = read_case_string(
      with_boundary("type = \"rigid-surface\"\npoints = [[0, 0], [10, 0], [10, 5.5]]\n"
                    "closed = true\nscale = 0.001\ntranslate = [1, 2]\nvelocity = [0, -1]\n"
                    "friction = 0.3\nbodies = [\"block\"]\n"),
      "case.toml");
  const BoundarySpec& b = spec.boundaries.at(0);
  EXPECT_EQ(b.type, BoundaryType::rigid_surface);
  ASSERT_EQ(b.points.size(), 3u);
  EXPECT_EQ(b.points[2], (std::array<double, 2>{10, 5.5}));
  EXPECT_TRUE(b.closed);
  EXPECT_EQ(b.scale, 0.001);
  EXPECT_EQ(b.translate, (std::array<double, 3>{1, 2, 0}));
  EXPECT_EQ(b.velocity[1], -1.0);
  EXPECT_EQ(b.friction, 0.3);
  EXPECT_EQ(b.bodies, std::vector<std::string>{"block"});
  EXPECT_TRUE(b.file.empty());
  EXPECT_EQ(b.geometry_where.line,
            line_of(with_boundary("type = \"rigid-surface\"\npoints"), "points"));
  EXPECT_GT(b.geometry_where.column, 0);
  // Defaults: open, unscaled, fixed, frictionless, all bodies.
  const BoundarySpec plain =
      read_case_string(with_boundary("type = \"rigid-surface\"\npoints = [[0, 0], [1, 0]]\n"),
                       "case.toml")
          .boundaries.at(0);
  EXPECT_FALSE(plain.closed);
  EXPECT_EQ(plain.scale, 1.0);
  EXPECT_EQ(plain.friction, 0.0);
  EXPECT_TRUE(plain.bodies.empty());
}

TEST(CaseReaderBoundaries, TakesA3DTriangleMeshFileResolvedAgainstTheCase) {
  const std::filesystem::path wall = existing_file("wall.stl");
  const std::string text = with_boundary_in(
      3, "type = \"rigid-surface\"\nfile = \"" + wall.filename().string() +
             "\"\nscale = 0.001\ntranslate = [0, 0, -0.01]\nvelocity = [0, 0, 2]\n");
  const CaseSpec spec = read_case_string(text, wall.parent_path() / "case.toml");
  const BoundarySpec& b = spec.boundaries.at(0);
  EXPECT_EQ(b.file, wall);
  EXPECT_EQ(b.geometry_where.line, line_of(text, "file ="));
  EXPECT_EQ(b.geometry_where.column, 8) << "at the value";
  EXPECT_EQ(b.translate[2], -0.01);
  EXPECT_EQ(b.velocity[2], 2.0);
}

TEST(CaseReaderBoundaries, RefusesSurfaceKeysAndValuesItDoesNotTake) {
  const std::string typo =
      with_boundary("type = \"rigid-surface\"\npoints = [[0, 0], [1, 0]]\nfrction = 0.1\n");
  expect_refused_at(typo, "frction", "boundaries[0].frction", "did you mean 'friction'?");
  const std::string plane_key =
      with_boundary("type = \"rigid-surface\"\npoints = [[0, 0], [1, 0]]\nnormal = [0, 1]\n");
  expect_refused_at(plane_key, "normal", "boundaries[0].normal",
                    "not a key of type = 'rigid-surface'");
  const std::string scale =
      with_boundary("type = \"rigid-surface\"\npoints = [[0, 0], [1, 0]]\nscale = 0\n");
  expect_refused_at(scale, "scale", "boundaries[0].scale", "must be > 0");
  const std::string missing = with_boundary("type = \"rigid-surface\"\nfriction = 0.1\n");
  expect_refused_at(missing, "[[boundaries]]", "boundaries[0].points", "missing required value");
}

TEST(CaseReaderBoundaries, RefusesASurfaceOfTheWrongKindForTheDimension) {
  const std::string file_in_2d = with_boundary("type = \"rigid-surface\"\nfile = \"wall.stl\"\n");
  expect_refused_at(file_in_2d, "file", "boundaries[0].file",
                    "a 2D rigid surface is a polyline (points = [[x, y], ...])");
  const std::string points_in_3d =
      with_boundary_in(3, "type = \"rigid-surface\"\npoints = [[0, 0], [1, 0]]\n");
  expect_refused_at(points_in_3d, "points", "boundaries[0].points",
                    "a 3D rigid surface is a triangle mesh file");
  const std::string in_1d = with_boundary_in(1, "type = \"rigid-surface\"\nfile = \"w.stl\"\n");
  expect_refused_at(in_1d, "rigid-surface", "boundaries[0].type", "in 1D use type = 'rigid-plane'");
  const std::string absent =
      with_boundary_in(3, "type = \"rigid-surface\"\nfile = \"nosuch.stl\"\n");
  expect_refused_at(absent, "nosuch", "boundaries[0].file", "no such file 'nosuch.stl'");
  const std::string no_file = with_boundary_in(3, "type = \"rigid-surface\"\n");
  expect_refused_at(no_file, "[[boundaries]]", "boundaries[0].file", "missing required value");
}

TEST(CaseReaderBoundaries, RefusesDegenerateOrMalformedPolylines) {
  const auto polyline = [](std::string_view points, std::string_view extra = "") {
    return with_boundary("type = \"rigid-surface\"\npoints = " + std::string(points) + "\n" +
                         std::string(extra));
  };
  expect_refused_at(polyline("[[0, 0], [1, 0], [1, 0]]"), "points", "boundaries[0].points[2]",
                    "repeats points[1] [1, 0]: a segment of no length");
  expect_refused_at(polyline("[[0, 0]]"), "points", "boundaries[0].points",
                    "expected at least 2 points");
  expect_refused_at(polyline("[[0, 0], [1, 0, 2]]"), "points", "boundaries[0].points[1]",
                    "expected a point [x, y] of 2 numbers");
  expect_refused_at(polyline("[[0, 0], [\"one\", 0]]"), "points", "boundaries[0].points[1][0]",
                    "expected a number, got a string");
  expect_refused_at(polyline("[[0, 0], [1, 0]]", "closed = true\n"), "closed",
                    "boundaries[0].closed", "needs at least 3 points (got 2)");
  const std::string loop =
      polyline("[\n  [0, 0],\n  [1, 0],\n  [1, 1],\n  [0, 0],\n]", "closed = true\n");
  expect_refused(loop, line_of(loop, "[1, 1]") + 1, "boundaries[0].points[3]",
                 "repeats points[0] [0, 0]: closed = true joins the last point to the first");
}

TEST(CaseReaderSymmetryPlanes, TakesAPointAndANormal) {
  const CaseSpec spec = read_case_string(
      std::string(minimal_case) +
          "\n[[boundaries]]\ntype = \"symmetry-plane\"\npoint = [0.5, 0]\nnormal = [-2, 0]\n",
      "case.toml");
  const BoundarySpec& b = spec.boundaries.at(0);
  EXPECT_EQ(b.type, BoundaryType::symmetry_plane);
  EXPECT_EQ(b.point[0], 0.5);
  EXPECT_EQ(b.normal[0], -2.0);
  const std::string friction = std::string(minimal_case) +
                               "\n[[boundaries]]\ntype = \"symmetry-plane\"\npoint = [0, 0]\n"
                               "normal = [1, 0]\nfriction = 0.1\n";
  expect_refused_at(friction, "friction", "boundaries[0].friction",
                    "not a key of type = 'symmetry-plane'");
}

TEST(CaseReaderSymmetryPlanes, RefusesWhatImageParticlesCannotServe) {
  const std::string plane =
      "\n[[boundaries]]\ntype = \"symmetry-plane\"\npoint = [0, 0]\nnormal = [1, 0]\n";
  const std::string solid = R"([run]
dimension = 2
end_time = 1e-3
formulation = "standard"

[[materials]]
name = "al"
preset = "al-6061-t6"

[[bodies]]
name = "block"
material = "al"
shape = { min = [-1, 0], max = [1, 2] }
spacing = 0.1
)";
  // total-lagrangian mirrors its own reference bonds across symmetry planes.
  const CaseSpec tl =
      read_case_string(replace(solid, "\"standard\"", "\"total-lagrangian\"") + plane, "case.toml");
  EXPECT_EQ(tl.run.formulation, FormulationKind::total_lagrangian);
  EXPECT_EQ(tl.boundaries.at(0).type, BoundaryType::symmetry_plane);
  expect_refused_at(replace(solid, "preset = \"al-6061-t6\"",
                            "preset = \"al-6061-t6\"\n[materials.damage]\ncriterion = "
                            "\"strain\"\nstrain = 0.1\nevolution = \"instantaneous\"") +
                        plane,
                    "[[materials]]", "materials[0].damage", "joined to the real ones by bonds");
}

TEST(CaseReaderPeriodicBoundaries, TakesAPointANormalAndAPeriod) {
  const CaseSpec spec = read_case_string(
      std::string(minimal_case) +
          "\n[[boundaries]]\ntype = \"periodic\"\npoint = [0, 0]\nnormal = [0, 3]\nperiod = 2\n",
      "case.toml");
  const BoundarySpec& b = spec.boundaries.at(0);
  EXPECT_EQ(b.type, BoundaryType::periodic);
  EXPECT_EQ(b.normal[1], 3.0);
  EXPECT_EQ(b.period, 2.0);
  expect_refused_at(std::string(minimal_case) +
                        "\n[[boundaries]]\ntype = \"periodic\"\npoint = [0, 0]\nnormal = [1, 0]\n",
                    "[[boundaries]]", "boundaries[0].period", "required");
  expect_refused_at(std::string(minimal_case) +
                        "\n[[boundaries]]\ntype = \"periodic\"\npoint = [0, 0]\nnormal = [1, "
                        "0]\nperiod = -1\n",
                    "period = -1", "boundaries[0].period", "");
  expect_refused_at(std::string(minimal_case) +
                        "\n[[boundaries]]\ntype = \"symmetry-plane\"\npoint = [0, 0]\nnormal = "
                        "[1, 0]\nperiod = 1\n",
                    "period = 1", "boundaries[0].period", "not a key of type = 'symmetry-plane'");
}

TEST(CaseReaderPeriodicBoundaries, RefusesDirectionsThatDoNotTile) {
  const std::string periodic_x =
      "\n[[boundaries]]\ntype = \"periodic\"\npoint = [0, 0]\nnormal = [1, 0]\nperiod = 2\n";
  // A second period oblique to the first, and a symmetry plane across the period.
  expect_refused_at(std::string(minimal_case) + periodic_x +
                        "\n[[boundaries]]\ntype = \"periodic\"\npoint = [0, 0]\nnormal = [1, "
                        "1]\nperiod = 2\n",
                    "normal = [1, 1]", "boundaries[1].normal", "must be perpendicular");
  expect_refused_at(std::string(minimal_case) + periodic_x +
                        "\n[[boundaries]]\ntype = \"symmetry-plane\"\npoint = [1, 0]\nnormal = "
                        "[-1, 0]\n",
                    "normal = [-1, 0]", "boundaries[1].normal", "type = 'periodic', line");
  EXPECT_NO_THROW(read_case_string(std::string(minimal_case) + periodic_x +
                                       "\n[[boundaries]]\ntype = \"symmetry-plane\"\npoint = [0, "
                                       "0]\nnormal = [0, 1]\n",
                                   "case.toml"));
}

TEST(CaseReaderPeriodicBoundaries, RefusesWhatImageParticlesCannotServe) {
  const std::string periodic =
      "\n[[boundaries]]\ntype = \"periodic\"\npoint = [-1, 0]\nnormal = [1, 0]\nperiod = 2\n";
  const std::string solid = R"([run]
dimension = 2
end_time = 1e-3
formulation = "standard"

[[materials]]
name = "al"
preset = "al-6061-t6"

[[bodies]]
name = "block"
material = "al"
shape = { min = [-1, 0], max = [1, 2] }
spacing = 0.1
)";
  expect_refused_at(replace(solid, "\"standard\"", "\"total-lagrangian\"") + periodic,
                    "total-lagrangian", "run.formulation",
                    "a particle that leaves the cell comes back a period away");
  expect_refused_at(replace(solid, "preset = \"al-6061-t6\"",
                            "preset = \"al-6061-t6\"\n[materials.damage]\ncriterion = "
                            "\"strain\"\nstrain = 0.1\nevolution = \"instantaneous\"") +
                        periodic,
                    "[[materials]]", "materials[0].damage", "joined to the real ones by bonds");
}

/// A stress-point aluminium bar case in `dimension` D: the box `shape`, then `boundary`.
std::string stress_point_bar(int dimension, const std::string& shape, const std::string& boundary) {
  return "[run]\ndimension = " + std::to_string(dimension) +
         "\nend_time = 1e-3\nformulation = \"stress-point\"\n\n"
         "[artificial_viscosity]\ntype = \"von-neumann-richtmyer\"\n\n"
         "[[materials]]\nname = \"al\"\npreset = \"al-6061-t6\"\n\n"
         "[[bodies]]\nname = \"bar\"\nmaterial = \"al\"\nshape = " +
         shape + "\nspacing = 0.001\n\n[[boundaries]]\n" + boundary;
}

TEST(CaseReaderSymmetryPlanes, RefusesA1DStressPointBarWhoseLayersAreHalfASpacingApart) {
  const std::string bar =
      stress_point_bar(1, "{ min = [-0.0105], max = [0.0105] }",
                       "type = \"symmetry-plane\"\npoint = [0]\nnormal = [1]\n");
  expect_refused_at(bar, "\"stress-point\"", "run.formulation", "model the whole bar");
}

// A rigid surface holds stress-point nodes a thousandth of a spacing off it
// (boundary_builder.cpp), so the reader takes one.
TEST(CaseReaderBoundaries, TakesARigidSurfaceWithStressPoint) {
  const std::string bar =
      stress_point_bar(2, "{ min = [-0.005, 0.0], max = [0.005, 0.1] }",
                       "type = \"rigid-surface\"\npoints = [[-20.0, 0.0], [20.0, 0.0]]\n"
                       "scale = 0.001\n");
  const CaseSpec spec = read_case_string(bar, "case.toml");
  ASSERT_EQ(spec.boundaries.size(), 1u);
  EXPECT_EQ(spec.boundaries[0].type, BoundaryType::rigid_surface);
}

}  // namespace
}  // namespace shard
