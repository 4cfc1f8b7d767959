// Body-fitted particle relaxation (particle_relaxation.hpp): relaxed in a sphere's triangle mesh
// (an icosahedron subdivided four times, written as STL), the outer layer stands half a spacing
// under the surface much more closely than the cubic lattice's staircase does, and the kernel
// volumes add up to the enclosed volume; a uniform lattice in a box is nearly a fixed point;
// without the surface's half support the outer layer drifts out onto the surface; a cylinder's
// relaxed eighth, mirrored, gives a fill whose mirror image in its mid plane and in the planes
// through its axis is the fill itself; a file on symmetry planes relaxes its modelled side; and
// the same hold in 2D (plane strain) for a disc, an annulus and a square, and for 2D geometry files
// (a disc, an annulus and an L-shape as Gmsh meshes them, relaxed in their outline), whole and on
// mirror lines.

#include "shard/preprocessor/particle_relaxation.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <numbers>

#include "geometry_test_support.hpp"
#include "shard/preprocessor/clipped_volume.hpp"
#include "shard/preprocessor/outline_distance.hpp"
#include "shard/preprocessor/primitive_distance.hpp"
#include "shard/preprocessor/relaxed_fill.hpp"
#include "shard/preprocessor/shape_fill.hpp"
#include "shard/preprocessor/surface_distance.hpp"

