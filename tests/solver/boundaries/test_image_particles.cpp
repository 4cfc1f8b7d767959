// Image particles of symmetry planes and periodic boundaries: the reflections and translations,
// which particles get images (corner images included), how each field is carried over, the
// wrapping into the periodic cell, and the refusals.
#include "shard/boundaries/image_particles.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <stdexcept>

#include "support/lattice.hpp"

namespace shard {
namespace {

SymmetryPlane<2> plane_2d(Vec<2> point, Vec<2> normal) {
  return {point, normal.normalized()};
}

TEST(SymmetryPlane, ReflectsPointsVectorsAndTensors) {
  const auto plane = plane_2d(Vec<2>(0.0, 0.0), Vec<2>(1.0, 0.0));
  EXPECT_EQ(plane.mirror_point(Vec<2>(1.0, 2.0)), Vec<2>(-1.0, 2.0));
  EXPECT_EQ(plane.mirror_vector(Vec<2>(3.0, 4.0)), Vec<2>(-3.0, 4.0));
  Mat<2> s;
  s << 1.0, 2.0, 2.0, 5.0;
  Mat<2> expected;
  expected << 1.0, -2.0, -2.0, 5.0;
  EXPECT_EQ(plane.mirror_tensor(s), expected);

  // An oblique plane through (1, 1): mirroring twice is the identity, distances change sign,
  // lengths and the tensor's invariants are kept.
  const auto oblique = plane_2d(Vec<2>(1.0, 1.0), Vec<2>(0.6, 0.8));
  const Vec<2> x(3.0, -2.0), u(-1.5, 0.25);
  EXPECT_NEAR((oblique.mirror_point(oblique.mirror_point(x)) - x).norm(), 0.0, 1e-14);
  EXPECT_NEAR(oblique.distance(oblique.mirror_point(x)), -oblique.distance(x), 1e-14);
  EXPECT_NEAR(oblique.mirror_vector(u).norm(), u.norm(), 1e-14);
  const Mat<2> mirrored = oblique.mirror_tensor(s);
  EXPECT_NEAR(mirrored.trace(), s.trace(), 1e-14);
  EXPECT_NEAR(mirrored.determinant(), s.determinant(), 1e-13);
  // The normal-normal component is kept, the normal-tangential one changes sign.
  const Vec<2> n = oblique.normal, t(-n[1], n[0]);
  EXPECT_NEAR(n.dot(mirrored * n), n.dot(s * n), 1e-14);
  EXPECT_NEAR(t.dot(mirrored * n), -t.dot(s * n), 1e-14);
}

/// A 10 x 10 block on [0, 1]^2 with a velocity and a stress that differ per particle.
Particles<2> block() {
  auto p = testing::lattice_particles<2>(10, 0.1, 1.3);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.v[i] = Vec<2>(1.0 + p.x[i][0], 2.0 + p.x[i][1]);
    p.S[i] << 1.0 + p.x[i][0], 3.0 + p.x[i][1], 3.0 + p.x[i][1], -1.0 - p.x[i][0];
    p.e[i] = 10.0 * static_cast<double>(i);
    p.material[i] = 1;
  }
  return p;
}

TEST(ImageParticles, MirrorsTheLayerOfEachPlaneAndTheCorner) {
  auto p = block();
  const std::size_t n = p.size();
  ImageParticles<2> mirrors(
      {plane_2d(Vec<2>::Zero(), Vec<2>(1, 0)), plane_2d(Vec<2>::Zero(), Vec<2>(0, 1))}, {}, n);
  mirrors.select(p, 0.25);
  // Two columns (x = 0.05, 0.15) and two rows, and the 2 x 2 corner images of the first
  // plane's ghosts in the second plane.
  ASSERT_EQ(mirrors.ghost_count(), 20u + 20u + 4u);
  ASSERT_EQ(p.size(), n + 44u);
  int corners = 0;
  for (std::size_t g = 0; g < mirrors.ghost_count(); ++g) {
    const std::size_t k = n + g;
    const std::size_t real = mirrors.source(g);
    ASSERT_LT(real, n);
    // The map's Q: diag(-1, 1), diag(1, -1), or both reflections at the corner.
    const Vec<2> flip = mirrors.map(g).Q.diagonal();
    ASSERT_EQ(mirrors.map(g).Q, Mat<2>(flip.asDiagonal()));
    ASSERT_EQ(mirrors.map(g).t, Vec<2>::Zero());
    const bool corner = flip == Vec<2>(-1.0, -1.0);
    if (corner) {
      ++corners;
      EXPECT_GE(g, 40u) << "a corner image comes after the images of both planes";
    } else {
      EXPECT_EQ(flip[0] * flip[1], -1.0);
      EXPECT_EQ(flip[0] == -1.0, g < 20u) << "the first plane's images come first";
    }
    EXPECT_EQ(p.x[k], p.x[real].cwiseProduct(flip));
    EXPECT_EQ(p.v[k], p.v[real].cwiseProduct(flip));
    // Diagonal components are kept; the shear changes sign once per reflection.
    EXPECT_EQ(p.S[k](0, 0), p.S[real](0, 0));
    EXPECT_EQ(p.S[k](1, 1), p.S[real](1, 1));
    EXPECT_EQ(p.S[k](0, 1), p.S[real](0, 1) * flip[0] * flip[1]);
    EXPECT_EQ(p.e[k], p.e[real]);
    EXPECT_EQ(p.m[k], p.m[real]);
    EXPECT_EQ(p.material[k], 1);
    EXPECT_EQ(p.id[k], p.id[real]);
  }
  EXPECT_EQ(corners, 4);
}

TEST(ImageParticles, RefreshFollowsTheRealParticlesAndRemoveDropsTheGhosts) {
  auto p = block();
  const std::size_t n = p.size();
  ImageParticles<2> mirrors({plane_2d(Vec<2>::Zero(), Vec<2>(1, 0))}, {}, n);
  mirrors.select(p, 0.15);
  ASSERT_EQ(mirrors.ghost_count(), 10u);  // the column at x = 0.05
  mirrors.remove(p);
  EXPECT_EQ(p.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    p.x[i][0] += 0.01;
    p.v[i] *= 2.0;
    p.rho[i] = 7.0;
  }
  mirrors.refresh(p);
  ASSERT_EQ(p.size(), n + 10u);
  for (std::size_t g = 0; g < 10; ++g) {
    const std::size_t real = mirrors.source(g);
    EXPECT_DOUBLE_EQ(p.x[n + g][0], -p.x[real][0]);
    EXPECT_DOUBLE_EQ(p.x[n + g][0], -0.06);
    EXPECT_EQ(p.v[n + g], Vec<2>(-p.v[real][0], p.v[real][1]));
    EXPECT_EQ(p.rho[n + g], 7.0);
  }
}

TEST(ImageParticles, InOneDimensionVelocitiesChangeSignAndStressesAreKept) {
  auto p = testing::lattice_particles<1>(10, 0.1, 1.3);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.v[i][0] = 1.0 + static_cast<double>(i);
    p.S[i](0, 0) = -5.0 - static_cast<double>(i);
    p.L[i](0, 0) = 0.5 * static_cast<double>(i);
  }
  ImageParticles<1> mirrors(
      std::vector<SymmetryPlane<1>>{SymmetryPlane<1>{Vec<1>(0.0), Vec<1>(1.0)}}, {}, p.size());
  mirrors.select(p, 0.25);
  ASSERT_EQ(mirrors.ghost_count(), 2u);
  for (std::size_t g = 0; g < 2; ++g) {
    const std::size_t k = 10 + g, real = mirrors.source(g);
    EXPECT_EQ(p.x[k][0], -p.x[real][0]);
    EXPECT_EQ(p.v[k][0], -p.v[real][0]);
    EXPECT_EQ(p.S[k](0, 0), p.S[real](0, 0));  // a tensor: R S R with R = -1
    EXPECT_EQ(p.L[k](0, 0), p.L[real](0, 0));  // dv/dx is even under x -> -x, v -> -v
  }
}

