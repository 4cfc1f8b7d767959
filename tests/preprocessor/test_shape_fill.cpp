// Filling shapes: lattice fills of CAD solids resolve their exact volume within 1 % at a modest
// spacing and are corrected to it exactly; particle counts follow volume / spacing^3; a mesh fill
// conserves the mesh volume to round-off; particle sets survive a round trip through their file.

#include "shard/preprocessor/shape_fill.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <numeric>

#include "geometry_test_support.hpp"
#include "shard/preprocessor/particle_set_file.hpp"

namespace shard {
namespace {

using std::numbers::pi;
using test::ScratchDirectory;

double sum(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0);
}

/// Fills file at spacing and checks the raw lattice volume against exact within tolerance, and
/// the corrected particle volumes against the shape volume to round-off.
void expect_resolved(const std::filesystem::path& file, double spacing, double exact,
                     LatticeType type, double tolerance = 0.01) {
  GeometryOptions options;
  options.spacing = spacing;  // the default sizing of the surface mesh
  const Geometry geometry = load_geometry(file, options);
  EXPECT_EQ(geometry.volume_source, VolumeSource::cad);
  EXPECT_NEAR(geometry.volume, exact, 1e-7 * exact) << "OpenCASCADE's volume of " << file;
  const ShapeFill fill = fill_lattice(geometry, type, spacing);
  const double error = (fill.raw_volume - exact) / exact;
  EXPECT_LT(std::abs(error), tolerance)
      << file << ": lattice volume error " << error << " with " << fill.x.size() << " particles";
  EXPECT_NEAR(sum(fill.volume), geometry.volume, 1e-10 * geometry.volume) << "round-off";
  EXPECT_EQ(fill.x.size(), fill.volume.size());
  std::cout << "[ info ] " << file.filename().string() << " "
            << (type == LatticeType::cubic ? "cubic" : "hcp") << ": " << fill.x.size()
            << " particles, lattice volume error " << error << "\n";
}

TEST(ShapeFill, SphereWithin1Percent) {
  ScratchDirectory dir;
  test::write_with_gmsh(dir / "sphere.step", [] { gmsh::model::occ::addSphere(0, 0, 0, 1.0); });
  expect_resolved(dir / "sphere.step", 0.05, 4.0 / 3.0 * pi, LatticeType::cubic);
  expect_resolved(dir / "sphere.step", 0.05, 4.0 / 3.0 * pi, LatticeType::hcp);
}

TEST(ShapeFill, CylinderWithin1Percent) {
  ScratchDirectory dir;
  test::write_with_gmsh(dir / "cylinder.step",
                        [] { gmsh::model::occ::addCylinder(0, 0, 0, 0, 0, 2.0, 0.5); });
  expect_resolved(dir / "cylinder.step", 0.04, pi * 0.25 * 2.0, LatticeType::cubic);
  expect_resolved(dir / "cylinder.step", 0.04, pi * 0.25 * 2.0, LatticeType::hcp);
}

TEST(ShapeFill, CadBoxMinusHoleWithin1Percent) {
  ScratchDirectory dir;
  test::write_with_gmsh(dir / "plate-with-hole.step", [] {
    const int box = gmsh::model::occ::addBox(0, 0, 0, 2.0, 1.0, 0.5);
    const int hole = gmsh::model::occ::addCylinder(1.0, 0.5, -0.1, 0, 0, 0.7, 0.3);
    gmsh::vectorpair out;
    std::vector<gmsh::vectorpair> map;
    gmsh::model::occ::cut({{3, box}}, {{3, hole}}, out, map);
  });
  const double exact = 2.0 * 1.0 * 0.5 - pi * 0.09 * 0.5;
  expect_resolved(dir / "plate-with-hole.step", 0.025, exact, LatticeType::cubic);
  // The hcp layers (pitch 0.816 s = 0.0204) do not divide the plate's thickness (24.5 pitches):
  // 24 layers hold 2 % less than the plate, so a thin direction costs the hcp fill up to half a
  // pitch over the thickness. The cubic lattice, whose pitch divides it, has no such loss.
  expect_resolved(dir / "plate-with-hole.step", 0.025, exact, LatticeType::hcp, 0.03);
}

TEST(ShapeFill, CountOfACubicBoxIsVolumeOverSpacingCubed) {
  ScratchDirectory dir;
  test::write_text(dir / "box.stl", test::stl_text(test::box_surface({0, 0, 0}, {1.0, 0.6, 0.4})));
  const Geometry geometry = load_geometry(dir / "box.stl", {});
  const ShapeFill fill = fill_lattice(geometry, LatticeType::cubic, 0.05);
  EXPECT_EQ(fill.x.size(), 20u * 12u * 8u) << "= V / s^3 for a box the spacing divides";
  EXPECT_NEAR(fill.raw_volume, 0.24, 1e-12);
  // A spacing in the wrong unit (1e12 lattice points) is refused, not allocated.
  EXPECT_THROW(fill_lattice(geometry, LatticeType::cubic, 1e-4), std::invalid_argument);
}

TEST(ShapeFill, CountFollowsVolumeOverSpacingCubed) {
  ScratchDirectory dir;
  test::write_with_gmsh(dir / "sphere.brep", [] { gmsh::model::occ::addSphere(0, 0, 0, 1.0); });
  GeometryOptions options;
  options.mesh_size = 0.05;
  const Geometry geometry = load_geometry(dir / "sphere.brep", options);
  for (const double s : {0.1, 0.05}) {
    const double cubic =
        static_cast<double>(fill_lattice(geometry, LatticeType::cubic, s).x.size());
    const double hcp = static_cast<double>(fill_lattice(geometry, LatticeType::hcp, s).x.size());
    const double expected = geometry.volume / (s * s * s);
    EXPECT_NEAR(cubic / expected, 1.0, 0.02) << "s = " << s;
    EXPECT_NEAR(hcp / expected, std::sqrt(2.0), 0.02 * std::sqrt(2.0)) << "s = " << s;
  }
}

TEST(ShapeFill, PlacementMovesTheFill) {
  ScratchDirectory dir;
  test::write_text(dir / "box.stl", test::stl_text(test::box_surface({0, 0, 0}, {10, 10, 10})));
  GeometryOptions options;
  options.placement = {0.01, {0.0, 0.0, 45.0}, {5.0, 0.0, 0.0}};  // cm, turned, moved
  const ShapeFill fill =
      fill_lattice(load_geometry(dir / "box.stl", options), LatticeType::cubic, 0.01);
  EXPECT_NEAR(sum(fill.volume), 1e-3, 1e-15);
  for (const Vec<3>& x : fill.x) {
    // Inside the turned square: |u| + ... in the box's own frame, 0 <= u, v <= 0.1.
    const Vec<3> local = x - Vec<3>(5.0, 0.0, 0.0);
    const double u = (local[0] + local[1]) / std::sqrt(2.0);
    const double v = (local[1] - local[0]) / std::sqrt(2.0);
    ASSERT_GE(u, 0.0);
    ASSERT_LE(u, 0.1);
    ASSERT_GE(v, 0.0);
    ASSERT_LE(v, 0.1);
  }
}

TEST(ShapeFill, MeshFillConservesTheMeshVolumeToRoundOff) {
  ScratchDirectory dir;
  test::write_with_gmsh(dir / "cylinder.step",
                        [] { gmsh::model::occ::addCylinder(0, 0, 0, 0, 0, 1.0, 0.5); });
  GeometryOptions options;
  options.mesh_size = 0.1;
  options.volume_mesh = true;
  const Geometry geometry = load_geometry(dir / "cylinder.step", options);
  ASSERT_TRUE(geometry.mesh.has_value());
  const ShapeFill fill = fill_mesh(geometry);
  EXPECT_EQ(fill.x.size(), geometry.mesh->cell_count());
  const double mesh = mesh_volume(*geometry.mesh);
  EXPECT_NEAR(sum(fill.volume), mesh, 1e-13 * mesh);
  EXPECT_NEAR(fill.raw_volume, mesh, 1e-13 * mesh);
  // The tets approximate the curved side: within 1 % of the exact cylinder.
  EXPECT_NEAR(mesh, pi * 0.25, 0.01 * pi * 0.25);
  for (const double v : fill.volume)
    ASSERT_GT(v, 0.0);
}

TEST(ShapeFill, MeshFillOfAHexahedralMsh) {
  ScratchDirectory dir;
  // A structured (transfinite, recombined) box mesh: 4 x 3 x 2 hexahedra.
  test::write_with_gmsh(
      dir / "hexes.msh",
      [] {
        gmsh::model::occ::addBox(0, 0, 0, 2.0, 1.5, 1.0);
        gmsh::model::occ::synchronize();
        gmsh::vectorpair curves;
        gmsh::model::getEntities(curves, 1);
        for (const auto& [dim, tag] : curves) {
          double x0, y0, z0, x1, y1, z1;
          gmsh::model::getBoundingBox(dim, tag, x0, y0, z0, x1, y1, z1);
          const double length = std::max({x1 - x0, y1 - y0, z1 - z0});
          gmsh::model::mesh::setTransfiniteCurve(tag,
                                                 static_cast<int>(std::lround(length * 2)) + 1);
        }
        gmsh::vectorpair surfaces;
        gmsh::model::getEntities(surfaces, 2);
        for (const auto& [dim, tag] : surfaces) {
          gmsh::model::mesh::setTransfiniteSurface(tag);
          gmsh::model::mesh::setRecombine(dim, tag);
        }
        gmsh::model::mesh::setTransfiniteVolume(1);
      },
      3);
  const Geometry geometry = load_geometry(dir / "hexes.msh", {});
  ASSERT_TRUE(geometry.mesh.has_value());
  EXPECT_EQ(geometry.volume_source, VolumeSource::volume_mesh);
  EXPECT_EQ(geometry.mesh->hexahedra.size(), 4u * 3u * 2u);
  EXPECT_TRUE(geometry.mesh->tetrahedra.empty());
  const ShapeFill fill = fill_mesh(geometry);
  EXPECT_NEAR(sum(fill.volume), 3.0, 1e-13);
  for (const double v : fill.volume)
    EXPECT_NEAR(v, 0.125, 1e-14);
  // The lattice fill of the same mesh tests points against its boundary quads.
  const ShapeFill lattice = fill_lattice(geometry, LatticeType::cubic, 0.1);
  EXPECT_EQ(lattice.x.size(), 20u * 15u * 10u);
}

TEST(ShapeFill, MeshFillOfAnStlIsRefused) {
  ScratchDirectory dir;
  test::write_text(dir / "box.stl", test::stl_text(test::box_surface({0, 0, 0}, {1, 1, 1})));
  const Geometry geometry = load_geometry(dir / "box.stl", {});
  EXPECT_THROW(fill_mesh(geometry), std::invalid_argument);
}

TEST(ShapeFill, HollowBoxAndTooCoarseASpacing) {
  ScratchDirectory dir;
  // A box with a cavity: the outer surface and an inner one, both in one STL.
  TriangleSurface hollow = test::box_surface({0, 0, 0}, {1, 1, 1});
  const TriangleSurface cavity = test::box_surface({0.2, 0.2, 0.2}, {0.8, 0.8, 0.8});
  const int offset = static_cast<int>(hollow.vertices.size());
  hollow.vertices.insert(hollow.vertices.end(), cavity.vertices.begin(), cavity.vertices.end());
  for (const auto& t : cavity.triangles)
    hollow.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  test::write_text(dir / "hollow.stl", test::stl_text(hollow));
  const Geometry geometry = load_geometry(dir / "hollow.stl", {});
  EXPECT_NEAR(geometry.volume, 1.0 - 0.216, 1e-12);
  const ShapeFill fill = fill_lattice(geometry, LatticeType::cubic, 0.1);
  EXPECT_EQ(fill.x.size(), 1000u - 216u);
  // At a spacing of 2 the one lattice point is the box's centre, in the cavity.
  EXPECT_THROW(fill_lattice(geometry, LatticeType::cubic, 2.0), std::invalid_argument);
  EXPECT_THROW(fill_lattice(geometry, LatticeType::cubic, 0.0), std::invalid_argument);
}

TEST(ShapeFill, RefusesASpacingThatDoesNotResolveTheShape) {
  ScratchDirectory dir;
  test::write_text(dir / "box.stl", test::stl_text(test::box_surface({0, 0, 0}, {1, 1, 1})));
  const Geometry geometry = load_geometry(dir / "box.stl", {});
  // The lattice is centred in the bounding box: at spacing 0.6 a unit box holds 2 x 2 x 2 points
  // of 0.216 m^3, 1.728 m^3 in all, 73 % over; refused rather than rescaled. The message names the
  // file and the spacing (the usual cause is a spacing or a scale in the wrong unit).
  try {
    fill_lattice(geometry, LatticeType::cubic, 0.6);  // 8 points of 0.216: 1.728, 73 % over
    FAIL() << "a fill 73 % off the shape's volume was accepted";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("box.stl: spacing 0.6"), std::string::npos) << message;
    EXPECT_NE(message.find("does not resolve the shape"), std::string::npos) << message;
  }
  EXPECT_NO_THROW(fill_lattice(geometry, LatticeType::cubic, 0.25));
}

