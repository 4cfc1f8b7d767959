// The case builder's boundaries: planes become the model's rigid planes (normalised, frictionless
// and fixed by default), rigid surfaces become the model's (a 2D polyline's segments, a 3D triangle
// mesh file read as an open surface, placed by scale and translate, touching particles at half the
// spacing), particle sets mark exactly the body's particles inside their region, and sets that
// select nothing or overlap, unreadable surface files and degenerate facets are refused.
#include <gtest/gtest.h>

#include "geometry_test_support.hpp"
#include "shard/case/case_error.hpp"
#include "shard/case/case_reader.hpp"
#include "shard/preprocessor/case_builder.hpp"

namespace shard {
namespace {

constexpr const char* kStrip = R"([run]
dimension = 2
end_time = 1e-3

[[materials]]
name = "gel"
preset = "rubber"

[[bodies]]
name = "strip"
material = "gel"
shape = { min = [0, 0], max = [0.1, 0.01] }
spacing = 0.001

[[boundaries]]
type = "rigid-plane"
point = [0, 0]
normal = [0, 3]

[[boundaries]]
type = "fixed"
body = "strip"
region = { min = [0, 0], max = [0.005, 0.01] }
)";

TEST(BoundaryBuilder, PlanesAndParticleSets) {
  const Model<2> model = build_model<2>(read_case_string(kStrip, "case.toml"));
  ASSERT_EQ(model.boundaries.planes.size(), 1u);
  const RigidPlane<2>& plane = model.boundaries.planes[0];
  EXPECT_DOUBLE_EQ(plane.normal[1], 1.0);
  EXPECT_EQ(plane.friction, 0.0);
  EXPECT_EQ(plane.velocity.norm(), 0.0);
  EXPECT_DOUBLE_EQ(plane.offset, 0.0005) << "particles touch it at half the body's spacing";
  ASSERT_EQ(model.boundaries.prescribed.size(), 1u);
  std::size_t clamped = 0;
  for (std::size_t i = 0; i < model.particles.size(); ++i) {
    const bool inside = model.particles.x[i][0] < 0.005;
    EXPECT_EQ(model.particles.constraint[i], inside ? 1 : 0) << "particle " << i;
    clamped += inside ? 1 : 0;
  }
  EXPECT_EQ(clamped, 5u * 10u);  // 5 columns of the 10-particle-high strip
}

TEST(BoundaryBuilder, RefusesASetThatSelectsNothing) {
  std::string far = kStrip;
  const std::string region = "region = { min = [0, 0], max = [0.005, 0.01] }";
  far.replace(far.find(region), region.size(), "region = { min = [0.2, 0], max = [0.3, 0.01] }");
  try {
    build_model<2>(read_case_string(far, "case.toml"));
    ADD_FAILURE() << "built a set with no particle";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("selects no particle of body 'strip'"),
              std::string::npos)
        << error.what();
  }
}

TEST(BoundaryBuilder, RefusesAParticleInTwoSets) {
  const std::string twice = std::string(kStrip) +
                            "\n[[boundaries]]\ntype = \"prescribed-velocity\"\nbody = "
                            "\"strip\"\nvelocity = [1, 0]\n";
  try {
    build_model<2>(read_case_string(twice, "case.toml"));
    ADD_FAILURE() << "built a particle into two sets";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("boundaries[2]"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("already in boundaries[1]"), std::string::npos)
        << error.what();
  }
}

// ---- rigid surfaces ------------------------------------------------------------------------