TEST(ImageParticles, RefusesPlanesWhoseImagesDoNotClose) {
  using Planes = std::vector<SymmetryPlane<2>>;
  EXPECT_THROW(ImageParticles<2>(Planes{plane_2d(Vec<2>::Zero(), Vec<2>(1, 0)),
                                        plane_2d(Vec<2>::Zero(), Vec<2>(1, 1))},
                                 {}, 10),
               std::invalid_argument);
  EXPECT_THROW(ImageParticles<2>(Planes{{Vec<2>::Zero(), Vec<2>(2.0, 0.0)}}, {}, 10),
               std::invalid_argument);
  EXPECT_THROW(ImageParticles<2>(Planes{plane_2d(Vec<2>::Zero(), Vec<2>(1, 0)),
                                        plane_2d(Vec<2>(0.5, 0.0), Vec<2>(1, 0))},
                                 {}, 10),
               std::invalid_argument)
      << "parallel planes with the same normal";
  // Facing parallel planes closer than the layer.
  auto p = block();
  ImageParticles<2> facing(
      {plane_2d(Vec<2>::Zero(), Vec<2>(1, 0)), plane_2d(Vec<2>(1.0, 0.0), Vec<2>(-1, 0))}, {},
      p.size());
  EXPECT_THROW(facing.select(p, 1.5), std::runtime_error);
  EXPECT_NO_THROW(facing.select(p, 0.5));
  EXPECT_EQ(facing.ghost_count(), 100u);  // 5 columns per plane
}