TEST(ParticleSetFile, RoundTrip) {
  ScratchDirectory dir;
  test::write_text(dir / "box.stl", test::stl_text(test::box_surface({0, 0, 0}, {1, 1, 1})));
  const Geometry geometry = load_geometry(dir / "box.stl", {});
  const ShapeFill fill = fill_lattice(geometry, LatticeType::hcp, 0.2);
  write_particle_set(dir / "set.h5", fill, {"box.stl", "hcp", 1.0, "closed surface"}, false);
  EXPECT_THROW(write_particle_set(dir / "set.h5", fill, {}, false), std::runtime_error)
      << "an existing file is kept unless overwrite is asked for";
  ParticleSetInfo info;
  const ShapeFill back = read_particle_set(dir / "set.h5", &info);
  EXPECT_EQ(info.method, "hcp");
  EXPECT_EQ(info.source, "box.stl");
  EXPECT_EQ(back.x, fill.x);
  EXPECT_EQ(back.volume, fill.volume);
  EXPECT_EQ(back.shape_volume, fill.shape_volume);
  EXPECT_EQ(back.raw_volume, fill.raw_volume);
  EXPECT_EQ(back.spacing, 0.2);
  test::write_text(dir / "other.h5", "not hdf5");
  EXPECT_THROW(read_particle_set(dir / "other.h5"), std::runtime_error);
}

}  // namespace
}  // namespace shard