namespace shard {
namespace {

using test::ScratchDirectory;

/// The sphere of radius 1 m as an STL file, loaded.
Geometry sphere_geometry(const ScratchDirectory& dir) {
  test::write_text(dir / "sphere.stl", test::stl_text(test::icosphere(1.0, 4)));
  return load_geometry(dir / "sphere.stl", {});
}

void print(const char* what, const RelaxationReport& r, std::size_t particles) {
  std::printf(
      "[ info ] %s: %zu particles, %d iterations, %.2f s, residual %.3g -> %.3g\n"
      "         surface error RMS %.4f -> %.4f, max %.4f -> %.4f spacings (%zu -> %zu in the "
      "layer), kernel volume error %+.4f\n",
      what, particles, r.iterations, r.seconds, r.residual_before, r.residual_after,
      r.surface_before.rms, r.surface_after.rms, r.surface_before.max, r.surface_after.max,
      r.surface_before.layer, r.surface_after.layer, r.volume_error);
}

// The sphere mesh at R = 10 s. Measured (Release): 4224 particles, 400 iterations, residual 0.121
// -> 0.0038; surface error RMS 0.280 (lattice) -> 0.140 (relaxed) spacings, max 0.45 -> 0.48
// (the max is of a particle of the second layer within a spacing of the surface); kernel volume
// error -0.9 %. (At R = 8 s the RMS falls only to 0.19 of 0.29: the coarser, the more the
// curvature tells.)
TEST(ParticleRelaxation, SphereMeshOuterLayerFitsTheSurface) {
  ScratchDirectory dir;
  const Geometry geometry = sphere_geometry(dir);
  const double s = 0.1;
  const ShapeFill fill = fill_relaxed(geometry, s);
  ASSERT_TRUE(fill.relaxation);
  const RelaxationReport& r = *fill.relaxation;
  print("sphere mesh", r, fill.x.size());
  // The lattice's figure is the lattice fill's own.
  const ShapeFill lattice = fill_lattice(geometry, LatticeType::cubic, s);
  const SurfaceDistance surface(geometry.surface);
  const SurfaceError staircase = surface_error(lattice.x, s, surface);
  EXPECT_DOUBLE_EQ(staircase.rms, r.surface_before.rms);
  EXPECT_EQ(lattice.x.size(), fill.x.size());
  EXPECT_LT(r.residual_after, 0.1 * r.residual_before);
  // Accepted: the relaxed outer layer's RMS error at most 0.6 of the lattice's.
  EXPECT_LT(r.surface_after.rms, 0.6 * r.surface_before.rms);
  // Accepted: the kernel volumes within 2 % of the enclosed volume.
  EXPECT_LT(std::abs(r.volume_error), 0.02);
  EXPECT_NEAR(r.kernel_volume, (1.0 + r.volume_error) * geometry.volume, 1e-9 * geometry.volume);
  double total = 0.0;
  for (const double v : fill.volume)
    total += v;
  EXPECT_NEAR(total, geometry.volume, 1e-9 * geometry.volume);
  for (const Vec<3>& x : fill.x) {
    Vec<3> normal;
    EXPECT_LE(surface(x, normal), 1e-9) << "a particle outside the surface";
  }
}

// The sphere mesh at R = 10 s, as a half and a quarter model: on the symmetry plane x = 0, then on
// x = 0 and y = 0, only the modelled side is filled and relaxed, with the planes as mirrors. Its
// volumes add up to that side's volume (half, a quarter of the sphere's: the icosphere is
// symmetric about the coordinate planes), none lies within a quarter spacing of a plane (the
// case builder's rule), and the outer layer fits the surface as the whole's does. Measured
// (Release, one thread): the half 2112 particles, 400 iterations, 7.7 s, surface error RMS 0.280
// -> 0.134, kernel volume error -0.9 %; the quarter 1056, 400, 4.0 s, 0.280 -> 0.128, -0.9 %
// (the whole: 0.280 -> 0.140).
TEST(ParticleRelaxation, SphereMeshOnSymmetryPlanesRelaxesTheModelledSide) {
  ScratchDirectory dir;
  const Geometry geometry = sphere_geometry(dir);
  const double s = 0.1;
  const std::size_t whole = fill_lattice(geometry, LatticeType::cubic, s).x.size();
  const SurfaceDistance surface(geometry.surface);
  for (const std::size_t planes : {1u, 2u}) {
    RelaxationOptions options;
    options.mirrors.push_back({Vec<3>::Zero(), Vec<3>::UnitX()});
    if (planes == 2) options.mirrors.push_back({Vec<3>(0.3, 0, 0), Vec<3>::UnitY()});
    const ShapeFill fill = fill_relaxed(geometry, s, options);
    ASSERT_TRUE(fill.relaxation);
    const RelaxationReport& r = *fill.relaxation;
    print(planes == 1 ? "sphere mesh, half" : "sphere mesh, quarter", r, fill.x.size());
    const double part = geometry.volume / (planes == 1 ? 2.0 : 4.0);
    EXPECT_NEAR(fill.shape_volume, part, 1e-12 * part);
    EXPECT_EQ(fill.x.size(), whole / (planes == 1 ? 2 : 4));
    double total = 0.0;
    for (const double v : fill.volume)
      total += v;
    EXPECT_NEAR(total, part, 1e-9 * part);
    EXPECT_LT(r.surface_after.rms, 0.6 * r.surface_before.rms);
    EXPECT_LT(std::abs(r.volume_error), 0.02);
    for (const Vec<3>& x : fill.x) {
      Vec<3> normal;
      EXPECT_LE(surface(x, normal), 1e-9) << "a particle outside the surface";
      EXPECT_GT(x[0], 0.25 * s) << "a particle within a quarter spacing of x = 0, or behind it";
      if (planes == 2) {
        EXPECT_GT(x[1], 0.25 * s);
      }
    }
  }
}

// The volume a relaxed fill on mirrors scales its particles to (clipped_volume.hpp): a box 2 x 1 x
// 1 from the origin cut off-centre by x = 0.5 and y = 0.25 keeps 1.5 x 0.75 x 1; the planes
// through a point off the box keep the same; no plane keeps the whole.
TEST(ParticleRelaxation, ClippedVolumeOfABox) {
  const TriangleSurface box = test::box_surface(Vec<3>::Zero(), Vec<3>(2, 1, 1));
  const std::vector<MirrorPlane> planes = {{Vec<3>(0.5, 7, -3), Vec<3>::UnitX()},
                                           {Vec<3>(-1, 0.25, 9), Vec<3>::UnitY()}};
  EXPECT_NEAR(clipped_volume(box, planes), 1.5 * 0.75, 1e-14);
  EXPECT_NEAR(clipped_volume(box, std::span(planes).first(1)), 1.5, 1e-14);
  EXPECT_NEAR(clipped_volume(box, {}), 2.0, 1e-14);
  const std::vector<MirrorPlane> slanted = {{Vec<3>::Zero(), Vec<3>::UnitX()},
                                            {Vec<3>::Zero(), Vec<3>(1, 1, 0).normalized()}};
  EXPECT_THROW(clipped_volume(box, slanted), std::invalid_argument);
}

/// 10^3 particles of the cubic lattice filling the unit box, the first layer half a spacing in.
std::vector<Vec<3>> box_lattice(double s) {
  std::vector<Vec<3>> x;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 10; ++k)
        x.emplace_back(s * (i + 0.5), s * (j + 0.5), s * (k + 0.5));
  return x;
}

// A uniform lattice whose outer layer stands half a spacing in: the surface's half support
// cancels the boundary's pull. Measured: residual 0.062 with it, 0.86 without (a sphere's lattice
// has 0.12); after 20 iterations the particles moved 0.026 spacings RMS, 0.13 at most. (A simple
// cubic lattice is an equilibrium of the relaxation but not its minimum: left to run for hundreds
// of iterations the box's lattice rearranges, as any repulsive packing would.)
TEST(ParticleRelaxation, UniformLatticeInABoxIsNearlyAFixedPoint) {
  const double s = 0.1, L = 1.0;
  const SurfaceDistance surface(test::box_surface(Vec<3>::Zero(), Vec<3>::Constant(L)));
  std::vector<Vec<3>> x = box_lattice(s);
  const std::vector<Vec<3>> start = x;
  std::vector<double> volume;
  RelaxationOptions options;
  options.max_iterations = 20;
  const RelaxationReport r = relax_particles(x, volume, s, L * L * L, surface, options);
  print("box lattice", r, x.size());
  double largest = 0.0, sum2 = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double d = (x[i] - start[i]).norm() / s;
    largest = std::max(largest, d);
    sum2 += d * d;
  }
  const double rms = std::sqrt(sum2 / static_cast<double>(x.size()));
  std::printf("[ info ] box lattice: moved RMS %.4f, max %.4f spacings\n", rms, largest);

