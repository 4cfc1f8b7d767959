// Rigid triangulated surfaces (boundaries/rigid_surface.hpp): particles thrown at a tilted
// triangulated wall, at a convex corner and at a convex edge stop at the offset and keep their
// tangential velocity (frictionless) or lose mu times the normal change (friction); the surface is
// two-sided; a surface of two triangles (two segments in 2D) gives an elastic bar's run on a wall
// to round-off as the equivalent rigid plane; a moving surface pushes a body, and the momentum it
// gives is the impulse it reports; refusals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "shard/boundaries/rigid_plane.hpp"
#include "shard/boundaries/rigid_surface.hpp"
#include "shard/materials/elastic_strength.hpp"
#include "shard/materials/linear_eos.hpp"
#include "shard/preprocessor/lattice_fill.hpp"
#include "shard/simulation/simulation.hpp"
#include "support/lattice.hpp"

namespace shard {
namespace {

template <int Dim>
Particles<Dim> one_particle(const Vec<Dim>& x, const Vec<Dim>& v) {
  Particles<Dim> p;
  p.resize(1);
  p.x[0] = x;
  p.v[0] = v;
  p.m[0] = 1.0;
  p.rho[0] = 1.0;
  p.h[0] = 0.1;
  return p;
}

/// Moves a force-free particle for n steps of dt as the time loop does (constrained drift, then
/// the velocity constraint at the end of the step); returns the impulse the surface gave.
template <int Dim>
Vec<Dim> throw_at(const RigidSurface<Dim>& surface, Particles<Dim>& p, double dt, int n) {
  Vec<Dim> impulse = Vec<Dim>::Zero();
  double t = 0.0;
  for (int step = 0; step < n; ++step) {
    std::vector<Vec<Dim>> v_half{p.v[0]};
    impulse += constrain_drift(surface, p, std::span<Vec<Dim>>(v_half), t, dt);
    p.x[0] += dt * v_half[0];
    p.v[0] = v_half[0];
    t += dt;
    impulse += constrain_contact_velocity(surface, p, t);
  }
  return impulse;
}

/// The square [-2, 2]^2 of the plane through the origin spanned by t1, t2, cut into 4 x 4 squares
/// of two triangles each.
RigidSurface<3> tilted_square(const Vec<3>& t1, const Vec<3>& t2) {
  std::vector<Vec<3>> vertices;
  std::vector<std::array<int, 3>> triangles;
  constexpr int n = 4;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      vertices.push_back((-2.0 + i) * t1 + (-2.0 + j) * t2);
  const auto at = [](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  return RigidSurface<3>(std::move(vertices), std::move(triangles), 0.2);
}

const Vec<3> t1 = Vec<3>(1, 0, -1).normalized(), t2 = Vec<3>::UnitY();
const Vec<3> n_wall = t1.cross(t2);  // (1, 0, 1) / sqrt(2)

TEST(RigidSurface, StopsAtTheOffsetOfATiltedTriangulatedWallAndKeepsTheSlip) {
  RigidSurface<3> wall = tilted_square(t1, t2);
  wall.offset = 0.05;
  // 1 m from the wall, approaching at 2 m/s with a slip of 3 m/s along t1 and 1 m/s along t2:
  // over the run it slides across triangle edges (at -1, 0, 1 along t1 and t2, and diagonals).
  const Vec<3> slip = 3.0 * t1 + 1.0 * t2;
  auto p = one_particle<3>(1.0 * n_wall - 1.2 * t1 - 0.5 * t2, -2.0 * n_wall + slip);
  const Vec<3> impulse = throw_at(wall, p, 0.01, 100);  // touches at t = 0.475 s, ends at 1 s
  const double height = p.x[0].dot(n_wall), along = p.x[0].dot(t1);
  EXPECT_NEAR(height, 0.05, 1e-12) << "it rests at the offset";
  EXPECT_GT(along, 0.3) << "and has slid over edges";
  EXPECT_NEAR((p.v[0] - slip).norm(), 0.0, 1e-12) << "frictionless: the slip is kept";
  EXPECT_NEAR((impulse - 2.0 * n_wall).norm(), 0.0, 1e-12) << "the impulse is m du_n along n";
  const auto gap = surface_gap(wall, p, 0, 1.0, 1.0);
  ASSERT_TRUE(gap.has_value());
  EXPECT_NEAR(*gap, 0.0, 1e-12);
}

TEST(RigidSurface, CoulombFrictionTakesMuTimesTheNormalChange) {
  RigidSurface<3> wall = tilted_square(t1, t2);
  wall.offset = 0.05;
  wall.friction = 0.2;
  const Vec<3> slip = 3.0 * t1 + 1.0 * t2;
  auto p = one_particle<3>(1.0 * n_wall - 1.2 * t1 - 0.5 * t2, -2.0 * n_wall + slip);
  const Vec<3> impulse = throw_at(wall, p, 0.01, 100);
  // The normal change is 2 m/s: the slip loses 0.2 x 2 = 0.4 m/s, in its own direction.
  const Vec<3> expected = (slip.norm() - 0.4) * slip.normalized();
  EXPECT_NEAR((p.v[0] - expected).norm(), 0.0, 1e-12);
  EXPECT_NEAR(p.x[0].dot(n_wall), 0.05, 1e-12);
  EXPECT_NEAR(impulse.dot(n_wall), 2.0, 1e-12);
  EXPECT_NEAR(impulse.dot(slip.normalized()), -0.4, 1e-12) << "|dp_t| = mu |dp_n|";
  // Friction stops the slip but never reverses it.
  wall.friction = 10.0;
  auto stuck = one_particle<3>(1.0 * n_wall, -2.0 * n_wall + slip);
  throw_at(wall, stuck, 0.01, 100);
  EXPECT_NEAR(stuck.v[0].norm(), 0.0, 1e-12);
}

/// The pyramid with apex (0, 0, 1) over the square [-1, 1]^2 in z = 0 (its four sides).
RigidSurface<3> pyramid() {
  const std::vector<Vec<3>> vertices{{0, 0, 1}, {1, 1, 0}, {-1, 1, 0}, {-1, -1, 0}, {1, -1, 0}};
  return RigidSurface<3>(vertices, {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}}, 0.2);
}

TEST(RigidSurface, AConvexCornerPushesAlongTheDirectionToIt) {
  RigidSurface<3> roof = pyramid();
  roof.offset = 0.05;
  const Vec<3> apex(0, 0, 1);
  const Vec<3> direction = Vec<3>(0.3, 0.2, 2.0).normalized();  // in the apex's normal cone
  auto p = one_particle<3>(apex + 1.0 * direction, -1.5 * direction);
  throw_at(roof, p, 0.01, 100);
  EXPECT_NEAR((p.x[0] - apex).norm(), 0.05, 1e-12) << "stops at the offset from the apex";
  EXPECT_NEAR(((p.x[0] - apex).normalized() - direction).norm(), 0.0, 1e-12);
  EXPECT_NEAR(p.v[0].norm(), 0.0, 1e-12) << "all of its velocity was normal";
}

TEST(RigidSurface, AConvexEdgeKeepsTheSlipAlongIt) {
  RigidSurface<3> roof = pyramid();
  roof.offset = 0.05;
  // The ridge from the apex to (1, 1, 0); the bisector of its two faces' normals is normal to it.
  const Vec<3> middle(0.5, 0.5, 0.5), along = Vec<3>(1, 1, -1).normalized();
  const Vec<3> bisector = Vec<3>(1, 1, 2).normalized();
  ASSERT_NEAR(bisector.dot(along), 0.0, 1e-15);
  const Vec<3> slip = 0.2 * along;
  auto p = one_particle<3>(middle + 1.0 * bisector, -1.0 * bisector + slip);
  throw_at(roof, p, 0.01, 150);  // touches at t = 0.95 s, slides 0.11 m along the ridge
  const Vec<3> from_ridge = p.x[0] - middle - (p.x[0] - middle).dot(along) * along;
  EXPECT_NEAR(from_ridge.norm(), 0.05, 1e-12);
  EXPECT_NEAR((from_ridge.normalized() - bisector).norm(), 0.0, 1e-12);
  EXPECT_NEAR((p.v[0] - slip).norm(), 0.0, 1e-12);
}

TEST(RigidSurface, IsTwoSided) {
  RigidSurface<3> sheet({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}, 0.2);
  sheet.offset = 0.05;
  auto above = one_particle<3>(Vec<3>(0.2, 0.2, 0.5), Vec<3>(0, 0, -1));
  auto below = one_particle<3>(Vec<3>(0.2, 0.2, -0.5), Vec<3>(0, 0, 1));
  throw_at(sheet, above, 0.01, 100);
  throw_at(sheet, below, 0.01, 100);
  EXPECT_NEAR(above.x[0][2], 0.05, 1e-12);
  EXPECT_NEAR(below.x[0][2], -0.05, 1e-12);
  EXPECT_NEAR(above.v[0].norm() + below.v[0].norm(), 0.0, 1e-12);
}

TEST(RigidSurface, APolylineHoldsParticlesOffItsSegmentsAndCorners) {
  // A V-shaped floor in 2D, (-1, 1) - (0, 0) - (1, 1), and a particle dropped onto its side.
  RigidSurface<2> floor({{-1, 1}, {0, 0}, {1, 1}}, {{0, 1}, {1, 2}}, 0.2);
  floor.offset = 0.05;
  const Vec<2> n = Vec<2>(-1, 1).normalized();           // the right side's normal, into the V
  auto p = one_particle<2>(Vec<2>(0.5, 1.0), -1.0 * n);  // straight at the right side
  throw_at(floor, p, 0.01, 100);
  EXPECT_NEAR((p.x[0] - Vec<2>(0.5, 0.5)).dot(n), 0.05, 1e-12);
  EXPECT_NEAR(p.v[0].norm(), 0.0, 1e-12);
  // A particle dropped onto the tip of an inverted V (a convex corner) stops above it.
  RigidSurface<2> ridge({{-1, -1}, {0, 0}, {1, -1}}, {{0, 1}, {1, 2}}, 0.2);
  ridge.offset = 0.05;
  auto q = one_particle<2>(Vec<2>(0.0, 1.0), Vec<2>(0.0, -2.0));
  throw_at(ridge, q, 0.01, 100);
  EXPECT_NEAR((q.x[0] - Vec<2>(0.0, 0.05)).norm(), 0.0, 1e-12);
}

TEST(RigidSurface, AConcaveCornerHoldsOffBothWalls) {
  // The inside of an L, (0, 1) - (0, 0) - (1, 0): a particle hits the wall x = 0, slides down it
  // (frictionless) into the corner and stops at (s, s). Its drift in a step (up to 0.16 m) is
  // three times the offset: held off the nearest wall alone it would cross the other one.
  RigidSurface<2> corner({{0, 1}, {0, 0}, {1, 0}}, {{0, 1}, {1, 2}}, 0.2);
  corner.offset = 0.05;
  auto p = one_particle<2>(Vec<2>(0.5, 0.5), Vec<2>(-3.0, -1.0));
  throw_at(corner, p, 0.05, 40);
  EXPECT_NEAR((p.x[0] - Vec<2>(0.05, 0.05)).norm(), 0.0, 1e-12) << p.x[0].transpose();
  EXPECT_NEAR(p.v[0].norm(), 0.0, 1e-12);
  // The inside corner of a box (the faces x = 0, y = 0, z = 0 of the unit cube, two triangles
  // each): a particle thrown into it stops at (s, s, s).
  const std::vector<Vec<3>> vertices{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1},
                                     {1, 1, 0}, {0, 1, 1}, {1, 0, 1}};
  RigidSurface<3> box({vertices},
                      {{0, 1, 4}, {0, 4, 2}, {0, 2, 5}, {0, 5, 3}, {0, 3, 6}, {0, 6, 1}}, 0.2);
  box.offset = 0.05;
  auto q = one_particle<3>(Vec<3>(0.5, 0.4, 0.3), Vec<3>(-2.0, -2.5, -1.5));
  throw_at(box, q, 0.05, 40);
  EXPECT_NEAR((q.x[0] - Vec<3>(0.05, 0.05, 0.05)).norm(), 0.0, 1e-12) << q.x[0].transpose();
  EXPECT_NEAR(q.v[0].norm(), 0.0, 1e-12);
}

TEST(RigidSurface, ActsOnlyOnItsBodies) {
  RigidSurface<2> wall({{-1, 0}, {1, 0}}, {{0, 1}}, 0.2);
  wall.offset = 0.5;
  wall.bodies = {1};
  auto p = one_particle<2>(Vec<2>(0.0, 0.5), Vec<2>(0.0, -1.0));
  constrain_contact_velocity(wall, p, 0.0);
  EXPECT_DOUBLE_EQ(p.v[0][1], -1.0) << "body 0 passes";
  p.body[0] = 1;
  constrain_contact_velocity(wall, p, 0.0);
  EXPECT_DOUBLE_EQ(p.v[0][1], 0.0);
}

// A particle on the surface has no side (the normal points from the surface to it): the
// simulation refuses one that starts there, naming it; one off the surface, or of a body the
// surface does not act on, passes.
TEST(RigidSurface, RefusesAParticleThatLiesOnIt) {
  RigidSurface<2> wall({{-1, 0}, {1, 0}}, {{0, 1}}, 0.2);
  wall.offset = 0.001;
  auto p = one_particle<2>(Vec<2>(0.25, 0.0), Vec<2>::Zero());
  p.id[0] = 42;
  try {
    check_no_particle_on_surface(wall, 3, p, 0.0);
    ADD_FAILURE() << "took a particle on the surface";
  } catch (const std::invalid_argument& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("particle id 42 lies on rigid surface 3"), std::string::npos) << what;
    EXPECT_NE(what.find("offset (0.001 m)"), std::string::npos) << what;
  }
  p.x[0][1] = 1e-6;  // a millionth of a metre off it: its side is defined
  EXPECT_NO_THROW(check_no_particle_on_surface(wall, 3, p, 0.0));
  p.x[0][1] = 0.0;
  wall.bodies = {1};
  EXPECT_NO_THROW(check_no_particle_on_surface(wall, 3, p, 0.0)) << "not one of its bodies";
  wall.bodies = {};
  wall.velocity = Vec<2>(0.0, 2.0);  // at t = 0.5 s the surface is at y = 1
  EXPECT_NO_THROW(check_no_particle_on_surface(wall, 3, p, 0.5));
  p.x[0][1] = 1.0;
  EXPECT_THROW(check_no_particle_on_surface(wall, 3, p, 0.5), std::invalid_argument);
}