TEST(BoundaryBuilder, APolylineBecomesARigidSurfaceOfSegments) {
  const std::string text = std::string(kStrip) +
                           "\n[[boundaries]]\ntype = \"rigid-surface\"\npoints = [[0, 0], [100, "
                           "0], [100, 50]]\nclosed = true\nscale = 0.001\ntranslate = [-0.01, "
                           "-0.002]\nvelocity = [0, 1.5]\nfriction = 0.25\nbodies = [\"strip\"]\n";
  const Model<2> model = build_model<2>(read_case_string(text, "case.toml"));
  ASSERT_EQ(model.boundaries.surfaces.size(), 1u);
  const RigidSurface<2>& wall = model.boundaries.surfaces[0];
  ASSERT_EQ(wall.vertices().size(), 3u);
  EXPECT_NEAR((wall.vertices()[0] - Vec<2>(-0.01, -0.002)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((wall.vertices()[2] - Vec<2>(0.09, 0.048)).norm(), 0.0, 1e-15);
  ASSERT_EQ(wall.facets().size(), 3u) << "closed: the last point joins the first";
  EXPECT_EQ(wall.facets()[2], (std::array<int, 2>{2, 0}));
  EXPECT_DOUBLE_EQ(wall.offset, 0.0005) << "half the body's spacing, as a plane";
  EXPECT_EQ(wall.velocity, Vec<2>(0, 1.5));
  EXPECT_EQ(wall.friction, 0.25);
  EXPECT_EQ(wall.bodies, std::vector<int>{0});
  EXPECT_EQ(model.boundaries.planes.size(), 1u) << "the plane before it is still there";
}

// Stress-point nodes sit on the body's faces: a plane holds them on itself (offset 0), a surface a
// thousandth of a spacing off it, where the side a node is on stays defined.
TEST(BoundaryBuilder, AStressPointBodyTouchesASurfaceAThousandthOfASpacingOffIt) {
  std::string text = std::string(kStrip) +
                     "\n[[boundaries]]\ntype = \"rigid-surface\"\npoints = [[0, -0.0001], [0.1, "
                     "-0.0001]]\n\n[artificial_viscosity]\ntype = \"von-neumann-richtmyer\"\n";
  text.replace(text.find("end_time = 1e-3"), 15, "end_time = 1e-3\nformulation = \"stress-point\"");
  const Model<2> model = build_model<2>(read_case_string(text, "case.toml"));
  ASSERT_EQ(model.boundaries.surfaces.size(), 1u);
  ASSERT_EQ(model.boundaries.planes.size(), 1u);
  EXPECT_DOUBLE_EQ(model.boundaries.surfaces[0].offset, 1e-6);
  EXPECT_DOUBLE_EQ(model.boundaries.planes[0].offset, 0.0);

  // With the polyline at y = 0 the strip's lowest nodes lie on it: refused at its points key.
  text.replace(text.find("[[0, -0.0001], [0.1, -0.0001]]"), 30, "[[0, 0], [0.1, 0]]");
  try {
    build_model<2>(read_case_string(text, "case.toml"));
    ADD_FAILURE() << "took nodes on a rigid surface";
  } catch (const CaseError& error) {
    EXPECT_EQ(error.key(), "boundaries[2].points") << error.what();
    EXPECT_NE(error.problem().find("body 'strip' has a particle on this surface, at (0, 0) m"),
              std::string::npos)
        << error.what();
  }
}

/// A 3D case with a 20 x 10 x 10 mm block above z = 0 and a rigid surface from file.
std::string block_on_surface(const std::filesystem::path& file, std::string_view extra = "") {
  return "[run]\ndimension = 3\nend_time = 1e-3\n\n[[materials]]\nname = \"gel\"\npreset = "
         "\"rubber\"\n\n[[bodies]]\nname = \"block\"\nmaterial = \"gel\"\nshape = { min = [0, 0, "
         "0], max = [0.02, 0.01, 0.01] }\nspacing = 0.002\n\n[[boundaries]]\ntype = "
         "\"rigid-surface\"\nfile = \"" +
         file.string() + "\"\n" + std::string(extra);
}

/// The square [0, 30] x [0, 20] of z = 0 (millimetres) as two triangles: an open surface.
TriangleSurface floor_mm() {
  TriangleSurface s;
  s.vertices = {{0, 0, 0}, {30, 0, 0}, {30, 20, 0}, {0, 20, 0}};
  s.triangles = {{0, 1, 2}, {0, 2, 3}};
  return s;
}

TEST(BoundaryBuilder, AnOpenStlBecomesARigidSurfaceOfTriangles) {
  test::ScratchDirectory dir;
  test::write_text(dir / "floor.stl", test::stl_text(floor_mm()));
  const Model<3> model = build_model<3>(read_case_string(
      block_on_surface(dir / "floor.stl", "scale = 0.001\ntranslate = [-0.005, -0.005, -0.001]\n"),
      "case.toml"));
  ASSERT_EQ(model.boundaries.surfaces.size(), 1u);
  const RigidSurface<3>& wall = model.boundaries.surfaces[0];
  EXPECT_EQ(wall.facets().size(), 2u);
  EXPECT_EQ(wall.vertices().size(), 4u) << "the STL's repeated corners are merged";
  for (const Vec<3>& x : wall.vertices())
    EXPECT_NEAR(x[2], -0.001, 1e-15);
  EXPECT_DOUBLE_EQ(wall.offset, 0.001);
  // The block's lowest layer (z = 1 mm) is 2 mm above the translated floor.
  const auto nearest = wall.nearest(Vec<3>(0.001, 0.001, 0.001), 0.01);
  ASSERT_TRUE(nearest.has_value());
  EXPECT_NEAR(nearest->distance, 0.002, 1e-15);
}

/// The CaseError building text gives, expected at the file key's value.
void expect_file_refused(const std::string& text, const std::string& problem_part) {
  try {
    build_model<3>(read_case_string(text, "case.toml"));
    ADD_FAILURE() << "built a surface that should be refused for " << problem_part;
  } catch (const CaseError& error) {
    const std::string message = error.what();
    int line = 1;
    for (std::size_t i = 0; i < text.find("file = "); ++i)
      line += text[i] == '\n' ? 1 : 0;
    EXPECT_EQ(error.line(), line) << message;
    EXPECT_EQ(error.column(), 8) << message;
    EXPECT_EQ(error.key(), "boundaries[0].file") << message;
    EXPECT_NE(error.problem().find(problem_part), std::string::npos) << message;
    EXPECT_EQ(message.rfind("case.toml:" + std::to_string(line) + ":8: boundaries[0].file: ", 0),
              0u)
        << message;
  }
}

TEST(BoundaryBuilder, RefusesADegenerateTriangleAtTheFileKey) {
  test::ScratchDirectory dir;
  TriangleSurface sliver = floor_mm();
  sliver.vertices.push_back({60, 0, 0});
  sliver.triangles.push_back({0, 1, 4});  // collinear corners along the x axis
  test::write_text(dir / "sliver.stl", test::stl_text(sliver));
  expect_file_refused(block_on_surface(dir / "sliver.stl"),
                      "sliver.stl: triangle 2 has no area (corners (0, 0, 0), (30, 0, 0), (60, 0, "
                      "0): they coincide or are collinear)");
}

TEST(BoundaryBuilder, RefusesAnUnreadableSurfaceFileAtTheFileKey) {
  test::ScratchDirectory dir;
  test::write_text(dir / "garbage.stl", std::string(200, '\x01'));
  expect_file_refused(block_on_surface(dir / "garbage.stl"), "garbage.stl: cannot read it as STL");
  test::write_text(dir / "wall.txt", "0 0 0\n");
  expect_file_refused(block_on_surface(dir / "wall.txt"),
                      "wall.txt: not a triangle mesh file (.stl, .obj, .off or .ply)");
}

}  // namespace
}  // namespace shard