  std::vector<Vec<3>> y = box_lattice(s);
  options.surface_term = false;
  options.max_iterations = 0;
  const RelaxationReport without = relax_particles(y, volume, s, L * L * L, surface, options);
  std::printf("[ info ] box lattice without the surface term: residual %.4f\n",
              without.residual_before);
  EXPECT_LT(r.residual_before, 0.1 * without.residual_before);
  EXPECT_LT(rms, 0.05);
  EXPECT_LT(largest, 0.2);
  EXPECT_LT(r.surface_after.rms, 0.05);
}

// The ball of radius 10 s, relaxed (its octant on three mirrors): with the surface's half support
// the outer layer stands 0.4 s in (RMS error 0.12 s, the lattice's 0.28 s); without it the layer
// is drawn out onto the surface (measured RMS 0.50: every particle of the layer at the surface).
TEST(ParticleRelaxation, WithoutTheSurfaceTermTheOuterLayerDrifts) {
  const SphereShape sphere(Vec<3>::Zero(), 1.0);
  const PrimitiveFill<3> with = fill_relaxed(sphere, 0.1);
  print("ball", *with.relaxation, with.x.size());
  RelaxationOptions options;
  options.surface_term = false;
  const PrimitiveFill<3> without = fill_relaxed(sphere, 0.1, options);
  print("ball without the surface term", *without.relaxation, without.x.size());
  EXPECT_LT(with.relaxation->surface_after.rms, 0.2);
  EXPECT_GT(without.relaxation->surface_after.rms, 0.4);
  EXPECT_GT(without.relaxation->surface_after.rms, 2.0 * with.relaxation->surface_after.rms);
}

// A cylinder of radius 6 s and length 20 s, relaxed as one eighth on mirrors in its exact signed
// distance (its rims are edges). Measured: 2240 particles, 361 iterations, 0.6 s, residual 0.14 ->
// 0.0014, surface error RMS 0.196 -> 0.121 spacings, kernel volume error -1.7 % (relaxed whole,
// before the mirrors: 400 iterations, 0.196 -> 0.116, -1.6 %). Accepted: the relaxed layer's RMS
// error at most 0.75 of the lattice's, the kernel volumes within 3 %.
TEST(ParticleRelaxation, CylinderOuterLayerFitsTheSurface) {
  const double s = 0.05;
  const CylinderShape cylinder(Vec<3>::Zero(), Vec<3>::UnitZ(), 0.3, 1.0);
  const PrimitiveFill<3> fill = fill_relaxed(cylinder, s);
  ASSERT_TRUE(fill.relaxation);
  const RelaxationReport& r = *fill.relaxation;
  print("cylinder", r, fill.x.size());
  EXPECT_LT(r.surface_after.rms, 0.75 * r.surface_before.rms);
  EXPECT_LT(std::abs(r.volume_error), 0.03);
  double total = 0.0;
  for (const double v : fill.volume)
    total += v;
  EXPECT_NEAR(total, cylinder.volume(), 1e-9 * cylinder.volume());
  const CylinderDistance surface(cylinder);
  for (const Vec<3>& x : fill.x) {
    Vec<3> normal;
    EXPECT_LE(surface(x, normal), 1e-9) << "a particle outside the cylinder";
  }
}

/// The largest distance, in spacings, from the image map(x_i) of a particle to the particle
/// nearest it (brute force): 0 when the fill is its own image.
template <class Map>
double largest_image_miss(const std::vector<Vec<3>>& x, double spacing, Map map) {
  double largest = 0.0;
  for (const Vec<3>& xi : x) {
    const Vec<3> image = map(xi);
    double nearest = std::numeric_limits<double>::infinity();
    for (const Vec<3>& xj : x)
      nearest = std::min(nearest, (xj - image).squaredNorm());
    largest = std::max(largest, std::sqrt(nearest) / spacing);
  }
  return largest;
}