// A stress particle (stress-point) moves with its velocity particles
// (VelocityFollowers::follow_velocities): the surface leaves it alone and gives it no impulse.
TEST(RigidSurface, LeavesAStressParticleToItsVelocityParticles) {
  RigidSurface<2> wall({{-1, 0}, {1, 0}}, {{0, 1}}, 0.2);
  wall.offset = 0.05;
  auto node = one_particle<2>(Vec<2>(0.0, 0.5), Vec<2>(0.0, -1.0));
  auto stress = node;
  stress.stress_point[0] = 1;
  const Vec<2> node_impulse = throw_at(wall, node, 0.01, 100);
  const Vec<2> stress_impulse = throw_at(wall, stress, 0.01, 100);
  EXPECT_NEAR(node_impulse[1], 1.0, 1e-12) << "m v";
  EXPECT_NEAR(node.x[0][1], 0.05, 1e-12);
  EXPECT_EQ(stress_impulse, Vec<2>::Zero());
  EXPECT_NEAR(stress.x[0][1], -0.5, 1e-12) << "not held";
}

TEST(RigidSurface, Refusals) {
  using Surface = RigidSurface<3>;
  const std::vector<Vec<3>> corners{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}};
  EXPECT_THROW(Surface(corners, {}, 0.1), std::invalid_argument) << "no facets";
  EXPECT_THROW(Surface(corners, {{0, 1, 7}}, 0.1), std::invalid_argument) << "no vertex 7";
  EXPECT_THROW(Surface(corners, {{0, 1, 2}}, 0.0), std::invalid_argument) << "search distance";
  try {
    Surface(corners, {{0, 1, 2}, {0, 1, 3}}, 0.1);
    ADD_FAILURE() << "took collinear corners";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("triangle 1 has no area"), std::string::npos)
        << error.what();
  }
  EXPECT_THROW(RigidSurface<2>({{0, 0}, {0, 0}}, {{0, 1}}, 0.1), std::invalid_argument);
  Surface surface(corners, {{0, 1, 2}}, 0.1);
  surface.friction = -0.1;
  EXPECT_THROW(surface.validate(), std::invalid_argument);
  surface.friction = 0.0;
  surface.offset = -1e-3;
  EXPECT_THROW(surface.validate(), std::invalid_argument);
}

