// Mirrored particles of symmetry planes: the reflections, which particles are mirrored (corner
// images included), how each field is mirrored, and the refusals.
#include "shard/boundaries/mirror_particles.hpp"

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

TEST(MirrorParticles, MirrorsTheLayerOfEachPlaneAndTheCorner) {
  auto p = block();
  const std::size_t n = p.size();
  MirrorParticles<2> mirrors(
      {plane_2d(Vec<2>::Zero(), Vec<2>(1, 0)), plane_2d(Vec<2>::Zero(), Vec<2>(0, 1))}, n);
  mirrors.select(p, 0.25);
  // Two columns (x = 0.05, 0.15) and two rows, and the 2 x 2 corner images of the first
  // plane's ghosts in the second plane.
  ASSERT_EQ(mirrors.ghost_count(), 20u + 20u + 4u);
  ASSERT_EQ(p.size(), n + 44u);
  int corners = 0;
  for (std::size_t g = 0; g < mirrors.ghost_count(); ++g) {
    const std::size_t k = n + g;
    std::size_t real = mirrors.source(g);
    const bool corner = real >= n;
    if (corner) {
      real = mirrors.source(real - n);
      ++corners;
      EXPECT_EQ(mirrors.plane(g), 1);
    }
    ASSERT_LT(real, n);
    Vec<2> flip(mirrors.plane(g) == 0 ? -1.0 : 1.0, mirrors.plane(g) == 1 ? -1.0 : 1.0);
    if (corner) flip = Vec<2>(-1.0, -1.0);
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

TEST(MirrorParticles, RefreshFollowsTheRealParticlesAndRemoveDropsTheGhosts) {
  auto p = block();
  const std::size_t n = p.size();
  MirrorParticles<2> mirrors({plane_2d(Vec<2>::Zero(), Vec<2>(1, 0))}, n);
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

TEST(MirrorParticles, InOneDimensionVelocitiesChangeSignAndStressesAreKept) {
  auto p = testing::lattice_particles<1>(10, 0.1, 1.3);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.v[i][0] = 1.0 + static_cast<double>(i);
    p.S[i](0, 0) = -5.0 - static_cast<double>(i);
    p.L[i](0, 0) = 0.5 * static_cast<double>(i);
  }
  MirrorParticles<1> mirrors(
      std::vector<SymmetryPlane<1>>{SymmetryPlane<1>{Vec<1>(0.0), Vec<1>(1.0)}}, p.size());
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

TEST(MirrorParticles, RefusesPlanesWhoseImagesDoNotClose) {
  using Planes = std::vector<SymmetryPlane<2>>;
  EXPECT_THROW(MirrorParticles<2>(Planes{plane_2d(Vec<2>::Zero(), Vec<2>(1, 0)),
                                         plane_2d(Vec<2>::Zero(), Vec<2>(1, 1))},
                                  10),
               std::invalid_argument);
  EXPECT_THROW(MirrorParticles<2>(Planes{{Vec<2>::Zero(), Vec<2>(2.0, 0.0)}}, 10),
               std::invalid_argument);
  EXPECT_THROW(MirrorParticles<2>(Planes{plane_2d(Vec<2>::Zero(), Vec<2>(1, 0)),
                                         plane_2d(Vec<2>(0.5, 0.0), Vec<2>(1, 0))},
                                  10),
               std::invalid_argument)
      << "parallel planes with the same normal";
  // Facing parallel planes closer than the layer.
  auto p = block();
  MirrorParticles<2> facing(
      {plane_2d(Vec<2>::Zero(), Vec<2>(1, 0)), plane_2d(Vec<2>(1.0, 0.0), Vec<2>(-1, 0))},
      p.size());
  EXPECT_THROW(facing.select(p, 1.5), std::runtime_error);
  EXPECT_NO_THROW(facing.select(p, 0.5));
  EXPECT_EQ(facing.ghost_count(), 100u);  // 5 columns per plane
}

TEST(MirrorParticles, RefusesARealParticleBehindAPlane) {
  auto p = block();
  p.x[17][0] = -0.01;
  MirrorParticles<2> mirrors({plane_2d(Vec<2>::Zero(), Vec<2>(1, 0))}, p.size());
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

}  // namespace
}  // namespace shard