// The Taylor bar D1 at 0.8 mm (radius 3.2 mm, length 32.4 mm, standing on z = 0;
// docs/validation.md), relaxed as one eighth on mirrors: the fill is its own mirror image in x = 0,
// y = 0 (the quarter model's symmetry planes) and in the mid plane z = L/2, to 1e-12 s, as a
// quarter model needs; the relaxed particles stay inside, none within a quarter spacing of a plane
// through the axis (case_builder's rule for symmetry planes). Measured (Release, one thread): 2080
// particles (260 in the eighth), 314 iterations, 0.7 s, surface error RMS 0.201 -> 0.139, max 0.31
// -> 0.44, kernel volume error -0.6 %.
TEST(ParticleRelaxation, CylinderIsMirrorSymmetricAboutItsAxisPlanesAndMidPlane) {
  const double s = 0.0008, L = 0.0324;
  const CylinderShape bar(Vec<3>::Zero(), Vec<3>::UnitZ(), 0.0032, L);
  const PrimitiveFill<3> fill = fill_relaxed(bar, s);
  ASSERT_TRUE(fill.relaxation);
  print("Taylor bar D1", *fill.relaxation, fill.x.size());
  EXPECT_EQ(fill.x.size(), 2080u);
  EXPECT_LT(fill.relaxation->surface_after.rms, fill.relaxation->surface_before.rms);
  EXPECT_LT(largest_image_miss(fill.x, s, [](Vec<3> x) { return Vec<3>(-x[0], x[1], x[2]); }),
            1e-12);
  EXPECT_LT(largest_image_miss(fill.x, s, [](Vec<3> x) { return Vec<3>(x[0], -x[1], x[2]); }),
            1e-12);
  EXPECT_LT(largest_image_miss(fill.x, s, [&](Vec<3> x) { return Vec<3>(x[0], x[1], L - x[2]); }),
            1e-12);
  // Not trivially so: the relaxation moved the particles off the lattice.
  EXPECT_GT(fill.relaxation->iterations, 10);
  const CylinderDistance surface(bar);
  for (const Vec<3>& x : fill.x) {
    Vec<3> normal;
    EXPECT_LE(surface(x, normal), 1e-9 * s) << "a particle outside the bar";
    EXPECT_GT(std::min(std::abs(x[0]), std::abs(x[1])), 0.25 * s)
        << "a particle within a quarter spacing of a plane through the axis";
  }
}

// A tube on a tilted axis: its fill is its own image in the mid plane and under the half turn
// about the axis (two reflections in perpendicular planes through it, whichever they are).
// Measured: 1872 particles, 400 iterations, 1.6 s, surface error RMS 0.247 -> 0.229 (a wall four
// spacings thick), kernel volume error -0.03 %.
TEST(ParticleRelaxation, TiltedTubeIsSymmetricAboutItsMidPlaneAndAxis) {
  const double s = 0.05;
  const CylinderShape tube(Vec<3>(0.1, -0.2, 0.3), Vec<3>(1, 2, 3), 0.4, 0.6, 0.2);
  const PrimitiveFill<3> fill = fill_relaxed(tube, s);
  print("tilted tube", *fill.relaxation, fill.x.size());
  const Vec<3> c = tube.centre(), a = tube.axis;
  EXPECT_LT(
      largest_image_miss(fill.x, s, [&](Vec<3> x) { return Vec<3>(x - 2.0 * (x - c).dot(a) * a); }),
      1e-12);
  EXPECT_LT(largest_image_miss(fill.x, s,
                               [&](Vec<3> x) {
                                 const Vec<3> d = x - c;
                                 return Vec<3>(c + 2.0 * d.dot(a) * a - d);
                               }),
            1e-12);
  double total = 0.0;
  for (const double v : fill.volume)
    total += v;
  EXPECT_NEAR(total, tube.volume(), 1e-9 * tube.volume());
  const CylinderDistance surface(tube);
  for (const Vec<3>& x : fill.x) {
    Vec<3> normal;
    EXPECT_LE(surface(x, normal), 1e-9 * s) << "a particle outside the tube";
  }
}