namespace shard {
namespace {

constexpr const char* kHalfBar = R"([run]
dimension = 2
end_time = 1e-3

[[materials]]
name = "al"
preset = "al-6061-t6"

[[bodies]]
name = "bar"
material = "al"
shape = { min = [-0.01, 0], max = [0.01, 0.05] }
spacing = 0.001

[[boundaries]]
type = "symmetry-plane"
point = [0, 0]
normal = [2, 0]
)";

TEST(BoundaryBuilder, SymmetryPlanesKeepTheModelledSideOfTheBodies) {
  const Model<2> model = build_model<2>(read_case_string(kHalfBar, "case.toml"));
  ASSERT_EQ(model.symmetry_planes.size(), 1u);
  EXPECT_DOUBLE_EQ(model.symmetry_planes[0].normal[0], 1.0) << "normalised";
  EXPECT_TRUE(model.boundaries.planes.empty()) << "not a rigid wall";
  EXPECT_EQ(model.particles.size(), 10u * 50u) << "the half x > 0 of the 20 x 50 bar";
  double smallest_x = 1.0;
  for (std::size_t i = 0; i < model.particles.size(); ++i)
    smallest_x = std::min(smallest_x, model.particles.x[i][0]);
  EXPECT_DOUBLE_EQ(smallest_x, 0.0005);
}

TEST(BoundaryBuilder, SaysWhenTheSymmetryPlanesLeftARegionEmpty) {
  const std::string clamped = std::string(kHalfBar) +
                              "\n[[boundaries]]\ntype = \"fixed\"\nbody = \"bar\"\n"
                              "region = { min = [-0.01, 0], max = [-0.002, 0.05] }\n";
  try {
    build_model<2>(read_case_string(clamped, "case.toml"));
    FAIL() << "a region behind the plane was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("on the modelled side of the symmetry planes"),
              std::string::npos)
        << error.what();
  }
}