// ---- a pushing surface --------------------------------------------------------------------

constexpr double rho0 = 7850.0, K = 160e9, G = 80e9;  // a steel
const Material steel{"steel", std::make_shared<LinearEos>(LinearEosParameters{rho0, K}),
                     std::make_shared<ElasticStrength>(ElasticParameters{G}), rho0};

template <int Dim>
Model<Dim> block(const Vec<Dim>& min, const Vec<Dim>& max, double dx, const Vec<Dim>& v) {
  Model<Dim> model;
  const auto fill = fill_box<Dim>(min, max, dx);
  auto& p = model.particles;
  p.resize(fill.x.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] = fill.x[i];
    p.v[i] = v;
    p.m[i] = rho0 * fill.particle_volume;
    p.rho[i] = rho0;
    p.id[i] = static_cast<std::int64_t>(i);
  }
  model.materials = {steel};
  return model;
}

TEST(RigidSurface, AMovingSurfacePushesABodyWithTheImpulseItReports) {
  // A piston, the segment x = 0 for |y| <= 1 cm at t = 0, moves at +5 m/s into a steel block at
  // rest whose first column is touching it (at half a spacing).
  constexpr double dx = 1e-3, V = 5.0;
  Model<2> model = block<2>(Vec<2>(0, -0.005), Vec<2>(0.02, 0.005), dx, Vec<2>::Zero());
  RigidSurface<2> piston({{0, -0.01}, {0, 0.01}}, {{0, 1}}, 2.5 * dx);
  piston.offset = 0.5 * dx;
  piston.velocity = Vec<2>(V, 0);
  model.boundaries.surfaces.push_back(piston);
  model.end_time = 2e-6;  // the wave runs 12 mm of the 20 mm
  Simulation<2> simulation(std::move(model));
  Vec<2> impulse = Vec<2>::Zero();
  while (!simulation.finished()) {
    simulation.step();
    impulse += simulation.last_vote().dt * simulation.surface_forces()[0];
  }
  const auto& p = simulation.particles();
  Vec<2> momentum = Vec<2>::Zero();
  double mass = 0.0;
  std::size_t touching = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    momentum += p.m[i] * p.v[i];
    mass += p.m[i];
    const auto gap =
        surface_gap(simulation.model().boundaries.surfaces[0], p, i, simulation.time(), dx);
    if (gap && *gap < 1e-9 * dx) {
      ++touching;
      EXPECT_NEAR(p.v[i][0], V, 1e-9 * V) << "a touching particle moves with the piston";
    }
  }
  EXPECT_EQ(touching, 10u) << "the first column";
  EXPECT_NEAR((momentum - impulse).norm(), 0.0, 1e-9 * momentum.norm())
      << "the body's momentum is the surface's impulse";
  // The wave the piston drives carries the material behind its front (speed c_L) at V: at most
  // rho c_L t V per unit height (uniaxial strain everywhere). The free top and bottom relieve it
  // (towards the plane-strain bar's impedance, c_bar / c_L = 0.92) and the front takes a few
  // spacings to form: measured 0.86 of that bound.
  const double c_L = std::sqrt((K + 4.0 * G / 3.0) / rho0);
  const double bound = rho0 * c_L * simulation.time() * V * 0.01;
  std::printf("piston: momentum %.4g kg m/s, uniaxial-strain bound %.4g\n", momentum[0], bound);
  EXPECT_LT(momentum[0], bound);
  EXPECT_GT(momentum[0], 0.8 * bound);
  EXPECT_NEAR(momentum[1], 0.0, 1e-9 * momentum[0]) << "symmetric about y = 0";
}