// Plane strain (2D): the disc of radius 10 s, relaxed as a quadrant on two mirror lines with the
// 2D kernel and its surface term, fits its outline as the ball does its surface; its areas add up
// to pi R^2; it is its own mirror image in the lines through its centre; without S the outer
// layer is drawn out onto the outline. Measured (Release, one thread): 316 particles (79 in the
// quadrant), 213 iterations, 0.3 s, residual 0.11 -> 0.0011, surface error RMS 0.257 -> 0.062,
// max 0.42 -> 0.13, kernel area error -1.3 %; without S RMS 0.498, +3.0 %.
TEST(ParticleRelaxation, DiscOutlineFitsAndWithoutTheSurfaceTermDrifts) {
  const double s = 0.1;
  const DiscShape disc(Vec<2>(0.3, -0.2), 1.0);
  const PrimitiveFill<2> fill = fill_relaxed(disc, s);
  ASSERT_TRUE(fill.relaxation);
  const RelaxationReport& r = *fill.relaxation;
  print("disc", r, fill.x.size());
  EXPECT_LT(r.residual_after, 0.1 * r.residual_before);
  EXPECT_LT(r.surface_after.rms, 0.6 * r.surface_before.rms);
  EXPECT_LT(std::abs(r.volume_error), 0.02);
  double total = 0.0;
  for (const double a : fill.volume)
    total += a;
  EXPECT_NEAR(total, disc.volume(), 1e-9 * disc.volume());
  const DiscDistance outline(disc);
  std::vector<Vec<3>> in_space;  // for largest_image_miss
  for (const Vec<2>& x : fill.x) {
    Vec<2> normal;
    EXPECT_LE(outline(x, normal), 1e-9 * s) << "a particle outside the disc";
    in_space.emplace_back(x[0], x[1], 0.0);
  }
  const Vec<2> c = disc.centre;
  EXPECT_LT(largest_image_miss(in_space, s,
                               [&](Vec<3> x) { return Vec<3>(2.0 * c[0] - x[0], x[1], 0.0); }),
            1e-12);
  EXPECT_LT(largest_image_miss(in_space, s,
                               [&](Vec<3> x) { return Vec<3>(x[0], 2.0 * c[1] - x[1], 0.0); }),
            1e-12);

  RelaxationOptions options;
  options.surface_term = false;
  const PrimitiveFill<2> without = fill_relaxed(disc, s, options);
  print("disc without the surface term", *without.relaxation, without.x.size());
  EXPECT_GT(without.relaxation->surface_after.rms, 0.4);
  EXPECT_GT(without.relaxation->surface_after.rms, 2.0 * r.surface_after.rms);
}

// An annulus (radii 1 and 0.6 at 0.05: a ring eight spacings wide) fits both its outlines.
// Measured: 816 particles, 400 iterations, 3.1 s, surface error RMS 0.314 -> 0.138, max 0.48 ->
// 0.34, kernel area error -1.1 %.
TEST(ParticleRelaxation, AnnulusFitsBothOutlines) {
  const double s = 0.05;
  const DiscShape annulus(Vec<2>::Zero(), 1.0, 0.6);
  const PrimitiveFill<2> fill = fill_relaxed(annulus, s);
  const RelaxationReport& r = *fill.relaxation;
  print("annulus", r, fill.x.size());
  EXPECT_LT(r.surface_after.rms, 0.6 * r.surface_before.rms);
  EXPECT_LT(std::abs(r.volume_error), 0.03);
  const DiscDistance outline(annulus);
  for (const Vec<2>& x : fill.x) {
    Vec<2> normal;
    EXPECT_LE(outline(x, normal), 1e-9 * s) << "a particle outside the annulus";
  }
}

/// A Gmsh script (OpenCASCADE) of one planar face, loaded as a 2D body's shape at spacing s (Gmsh
/// meshes it with elements of the spacing, gmsh_import.hpp).
PlanarShape planar_geo(const ScratchDirectory& dir, const std::string& name,
                       const std::string& face, double s) {
  test::write_text(dir / name, "SetFactory(\"OpenCASCADE\");\n" + face);
  GeometryOptions options;
  options.spacing = s;
  return load_planar_shape(dir / name, options);
}

/// The relative error of the lattice's area (points x s^2) against the shape's, before scaling.
double lattice_area_error(const AreaFill& lattice, const PlanarShape& shape) {
  return lattice.raw_area / shape.area - 1.0;
}

/// sum of the areas
double total_area(const AreaFill& fill) {
  double total = 0.0;
  for (const double a : fill.area)
    total += a;
  return total;
}