TEST(BoundaryBuilder, ShiftsALatticeCentredOnASymmetryPlaneOffItAndSaysSo) {
  // 21 columns centred on the plane would put the middle one on it: the builder takes the
  // nearest even count, 22 whole cells of 0.021 / 22 m, and says so.
  std::string odd = kHalfBar;
  odd.replace(odd.find("max = [0.01, 0.05]"), 18, "max = [0.0105, 0.05]");
  odd.replace(odd.find("min = [-0.01, 0]"), 16, "min = [-0.0105, 0]");
  BuildReport report;
  const Model<2> model = build_model<2>(read_case_string(odd, "case.toml"), &report);
  EXPECT_EQ(model.particles.size(), 11u * 50u) << "the half x > 0 of 22 columns";
  double smallest_x = 1.0;
  for (std::size_t i = 0; i < model.particles.size(); ++i)
    smallest_x = std::min(smallest_x, model.particles.x[i][0]);
  EXPECT_NEAR(smallest_x, 0.5 * 0.021 / 22.0, 1e-15);
  ASSERT_EQ(report.notes.size(), 1u);
  EXPECT_NE(report.notes[0].find("21 lattice points across x"), std::string::npos)
      << report.notes[0];
}

TEST(BoundaryBuilder, RefusesASymmetryPlaneThroughALayerOfParticles) {
  // A box not centred on the plane whose 22 columns put one on it (x = -0.0105 + (k + 1/2)
  // 0.001 = 0 for k = 10): the builder cannot shift it without moving the body, so it refuses.
  std::string off = kHalfBar;
  off.replace(off.find("max = [0.01, 0.05]"), 18, "max = [0.0115, 0.05]");
  off.replace(off.find("min = [-0.01, 0]"), 16, "min = [-0.0105, 0]");
  try {
    build_model<2>(read_case_string(off, "case.toml"));
    FAIL() << "a plane through a layer of particles was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("within a quarter spacing"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace shard

namespace shard {
namespace {

constexpr const char* kPeriodicStrip = R"([run]
dimension = 2
end_time = 1e-3

[[materials]]
name = "al"
preset = "al-6061-t6"

[[bodies]]
name = "strip"
material = "al"
shape = { min = [0, 0], max = [0.01, 0.005] }
spacing = 0.001

[[boundaries]]
type = "periodic"
point = [0, 0]
normal = [2, 0]
period = 0.01
)";

TEST(BoundaryBuilder, PeriodicBoundariesTakeTheBodiesInTheirCell) {
  const Model<2> model = build_model<2>(read_case_string(kPeriodicStrip, "case.toml"));
  ASSERT_EQ(model.periodic_boundaries.size(), 1u);
  EXPECT_DOUBLE_EQ(model.periodic_boundaries[0].normal[0], 1.0) << "normalised";
  EXPECT_DOUBLE_EQ(model.periodic_boundaries[0].period, 0.01);
  EXPECT_TRUE(model.boundaries.planes.empty()) << "not a rigid wall";
  EXPECT_EQ(model.particles.size(), 10u * 5u);
  // A body longer than the cell is cut to it.
  std::string longer = kPeriodicStrip;
  longer.replace(longer.find("max = [0.01, 0.005]"), 19, "max = [0.02, 0.005]");
  EXPECT_EQ(build_model<2>(read_case_string(longer, "case.toml")).particles.size(), 10u * 5u);
  // A spacing that does not divide the period: the fill rounds to 33 columns of 0.303 mm, which
  // tile it.
  std::string rounded = kPeriodicStrip;
  rounded.replace(rounded.find("spacing = 0.001"), 15, "spacing = 0.0003");
  EXPECT_EQ(build_model<2>(read_case_string(rounded, "case.toml")).particles.size() % 33u, 0u);
}

TEST(BoundaryBuilder, RefusesABodyThatDoesNotTileThePeriod) {
  std::string gap = kPeriodicStrip;
  gap.replace(gap.find("period = 0.01"), 13, "period = 0.0105");
  try {
    build_model<2>(read_case_string(gap, "case.toml"));
    FAIL() << "a lattice with a gap of 1.5 spacings across the faces was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what())
                  .find("does not tile the period of the periodic boundary "
                        "of case.toml line"),
              std::string::npos)
        << error.what();
  }
}

TEST(BoundaryBuilder, StressPointNodesOnTheUpperFaceJoinTheirImages) {
  std::string staggered = kPeriodicStrip;
  staggered.replace(staggered.find("end_time = 1e-3"), 15,
                    "end_time = 1e-3\nformulation = \"stress-point\"");
  staggered += "\n[artificial_viscosity]\ntype = \"von-neumann-richtmyer\"\n";
  const Model<2> model = build_model<2>(read_case_string(staggered, "case.toml"));
  const auto& p = model.particles;
  std::size_t nodes = 0, stress = 0;
  double node_volume = 0.0, stress_volume = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double volume = p.m[i] / p.rho[i];
    if (p.stress_point[i] != 0) {
      ++stress;
      stress_volume += volume;
      continue;
    }
    ++nodes;
    node_volume += volume;
    EXPECT_LT(p.x[i][0], 0.01 - 1e-9) << "no node on the upper face";
  }
  // 10 columns of 6 nodes (the 11th column joined the first), 10 x 5 cells of 4 Gauss points.
  EXPECT_EQ(nodes, 10u * 6u);
  EXPECT_EQ(stress, 10u * 5u * 4u);
  EXPECT_NEAR(node_volume, 0.01 * 0.005, 1e-15);
  EXPECT_NEAR(stress_volume, 0.01 * 0.005, 1e-15);
}

}  // namespace
}  // namespace shard

