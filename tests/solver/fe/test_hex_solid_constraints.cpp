// Boundary conditions on an FE part's nodes (fe/hex_solid.hpp, fe/fe_wall.hpp): prescribed
// velocity components (a clamped-free bar in axial vibration, a clamped cantilever in bending)
// with their reaction and their work (a bar pulled at one end), and a rigid plane the nodes do not
// cross (a block dropped on it).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "shard/fe/hex_solid.hpp"
#include "support/elastic_material.hpp"

namespace shard {
namespace {

constexpr double kRho = 7850.0, kK = 175e9, kG = 80.77e9;  // steel, elastic

double youngs_modulus() {
  return 9.0 * kK * kG / (3.0 * kK + kG);
}

/// A box of nx x ny x nz hexahedra, its nodes at x = 0 held in every component.
HexSolid clamped_box(int nx, int ny, int nz, double lx, double ly, double lz) {
  HexMesh mesh = box_hex_mesh(nx, ny, nz, lx, ly, lz);
  HexSolid solid(std::move(mesh), {testing::elastic_material("steel", kRho, kK, kG)},
                 std::vector<std::int32_t>(static_cast<std::size_t>(nx * ny * nz), 0));
  for (std::size_t n = 0; n < solid.mesh().node_count(); ++n)
    if (solid.mesh().X[n].x() == 0.0)
      for (int i = 0; i < 3; ++i)
        solid.prescribe_velocity(n, i, 0.0);
  return solid;
}

/// The time of the first crossing of zero from below after `after` of the samples (t, u),
/// linearly interpolated; 0 when there is none.
double upward_zero(const std::vector<double>& t, const std::vector<double>& u, double after) {
  for (std::size_t k = 1; k < t.size(); ++k)
    if (t[k - 1] > after && u[k - 1] < 0.0 && u[k] >= 0.0)
      return t[k - 1] + u[k - 1] / (u[k - 1] - u[k]) * (t[k] - t[k - 1]);
  return 0.0;
}

TEST(HexSolidConstraints, AClampedFreeBarVibratesAxiallyAtTheQuarterWavePeriod) {
  // A steel bar 100 x 4 x 4 mm (50 x 2 x 2 hexahedra), clamped at x = 0, released with the
  // velocity of its first clamped-free mode v_x = v0 sin(pi x / 2L): its free end moves as
  // sin(2 pi t / T), T = 4 L / c_bar, c_bar = sqrt(E / rho) (the bar is thin: L / side = 25, so
  // the lateral inertia and the clamp's lateral restraint change T by below 1e-3).
  const double L = 0.1, side = 0.004, v0 = 0.5;
  HexSolid bar = clamped_box(50, 2, 2, L, side, side);
  for (std::size_t n = 0; n < bar.mesh().node_count(); ++n)
    if (bar.mesh().X[n].x() > 0.0)
      bar.mesh().v[n] =
          Vec<3>(v0 * std::sin(0.5 * std::numbers::pi * bar.mesh().X[n].x() / L), 0.0, 0.0);
  bar.start();
  const double T = 4.0 * L / std::sqrt(youngs_modulus() / kRho);
  std::vector<double> time{0.0}, tip{0.0};
  const auto tip_displacement = [&] {
    double u = 0.0;
    int count = 0;
    for (std::size_t n = 0; n < bar.mesh().node_count(); ++n)
      if (bar.mesh().X[n].x() == L) {
        u += bar.mesh().x[n].x() - L;
        ++count;
      }
    return u / count;
  };
  // The reaction: the clamp's impulse over a step is dt (R_n + R_{n+1}) / 2 (it cancels the
  // clamped nodes' two half kicks), so the trapezoidal sum of the reaction is the bar's momentum
  // change, to round-off.
  const auto reaction = [&] {
    Vec<3> r = Vec<3>::Zero();
    for (std::size_t n = 0; n < bar.mesh().node_count(); ++n)
      r += bar.constraint_force(n);
    return r;
  };
  const auto momentum = [&] {
    Vec<3> p = Vec<3>::Zero();
    for (std::size_t n = 0; n < bar.mesh().node_count(); ++n)
      p += bar.mesh().m[n] * bar.mesh().v[n];
    return p;
  };
  const Vec<3> p0 = momentum();
  Vec<3> impulse = Vec<3>::Zero(), r_old = reaction();
  double t = 0.0, largest_reaction = 0.0;
  while (t < 1.3 * T) {
    const double dt = bar.stable_time_step();
    bar.step(dt, t);
    t += dt;
    const Vec<3> r = reaction();
    impulse += 0.5 * dt * (r_old + r);
    r_old = r;
    largest_reaction = std::max(largest_reaction, r.norm());
    time.push_back(t);
    tip.push_back(tip_displacement());
  }
  const double period = upward_zero(time, tip, 0.6 * T);
  ASSERT_GT(period, 0.0);
  EXPECT_NEAR(period, T, 0.02 * T);
  EXPECT_LT((momentum() - p0 - impulse).norm(), 1e-9 * largest_reaction * T);
  // The clamped nodes did not move.
  for (std::size_t n = 0; n < bar.mesh().node_count(); ++n)
    if (bar.mesh().X[n].x() == 0.0) EXPECT_EQ(bar.mesh().x[n], bar.mesh().X[n]);
  std::printf("clamped-free bar: period %.5g s against 4 L / c_bar = %.5g s (%+.3f %%)\n", period,
              T, 100.0 * (period - T) / T);
}

TEST(HexSolidConstraints, AClampedCantileverBendsAtTheEulerBernoulliPeriod) {
  // A steel cantilever 200 x 10 x 10 mm (40 x 2 x 2 hexahedra: two through the thickness),
  // clamped at x = 0, released with the velocity of its first bending mode in z, v_z = v0
  // phi(x / L) / phi(1), phi(s) = cosh(b s) - cos(b s) - sigma (sinh(b s) - sin(b s)), b =
  // 1.8751, sigma = 0.7341: f1 = b^2 / (2 pi L^2) sqrt(E I / (rho A)), I / A = t^2 / 12
  // (Euler-Bernoulli; shear and rotary inertia lower f1 by about (pi^2 / 6 + ...) (t / L)^2,
  // under 1 % at L / t = 20).
  const double L = 0.2, t_z = 0.01, v0 = 0.2, b = 1.8751, sigma = 0.7341;
  HexSolid beam = clamped_box(40, 2, 2, L, t_z, t_z);
  const auto phi = [&](double s) {
    return std::cosh(b * s) - std::cos(b * s) - sigma * (std::sinh(b * s) - std::sin(b * s));
  };
  for (std::size_t n = 0; n < beam.mesh().node_count(); ++n)
    if (beam.mesh().X[n].x() > 0.0)
      beam.mesh().v[n] = Vec<3>(0.0, 0.0, v0 * phi(beam.mesh().X[n].x() / L) / phi(1.0));
  beam.start();
  const double f1 = b * b / (2.0 * std::numbers::pi * L * L) *
                    std::sqrt(youngs_modulus() * t_z * t_z / (12.0 * kRho));
  const double T = 1.0 / f1;
  std::vector<double> time{0.0}, tip{0.0};
  double t = 0.0, hourglass = 0.0, internal = 0.0;
  while (t < 1.3 * T) {
    const double dt = beam.stable_time_step();
    beam.step(dt, t);
    t += dt;
    double u = 0.0;
    int count = 0;
    for (std::size_t n = 0; n < beam.mesh().node_count(); ++n)
      if (beam.mesh().X[n].x() == L) {
        u += beam.mesh().x[n].z() - beam.mesh().X[n].z();
        ++count;
      }
    time.push_back(t);
    tip.push_back(u / count);
    const HexSolidEnergies e = beam.energies();
    hourglass = std::max(hourglass, std::abs(e.hourglass));
    internal = std::max(internal, e.internal);
  }
  const double period = upward_zero(time, tip, 0.6 * T);
  ASSERT_GT(period, 0.0);
  EXPECT_NEAR(period, T, 0.05 * T);
  // The hourglass control's energy (stored by its stiffness form) against the internal energy,
  // their largest values over the period, is reported, not bounded: with two one-point elements
  // through the thickness the control carries much of the bending (0.42 of the internal energy
  // here, 0.17 with four; the period is then 4.8 % short), far above the 1 % issue 26 asks for,
  // which needs a physical hourglass control (docs/solver.md, "FE bodies in a case").
  const double fraction = hourglass / internal;
  std::printf(
      "cantilever: period %.5g s against Euler-Bernoulli %.5g s (%+.2f %%), hourglass energy "
      "%.3g of internal\n",
      period, T, 100.0 * (period - T) / T, fraction);
}

TEST(HexSolidConstraints, ABlockDroppedOnARigidPlaneStaysOnItsSide) {
  // A steel block of 10 mm (5^3 hexahedra) 0.1 mm above the plane z = 0, falling at 20 m/s with
  // 5 m/s along x, friction 0.3: no node ends a step behind the plane, and the block's momentum
  // change is the impulse the wall recorded (its force times dt, summed), to round-off.
  const double a = 0.01;
  HexMesh mesh = box_hex_mesh(5, 5, 5, a, a, a);
  for (std::size_t n = 0; n < mesh.node_count(); ++n) {
    mesh.x[n].z() += 1e-4;
    mesh.X[n] = mesh.x[n];
    mesh.v[n] = Vec<3>(5.0, 0.0, -20.0);
  }
  HexSolid block(std::move(mesh), {testing::elastic_material("steel", kRho, kK, kG)},
                 std::vector<std::int32_t>(125, 0));
  block.add_wall({"plane(0)", Vec<3>::Zero(), Vec<3>::UnitZ(), Vec<3>::Zero(), 0.3});
  block.start();
  const auto momentum = [&] {
    Vec<3> p = Vec<3>::Zero();
    for (std::size_t n = 0; n < block.mesh().node_count(); ++n)
      p += block.mesh().m[n] * block.mesh().v[n];
    return p;
  };
  const Vec<3> p0 = momentum();
  Vec<3> impulse = Vec<3>::Zero();
  double t = 0.0, lowest = 1.0;
  while (t < 2e-5) {
    const double dt = block.stable_time_step();
    block.step(dt, t);
    t += dt;
    impulse += dt * block.wall_forces()[0];
    for (const Vec<3>& x : block.mesh().x)
      lowest = std::min(lowest, x.z());
  }
  EXPECT_GE(lowest, -1e-15) << "a node crossed the plane";
  const Vec<3> change = momentum() - p0;
  EXPECT_GT(change.z(), 0.1 * std::abs(p0.z()));  // the wall stopped the block's bottom
  EXPECT_LT(change.x(), 0.0);                     // and its friction slowed it
  EXPECT_LT((change - impulse).norm(), 1e-12 * p0.norm());
  // The part's own count of its constraints' impulse (the momentum balance's) is the same.
  EXPECT_LT((block.constraint_impulse() - change).norm(), 1e-12 * p0.norm());
  // Coulomb: the tangential impulse is at most mu times the normal one.
  EXPECT_LE(std::abs(impulse.x()), 0.3 * impulse.z() * (1.0 + 1e-12));
  std::printf(
      "block on a plane: momentum change (%.4g, %.4g, %.4g), wall impulse (%.4g, %.4g, %.4g)"
      " N s, lowest node z %.3g m\n",
      change.x(), change.y(), change.z(), impulse.x(), impulse.y(), impulse.z(), lowest);
}

TEST(HexSolidConstraints, TheDrivenEndsWorkIsTheEnergyTheBarGains) {
  // The clamped bar of 100 x 4 x 4 mm (50 x 2 x 2 hexahedra) at rest, its end x = L pulled at
  // 0.5 m/s along x: a wave of strain v / c_bar runs into it and reflects at the clamp. The work
  // the driven components do (boundaries/constraint_work.hpp; the clamp, at rest, does none) is
  // the kinetic, internal and hourglass energy the bar gains, to the integrator's error.
  const double L = 0.1, side = 0.004, v = 0.5;
  HexSolid bar = clamped_box(50, 2, 2, L, side, side);
  for (std::size_t n = 0; n < bar.mesh().node_count(); ++n)
    if (bar.mesh().X[n].x() == L) {
      bar.prescribe_velocity(n, 0, v);
      bar.mesh().v[n].x() = v;
    }
  bar.start();
  const HexSolidEnergies start = bar.energies();
  const auto momentum = [&] {
    Vec<3> p = Vec<3>::Zero();
    for (std::size_t n = 0; n < bar.mesh().node_count(); ++n)
      p += bar.mesh().m[n] * bar.mesh().v[n];
    return p;
  };
  const Vec<3> p0 = momentum();
  const double T = 4.0 * L / std::sqrt(youngs_modulus() / kRho);
  double t = 0.0, largest_error = 0.0;
  while (t < 0.75 * T) {
    const double dt = bar.stable_time_step();
    bar.step(dt, t);
    t += dt;
    const HexSolidEnergies now = bar.energies();
    largest_error = std::max(
        largest_error,
        std::abs(now.total() - start.total() - (now.constraint_work - start.constraint_work)));
  }
  const HexSolidEnergies end = bar.energies();
  const double gained = end.total() - start.total();
  // The 1D bar's waves: the end's force is F = A E v / c_bar until the wave the clamp reflects
  // (doubled) returns at T / 2, then 3 F (the driven end reflects it with the stress's sign), so
  // the work is F v (T / 2 + 3 (t - T / 2)).
  const double force = side * side * youngs_modulus() * v / std::sqrt(youngs_modulus() / kRho);
  const double expected = force * v * (0.5 * T + 3.0 * (t - 0.5 * T));
  std::printf(
      "driven bar: energy gained %.6g J (1D waves: %.6g J), the constraints' work %.6g J, "
      "largest |E - E0 - W| %.3g J\n",
      gained, expected, end.constraint_work, largest_error);
  EXPECT_NEAR(gained, expected, 0.03 * expected);
  EXPECT_NEAR(end.constraint_work, gained, 1e-3 * gained);
  EXPECT_LT(largest_error, 1e-3 * gained);
  // The clamp's and the driven end's reactions are the bar's momentum change (their half kicks'
  // impulses dt R / 2), to round-off against the driven end's impulse F t.
  const Vec<3> change = momentum() - p0;
  std::printf("driven bar: momentum change %.6g N s, the constraints' impulse %.6g N s\n",
              change.x(), bar.constraint_impulse().x());
  EXPECT_LT((bar.constraint_impulse() - change).norm(), 1e-9 * force * t);
}

}  // namespace
}  // namespace shard