// The disc of radius 10 s as a 2D geometry file (a `.geo` disk, meshed by Gmsh with edges of
// about s: a 63-gon whose chords lie s^2 / 8R = s / 80 inside the circle at most), relaxed whole
// in its outline. Its square lattice is the primitive disc's (the points (i + 1/2) s from the
// centre: the mesh's box is the disc's to the chords' sagitta), so the fill must match the
// primitive's relaxed quadrants (DiscOutlineFitsAndWithoutTheSurfaceTermDrifts) within what the
// polygon and the whole relaxation against mirrored quadrants change: the outer layer's RMS within
// 0.03 spacings of the primitive's (about twice the sagitta plus the layer's own scatter), the
// kernel area error within 0.5 % of it. The surface RMS falls to under 0.6 of the lattice's, the
// areas add up to the exact (CAD) area, and no particle leaves the outline. Measured (Release, one
// thread): see docs/preprocessor.md, "Relaxed fill".
TEST(ParticleRelaxation, DiscFileFitsItsOutlineAsThePrimitiveDiscDoes) {
  ScratchDirectory dir;
  const double s = 0.1;
  const PlanarShape shape = planar_geo(dir, "disc.geo", "Disk(1) = {0.3, -0.2, 0, 1.0};\n", s);
  EXPECT_EQ(shape.area_source, VolumeSource::cad);
  const AreaFill fill = fill_relaxed(shape, s);
  ASSERT_TRUE(fill.relaxation);
  const RelaxationReport& r = *fill.relaxation;
  print("disc file", r, fill.x.size());
  const AreaFill lattice = fill_area_lattice(shape, LatticeType::cubic, s);
  const OutlineDistance outline(outline_of(shape.mesh));
  EXPECT_DOUBLE_EQ(surface_error(lattice.x, s, outline).rms, r.surface_before.rms);
  std::printf("[ info ] disc file: lattice area error %+.4f, kernel area error %+.4f\n",
              lattice_area_error(lattice, shape), r.volume_error);
  EXPECT_LT(r.residual_after, 0.1 * r.residual_before);
  EXPECT_LT(r.surface_after.rms, 0.6 * r.surface_before.rms);
  EXPECT_NEAR(total_area(fill), shape.area, 1e-9 * shape.area);
  EXPECT_EQ(fill.shape_area, shape.area);
  const DiscShape disc(Vec<2>(0.3, -0.2), 1.0);
  const PrimitiveFill<2> primitive = fill_relaxed(disc, s);
  EXPECT_EQ(fill.x.size(), primitive.x.size());
  EXPECT_NEAR(r.surface_after.rms, primitive.relaxation->surface_after.rms, 0.03);
  EXPECT_NEAR(r.volume_error, primitive.relaxation->volume_error, 0.005);
  const DiscDistance circle(disc);
  for (const Vec<2>& x : fill.x) {
    Vec<2> normal;
    EXPECT_LE(outline(x, normal), 1e-9 * s) << "a particle outside the outline";
    EXPECT_LE(circle(x, normal), 1e-9 * s) << "a particle outside the disc";
  }
}

// The annulus of radii 1 and 0.6 at 0.05 (a ring eight spacings wide) as a `.geo` disk minus a
// disk, relaxed in both its outlines: the RMS falls to under 0.6 of the lattice's, the kernel
// area error is smaller than the lattice's, and both come within 0.03 spacings, resp. 0.5 %, of
// the primitive annulus's relaxed fill (AnnulusFitsBothOutlines; the polygons' sagitta is s / 160
// outside, s / 96 at the hole).
TEST(ParticleRelaxation, AnnulusFileFitsBothOutlinesAsThePrimitiveDoes) {
  ScratchDirectory dir;
  const double s = 0.05;
  const PlanarShape shape = planar_geo(dir, "ring.geo",
                                       "Disk(1) = {0, 0, 0, 1.0};\nDisk(2) = {0, 0, 0, 0.6};\n"
                                       "BooleanDifference{ Surface{1}; Delete; }{ Surface{2}; "
                                       "Delete; }\n",
                                       s);
  const AreaFill fill = fill_relaxed(shape, s);
  const RelaxationReport& r = *fill.relaxation;
  print("annulus file", r, fill.x.size());
  const AreaFill lattice = fill_area_lattice(shape, LatticeType::cubic, s);
  std::printf("[ info ] annulus file: lattice area error %+.4f, kernel area error %+.4f\n",
              lattice_area_error(lattice, shape), r.volume_error);
  EXPECT_LT(r.surface_after.rms, 0.6 * r.surface_before.rms);
  EXPECT_LT(std::abs(r.volume_error), std::abs(lattice_area_error(lattice, shape)));
  EXPECT_NEAR(total_area(fill), shape.area, 1e-9 * shape.area);
  const DiscShape annulus(Vec<2>::Zero(), 1.0, 0.6);
  const PrimitiveFill<2> primitive = fill_relaxed(annulus, s);
  EXPECT_NEAR(r.surface_after.rms, primitive.relaxation->surface_after.rms, 0.03);
  EXPECT_NEAR(r.volume_error, primitive.relaxation->volume_error, 0.005);
  const OutlineDistance outline(outline_of(shape.mesh));
  for (const Vec<2>& x : fill.x) {
    Vec<2> normal;
    EXPECT_LE(outline(x, normal), 1e-9 * s) << "a particle outside the outline";
  }
}