namespace shard {
namespace {

// A stress-point box of 21 x 50 cells, [-10.5, 10.5] x [0, 50] mm: the plane x = 0 lies between
// the node layers at -0.5 and 0.5 mm and cuts the middle column of cells between its Gauss points.
TEST(BoundaryBuilder, SymmetryPlanesKeepTheModelledSideOfStressPointBodies) {
  std::string staggered = kHalfBar;
  staggered.replace(staggered.find("end_time = 1e-3"), 15,
                    "end_time = 1e-3\nformulation = \"stress-point\"");
  staggered.replace(staggered.find("max = [0.01, 0.05]"), 18, "max = [0.0105, 0.05]");
  staggered.replace(staggered.find("min = [-0.01, 0]"), 16, "min = [-0.0105, 0]");
  staggered += "\n[artificial_viscosity]\ntype = \"von-neumann-richtmyer\"\n";
  const Model<2> model = build_model<2>(read_case_string(staggered, "case.toml"));
  const auto& p = model.particles;
  std::size_t nodes = 0, stress = 0;
  double volume = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_GT(p.x[i][0], 0.0);
    (p.stress_point[i] != 0 ? stress : nodes) += 1;
    if (p.stress_point[i] != 0) volume += p.m[i] / p.rho[i];
  }
  EXPECT_EQ(nodes, 11u * 51u) << "the node columns x = 0.5 ... 10.5 mm";
  EXPECT_EQ(stress, 21u * 50u * 2u) << "half of each cell row's Gauss points";
  EXPECT_NEAR(volume, 0.0105 * 0.05, 1e-12);
}

}  // namespace
}  // namespace shard