// ---- a surface that is a plane gives the plane's run -------------------------------------

template <int Dim>
struct Run {
  std::map<std::int64_t, std::pair<Vec<Dim>, Vec<Dim>>> state;  ///< id -> (x, v)
  std::vector<Vec<Dim>> forces;
  double rebound = 0.0;
  double lowest_stress_particle = 1.0;  ///< m, over the run: the least height of a stress particle
};

template <int Dim>
Run<Dim> bar_on_wall(const Model<Dim>& setup, bool as_surface, const RigidSurface<Dim>& surface) {
  Model<Dim> model = setup;
  if (as_surface) {
    model.boundaries.surfaces.push_back(surface);
  } else {
    RigidPlane<Dim> plane;
    plane.normal = Vec<Dim>::Unit(Dim - 1);  // the last axis: z in 3D, y in 2D
    plane.offset = surface.offset;
    model.boundaries.planes.push_back(plane);
  }
  Simulation<Dim> simulation(std::move(model));
  Run<Dim> run;
  double momentum = 0.0, mass = 0.0;
  while (!simulation.finished()) {
    simulation.step();
    run.forces.push_back(as_surface ? simulation.surface_forces()[0]
                                    : simulation.plane_forces()[0]);
    const auto& q = simulation.particles();
    for (std::size_t i = 0; i < q.size(); ++i)
      if (q.stress_point[i] != 0)
        run.lowest_stress_particle = std::min(run.lowest_stress_particle, q.x[i][Dim - 1]);
  }
  const auto& p = simulation.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    run.state[p.id[i]] = {p.x[i], p.v[i]};
    momentum += p.m[i] * p.v[i][Dim - 1];
    mass += p.m[i];
  }
  run.rebound = momentum / mass;
  return run;
}