TEST(ImageParticles, RefusesARealParticleBehindAPlane) {
  auto p = block();
  p.x[17][0] = -0.01;
  ImageParticles<2> mirrors({plane_2d(Vec<2>::Zero(), Vec<2>(1, 0))}, {}, p.size());
  try {
    mirrors.select(p, 0.25);
    FAIL() << "a particle behind the plane was accepted";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("particle id 17"), std::string::npos) << error.what();
  }
  EXPECT_THROW(mirrors.check_sides(p), std::runtime_error);
  p.x[17][0] = 0.01;
  EXPECT_NO_THROW(mirrors.check_sides(p));
}

PeriodicBoundary<2> periodic_2d(Vec<2> point, Vec<2> normal, double period) {
  return {point, normal.normalized(), period};
}

// refresh_vectors carries one vector field over as refresh() does the velocity: mirrored across a
// plane, kept by a translation, through the images of images at a corner.
TEST(ImageParticles, RefreshVectorsCarriesAFieldOverLikeTheVelocity) {
  auto p = block();
  const std::size_t n = p.size();
  ImageParticles<2> images({plane_2d(Vec<2>::Zero(), Vec<2>(1, 0))},
                           {periodic_2d(Vec<2>::Zero(), Vec<2>(0, 1), 1.0)}, n);
  images.select(p, 0.25);
  ASSERT_EQ(images.ghost_count(), 20u + 40u + 8u);  // a plane's 2 columns, 2 x 2 rows, corners
  for (std::size_t i = 0; i < n; ++i) {
    p.a[i] = Vec<2>(3.0 - p.x[i][1], 5.0 * p.x[i][0]);
    p.v[i] = p.a[i];
  }
  images.refresh(p);  // the velocity of every image from the real particles' new one
  for (std::size_t g = 0; g < images.ghost_count(); ++g)
    p.a[n + g] = Vec<2>::Constant(-99.0);  // what a formulation left there
  images.refresh_vectors(p.a);
  for (std::size_t g = 0; g < images.ghost_count(); ++g)
    EXPECT_EQ(p.a[n + g], p.v[n + g]) << "image " << g << ", of " << images.source(g);
}

TEST(PeriodicBoundary, WrapsByWholePeriods) {
  const auto boundary = periodic_2d(Vec<2>(1.0, 0.0), Vec<2>(1, 0), 2.0);
  EXPECT_EQ(boundary.translation(), Vec<2>(2.0, 0.0));
  EXPECT_EQ(boundary.wrap(Vec<2>(1.5, 7.0)), Vec<2>(1.5, 7.0));
  EXPECT_EQ(boundary.wrap(Vec<2>(3.5, 7.0)), Vec<2>(1.5, 7.0));
  EXPECT_EQ(boundary.wrap(Vec<2>(0.5, 7.0)), Vec<2>(2.5, 7.0));
  EXPECT_EQ(boundary.wrap(Vec<2>(-4.5, 7.0)), Vec<2>(1.5, 7.0));
  EXPECT_EQ(boundary.wrap(Vec<2>(3.0, 7.0)), Vec<2>(1.0, 7.0));  // the upper face is outside
}