/// The exact inside test of the L-shape [0, 2] x [0, 1] + [0, 1] x [0, 2]: the signed distance
/// of the union of its two rectangles (the smaller of theirs), <= 0 inside.
double l_shape_phi(const Vec<2>& x) {
  const auto box = [&](const Vec<2>& lo, const Vec<2>& hi) {
    const Vec<2> c = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    const Vec<2> q = (x - c).cwiseAbs() - half;
    return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
  };
  return std::min(box({0, 0}, {2, 1}), box({0, 0}, {1, 2}));
}

// A non-convex outline: the L-shape of arms 1 wide and 2 long (area 3), turned by 30 degrees so
// that the square lattice cuts its edges in a staircase, as a `.msh` of Gmsh's triangles, at s =
// 0.05. Relaxed whole: no particle leaves the L (checked by the exact union of its rectangles in
// the L's own frame, not by the outline's distance), the outer layer's RMS falls to under 0.6 of
// the lattice's, the areas add up to 3. On the mirror line through the lower arm's middle (the
// L's y = 0.5; its modelled side the upper arm and the lower arm's upper half, area 2): the same,
// every particle more than a quarter spacing from the line (the case builder's rule). There the
// lattice is laid in the line's frame, along the L's edges and half a spacing in from them, which
// the relaxation cannot much improve: the RMS stays under 0.1 (a flat layer settles 0.475 s in,
// docs/preprocessor.md; the rest is the corners).
TEST(ParticleRelaxation, LShapeFileKeepsEveryParticleInsideWholeAndOnAMirrorLine) {
  ScratchDirectory dir;
  const double s = 0.05, turn = std::numbers::pi / 6.0;
  const Eigen::Rotation2D<double> rotation(turn);
  test::write_with_gmsh(
      dir / "l.msh",
      [&] {
        const Vec<2> corners[6] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
        std::vector<int> points, lines;
        for (const Vec<2>& c : corners) {
          const Vec<2> x = rotation * c;
          points.push_back(gmsh::model::occ::addPoint(x[0], x[1], 0));
        }
        for (std::size_t k = 0; k < points.size(); ++k)
          lines.push_back(gmsh::model::occ::addLine(points[k], points[(k + 1) % points.size()]));
        gmsh::model::occ::addPlaneSurface({gmsh::model::occ::addCurveLoop(lines)});
        gmsh::option::setNumber("Mesh.MeshSizeMax", 0.1);
      },
      2);
  const PlanarShape shape = load_planar_shape(dir / "l.msh", {});
  EXPECT_NEAR(shape.area, 3.0, 1e-12);
  for (const int lines : {0, 1}) {
    RelaxationOptions options;
    const Vec<2> point = rotation * Vec<2>(0, 0.5), normal = rotation * Vec<2>(0, 1);
    if (lines == 1)
      options.mirrors.push_back({Vec<3>(point[0], point[1], 0), Vec<3>(normal[0], normal[1], 0)});
    const AreaFill fill = fill_relaxed(shape, s, options);
    const RelaxationReport& r = *fill.relaxation;
    print(lines == 0 ? "L-shape file" : "L-shape file on a mirror line", r, fill.x.size());
    const double part = lines == 0 ? 3.0 : 2.0;
    EXPECT_NEAR(fill.shape_area, part, 1e-12);
    EXPECT_NEAR(total_area(fill), part, 1e-9 * part);
    if (lines == 0)
      EXPECT_LT(r.surface_after.rms, 0.6 * r.surface_before.rms);
    else
      EXPECT_LT(r.surface_after.rms, 0.1);
    EXPECT_LT(std::abs(r.volume_error), 0.03);
    for (const Vec<2>& x : fill.x) {
      const Vec<2> local = rotation.inverse() * x;
      ASSERT_LE(l_shape_phi(local), 1e-9 * s) << "a particle outside the L at " << x.transpose();
      if (lines == 1) ASSERT_GT(local[1], 0.5 + 0.25 * s) << "a particle behind the line";
    }
  }
}