template <int Dim>
Run<Dim> expect_same_run(const Model<Dim>& setup, const RigidSurface<Dim>& surface, double dx,
                         double V) {
  const Run<Dim> plane = bar_on_wall(setup, false, surface);
  const Run<Dim> facets = bar_on_wall(setup, true, surface);
  EXPECT_EQ(plane.forces.size(), facets.forces.size());
  if (plane.forces.size() != facets.forces.size()) return facets;
  double peak = 0.0, force_difference = 0.0, x_difference = 0.0, v_difference = 0.0;
  for (std::size_t k = 0; k < plane.forces.size(); ++k) {
    peak = std::max(peak, plane.forces[k].norm());
    force_difference = std::max(force_difference, (plane.forces[k] - facets.forces[k]).norm());
  }
  for (const auto& [id, state] : plane.state) {
    const auto& other = facets.state.at(id);
    x_difference = std::max(x_difference, (state.first - other.first).norm());
    v_difference = std::max(v_difference, (state.second - other.second).norm());
  }
  std::printf(
      "%dD: rebound %.6g m/s (plane) %.6g (surface); largest differences: force %.3g "
      "of the peak, position %.3g of the spacing, velocity %.3g of V\n",
      Dim, plane.rebound, facets.rebound, force_difference / peak, x_difference / dx,
      v_difference / V);
  EXPECT_GT(peak, 0.0);
  EXPECT_GT(plane.rebound, 0.5 * V) << "the bar rebounds";
  EXPECT_LT(force_difference, 1e-9 * peak);
  EXPECT_LT(x_difference, 1e-12 * dx);
  EXPECT_LT(v_difference, 1e-9 * V);
  return facets;
}