TEST(ImageParticles, TranslatesTheLayerOfEachFaceAndTheCorners) {
  auto p = block();
  const std::size_t n = p.size();
  // The block [0, 1]^2 repeats along x and y with period 1: the columns x = 0.05, 0.15 get images
  // at x + 1, the columns x = 0.85, 0.95 at x - 1; the rows likewise, images of images included.
  ImageParticles<2> images({},
                           {periodic_2d(Vec<2>::Zero(), Vec<2>(1, 0), 1.0),
                            periodic_2d(Vec<2>::Zero(), Vec<2>(0, 1), 1.0)},
                           n);
  images.select(p, 0.2);
  // 40 images per direction for the real particles, and 4 corners of 2 x 2 at the second.
  ASSERT_EQ(images.ghost_count(), 40u + 40u + 16u);
  for (std::size_t g = 0; g < images.ghost_count(); ++g) {
    const std::size_t k = n + g;
    const std::size_t real = images.source(g);
    ASSERT_LT(real, n);
    EXPECT_EQ(images.map(g).Q, Mat<2>::Identity());
    const Vec<2> shift = p.x[k] - p.x[real];
    EXPECT_NEAR((shift - images.map(g).t).norm(), 0.0, 1e-14);
    // A whole number of periods in each direction, at least one.
    EXPECT_NEAR(shift[0], std::round(shift[0]), 1e-14);
    EXPECT_NEAR(shift[1], std::round(shift[1]), 1e-14);
    EXPECT_GE(std::abs(shift[0]) + std::abs(shift[1]), 1.0 - 1e-14);
    // Every image lies outside the cell, within the layer of a face.
    const Vec<2> x = p.x[k];
    EXPECT_TRUE(x.minCoeff() < 0.0 || x.maxCoeff() > 1.0);
    EXPECT_TRUE(x.minCoeff() > -0.2 && x.maxCoeff() < 1.2);
    // Vectors and tensors are carried over as they are.
    EXPECT_EQ(p.v[k], p.v[real]);
    EXPECT_EQ(p.S[k], p.S[real]);
    EXPECT_EQ(p.e[k], p.e[real]);
    EXPECT_EQ(p.id[k], p.id[real]);
  }
  // Each of the four corners of the 2 x 2 corner particles appears once beyond the cell.
  int beyond_corner = 0;
  for (std::size_t g = 0; g < images.ghost_count(); ++g) {
    const Vec<2> x = p.x[n + g];
    const bool outside_x = x[0] < 0.0 || x[0] > 1.0, outside_y = x[1] < 0.0 || x[1] > 1.0;
    if (outside_x && outside_y) ++beyond_corner;
  }
  EXPECT_EQ(beyond_corner, 16);
}

TEST(ImageParticles, SelectWrapsTheRealParticlesThatLeftThePeriodicCell) {
  auto p = block();
  const std::size_t n = p.size();
  ImageParticles<2> images({}, {periodic_2d(Vec<2>::Zero(), Vec<2>(1, 0), 1.0)}, n);
  std::size_t up = n, down = n;  // a particle of the last column and one of the first
  for (std::size_t i = 0; i < n; ++i) {
    if (std::abs(p.x[i][0] - 0.95) < 1e-9) up = i;
    if (std::abs(p.x[i][0] - 0.05) < 1e-9) down = i;
  }
  ASSERT_LT(up, n);
  ASSERT_LT(down, n);
  p.x[up][0] += 0.1;    // 0.95 -> 1.05: out through the upper face
  p.x[down][0] -= 0.1;  // 0.05 -> -0.05: out through the lower face
  images.select(p, 0.12);
  EXPECT_NEAR(p.x[up][0], 0.05, 1e-14);
  EXPECT_NEAR(p.x[down][0], 0.95, 1e-14);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_GE(p.x[i][0], 0.0);
    EXPECT_LT(p.x[i][0], 1.0);
  }
  // The columns x = 0.05 and x = 0.95, with the two particles that changed sides.
  EXPECT_EQ(images.ghost_count(), 20u);
  images.remove(p);
  for (std::size_t i = 0; i < n; ++i)
    p.v[i] = Vec<2>(3.0, 4.0);
  images.refresh(p);
  for (std::size_t g = 0; g < images.ghost_count(); ++g)
    EXPECT_EQ(p.v[n + g], Vec<2>(3.0, 4.0));
}