// The disc file on the two mirror lines through its centre: its quadrant is laid on the
// primitive's lattice ((i + 1/2) s from the lines) and relaxed on the same mirrors, so it matches
// the primitive disc's relaxed quadrant: the same count (79), the RMS within 0.03 spacings; its
// areas add up to the clipped outline's area scaled to the CAD disc's, a quarter of pi R^2 to
// within the mesh's asymmetry between quadrants (< 1e-3: the 63-gon's whole deficit is 0.17 %).
TEST(ParticleRelaxation, DiscFileOnMirrorLinesMatchesThePrimitiveQuadrant) {
  ScratchDirectory dir;
  const double s = 0.1;
  const PlanarShape shape = planar_geo(dir, "disc.geo", "Disk(1) = {0.3, -0.2, 0, 1.0};\n", s);
  RelaxationOptions options;
  options.mirrors = {{Vec<3>(0.3, 0, 0), Vec<3>::UnitX()}, {Vec<3>(0, -0.2, 0), Vec<3>::UnitY()}};
  const AreaFill fill = fill_relaxed(shape, s, options);
  const RelaxationReport& r = *fill.relaxation;
  print("disc file, quadrant", r, fill.x.size());
  const PrimitiveFill<2> primitive = fill_relaxed(DiscShape(Vec<2>(0.3, -0.2), 1.0), s);
  EXPECT_EQ(4 * fill.x.size(), primitive.x.size());
  EXPECT_NEAR(r.surface_after.rms, primitive.relaxation->surface_after.rms, 0.03);
  EXPECT_NEAR(fill.shape_area, 0.25 * std::numbers::pi, 1e-3 * 0.25 * std::numbers::pi);
  EXPECT_NEAR(total_area(fill), fill.shape_area, 1e-9 * fill.shape_area);
  for (const Vec<2>& x : fill.x) {
    EXPECT_GT(x[0], 0.3 + 0.25 * s);
    EXPECT_GT(x[1], -0.2 + 0.25 * s);
    EXPECT_LE((x - Vec<2>(0.3, -0.2)).norm(), 1.0);
  }
  // A line that leaves nothing of the shape is refused.
  options.mirrors = {{Vec<3>(2.0, 0, 0), Vec<3>::UnitX()}};
  EXPECT_THROW(fill_relaxed(shape, s, options), std::invalid_argument);
}

/// The exact signed distance of the square [0, L]^2.
class SquareDistance final : public PlanarSignedDistance {
 public:
  explicit SquareDistance(double L) : L_(L) {}
  double operator()(const Vec<2>& x, Vec<2>& normal) const override {
    const Vec<2> q = (x - Vec<2>::Constant(0.5 * L_)).cwiseAbs() - Vec<2>::Constant(0.5 * L_);
    const Vec<2> sign(x[0] < 0.5 * L_ ? -1.0 : 1.0, x[1] < 0.5 * L_ ? -1.0 : 1.0);
    if (q.maxCoeff() > 0.0) {
      const Vec<2> out = q.cwiseMax(0.0);
      normal = out.cwiseProduct(sign).normalized();
      return out.norm();
    }
    const int d = q[0] > q[1] ? 0 : 1;
    normal = Vec<2>::Zero();
    normal[d] = sign[d];
    return q[d];
  }

 private:
  double L_;
};

// The 2D counterpart of the box: a square lattice of 20 x 20 in the unit square, half a spacing
// in, is nearly a fixed point with S, and far from one without it. Measured: residual 0.030 with
// S, 0.52 without; 20 iterations move the particles 0.014 s RMS, 0.059 s at most.
TEST(ParticleRelaxation, SquareLatticeInASquareIsNearlyAFixedPoint) {
  const double s = 0.05, L = 1.0;
  const SquareDistance outline(L);
  const auto lattice = [&] {
    std::vector<Vec<2>> x;
    for (int i = 0; i < 20; ++i)
      for (int j = 0; j < 20; ++j)
        x.emplace_back(s * (i + 0.5), s * (j + 0.5));
    return x;
  };
  std::vector<Vec<2>> x = lattice();
  const std::vector<Vec<2>> start = x;
  std::vector<double> area;
  RelaxationOptions options;
  options.max_iterations = 20;
  const RelaxationReport r = relax_particles(x, area, s, L * L, outline, options);
  print("square lattice", r, x.size());
  double largest = 0.0, sum2 = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double d = (x[i] - start[i]).norm() / s;
    largest = std::max(largest, d);
    sum2 += d * d;
  }
  const double rms = std::sqrt(sum2 / static_cast<double>(x.size()));
  std::printf("[ info ] square lattice: moved RMS %.4f, max %.4f spacings\n", rms, largest);
  std::vector<Vec<2>> y = lattice();
  options.surface_term = false;
  options.max_iterations = 0;
  const RelaxationReport without = relax_particles(y, area, s, L * L, outline, options);
  std::printf("[ info ] square lattice without the surface term: residual %.4f\n",
              without.residual_before);
  EXPECT_LT(r.residual_before, 0.1 * without.residual_before);
  EXPECT_LT(rms, 0.05);
  EXPECT_LT(largest, 0.2);
  EXPECT_LT(r.surface_after.rms, 0.05);
}

}  // namespace
}  // namespace shard