TEST(RigidSurface, TwoTrianglesGiveTheRigidPlanesBarRunToRoundOff) {
  // A 4 x 4 x 20 mm steel bar at 10 m/s onto z = 0: the plane, and the square [-1 cm, 1 cm]^2
  // of z = 0 cut along its diagonal (which runs under the bar).
  constexpr double dx = 1e-3, V = 10.0, L = 0.02;
  Model<3> setup =
      block<3>(Vec<3>(-0.002, -0.002, 0), Vec<3>(0.002, 0.002, L), dx, Vec<3>(0, 0, -V));
  const double c_L = std::sqrt((K + 4.0 * G / 3.0) / rho0);
  setup.end_time = 3.0 * L / c_L;
  RigidSurface<3> square({{-0.01, -0.01, 0}, {0.01, -0.01, 0}, {0.01, 0.01, 0}, {-0.01, 0.01, 0}},
                         {{0, 1, 2}, {0, 2, 3}}, 2.5 * dx);
  square.offset = 0.5 * dx;
  expect_same_run<3>(setup, square, dx, V);
}

/// The block of block() as stress-point's staggered sets: velocity particles on the nodes of cells
/// of dx, stress particles at the cells' Gauss points, the von Neumann-Richtmyer viscosity.
template <int Dim>
Model<Dim> stress_point_block(const Vec<Dim>& min, const Vec<Dim>& max, double dx,
                              const Vec<Dim>& v) {
  Model<Dim> model;
  model.formulation = FormulationKind::stress_point;
  model.formulation_settings.viscosity.type = ArtificialViscosityType::von_neumann_richtmyer;
  model.particles = testing::staggered_particles<Dim>(stagger_box<Dim>(min, max, dx, 2), rho0, v);
  model.materials = {steel};
  return model;
}