TEST(PeriodicBoundary, WrapNeverRoundsAParticleOntoTheUpperFace) {
  const auto boundary = periodic_2d(Vec<2>::Zero(), Vec<2>(1, 0), 0.1);
  // -1e-19 + 0.1 rounds to 0.1: the particle stays just below the lower face instead.
  const Vec<2> wrapped = boundary.wrap(Vec<2>(-1e-19, 0.0));
  EXPECT_LT(boundary.coordinate(wrapped), boundary.period);
  EXPECT_LE(boundary.coordinate(wrapped), 0.0);
}

// With the lower face at 0.7 and L = 0.1, a particle on the face (coordinate 0) has its image at
// (0.7 + 0.1) - 0.7 = 0.09999999999999998, below L by round-off: it must not be imaged back onto
// itself by the upper face's pass.
TEST(ImageParticles, AnImageIsNeverTranslatedBackOntoItsSource) {
  Particles<2> p;
  for (int i = 0; i < 10; ++i) {
    p.resize(p.size() + 1);
    p.x.back() = Vec<2>(0.7 + 0.01 * i, 0.0);
    p.id.back() = i;
  }
  const std::size_t n = p.size();
  ImageParticles<2> images({}, {periodic_2d(Vec<2>(0.7, 0.0), Vec<2>(1, 0), 0.1)}, n);
  images.select(p, 0.025);
  // x = 0.70, 0.71, 0.72 near the lower face, 0.78, 0.79 near the upper one.
  EXPECT_EQ(images.ghost_count(), 5u);
  for (std::size_t g = 0; g < images.ghost_count(); ++g) {
    EXPECT_LT(images.source(g), n) << "images of the real particles only";
    for (std::size_t i = 0; i < n; ++i)
      EXPECT_GT((p.x[n + g] - p.x[i]).norm(), 0.005);
  }
}

TEST(ImageParticles, RefusesPeriodicBoundariesThatDoNotTile) {
  using Periodic = std::vector<PeriodicBoundary<2>>;
  using Planes = std::vector<SymmetryPlane<2>>;
  EXPECT_THROW(ImageParticles<2>({}, Periodic{periodic_2d(Vec<2>::Zero(), Vec<2>(1, 0), 0.0)}, 10),
               std::invalid_argument)
      << "no period";
  EXPECT_THROW(ImageParticles<2>({}, Periodic{{Vec<2>::Zero(), Vec<2>(2.0, 0.0), 1.0}}, 10),
               std::invalid_argument)
      << "not a unit normal";
  EXPECT_THROW(ImageParticles<2>({},
                                 Periodic{periodic_2d(Vec<2>::Zero(), Vec<2>(1, 0), 1.0),
                                          periodic_2d(Vec<2>::Zero(), Vec<2>(1, 1), 1.0)},
                                 10),
               std::invalid_argument)
      << "oblique periodic directions";
  EXPECT_THROW(ImageParticles<2>(Planes{plane_2d(Vec<2>::Zero(), Vec<2>(1, 0))},
                                 Periodic{periodic_2d(Vec<2>::Zero(), Vec<2>(1, 0), 1.0)}, 10),
               std::invalid_argument)
      << "a period along a symmetry plane's normal";
  EXPECT_NO_THROW(ImageParticles<2>(Planes{plane_2d(Vec<2>::Zero(), Vec<2>(1, 0))},
                                    Periodic{periodic_2d(Vec<2>::Zero(), Vec<2>(0, 1), 1.0)}, 10));
  auto p = block();
  ImageParticles<2> short_period({}, {periodic_2d(Vec<2>::Zero(), Vec<2>(1, 0), 1.0)}, p.size());
  EXPECT_THROW(short_period.select(p, 1.0), std::runtime_error) << "a layer as long as the period";
}

}  // namespace
}  // namespace shard