// Stress-point: the bar's lowest nodes start on the wall's offset (1e-3 dx, as the case builder
// sets it for stress-point; a node on the surface itself would have no side), and the two
// triangles must hold them as the plane does.
TEST(RigidSurface, TwoTrianglesGiveTheRigidPlanesStressPointBarRunToRoundOff) {
  constexpr double dx = 1e-3, V = 10.0, L = 0.02, s = 1e-3 * dx;
  Model<3> setup = stress_point_block<3>(Vec<3>(-0.002, -0.002, s), Vec<3>(0.002, 0.002, L + s), dx,
                                         Vec<3>(0, 0, -V));
  const double c_L = std::sqrt((K + 4.0 * G / 3.0) / rho0);
  setup.end_time = 3.0 * L / c_L;
  RigidSurface<3> square({{-0.01, -0.01, 0}, {0.01, -0.01, 0}, {0.01, 0.01, 0}, {-0.01, 0.01, 0}},
                         {{0, 1, 2}, {0, 2, 3}}, 2.5 * dx);
  square.offset = s;
  const auto run = expect_same_run<3>(setup, square, dx, V);
  // The lowest stress particles, at their cells' Gauss points 0.211 dx above the lowest nodes,
  // stay there (the bar is compressed by V / c_L = 0.2 %): they move with the nodes the wall holds
  // (VelocityFollowers::follow_velocities). When they integrated the nodes' accelerations they
  // reached the wall in 3 us (measured: 0.001 dx).
  EXPECT_GT(run.lowest_stress_particle, 0.2 * dx);
}

TEST(RigidSurface, TwoSegmentsGiveTheRigidPlanesBarRunToRoundOff) {
  // A 4 x 40 mm bar (plane strain) onto y = 0: the plane, and two segments meeting at x = 0.3 mm,
  // under the bar.
  constexpr double dx = 0.5e-3, V = 10.0, L = 0.04;
  Model<2> setup = block<2>(Vec<2>(-0.002, 0), Vec<2>(0.002, L), dx, Vec<2>(0, -V));
  const double c_L = std::sqrt((K + 4.0 * G / 3.0) / rho0);
  setup.end_time = 3.0 * L / c_L;
  RigidSurface<2> floor({{-0.01, 0}, {0.0003, 0}, {0.01, 0}}, {{0, 1}, {1, 2}}, 2.5 * dx);
  floor.offset = 0.5 * dx;
  expect_same_run<2>(setup, floor, dx, V);
}

}  // namespace
}  // namespace shard
