// An explicit FE part of hexahedra on its own (fe/hex_solid.hpp): lumped mass, the hourglass
// control against an hourglass mode, and an elastic wave in a bar under uniaxial strain.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "shard/fe/hex_solid.hpp"
#include "shard/materials/von_mises_strength.hpp"
#include "support/elastic_material.hpp"

namespace shard {
namespace {

constexpr double kRho = 7850.0, kK = 160e9, kG = 80e9;  // a steel-like elastic solid

double p_wave_speed() {
  return std::sqrt((kK + 4.0 * kG / 3.0) / kRho);
}

HexSolid one_cube(double a, HexHourglassParameters hourglass) {
  HexMesh mesh = box_hex_mesh(1, 1, 1, a, a, a);
  HexSolidParameters parameters;
  parameters.hourglass = hourglass;
  return HexSolid(std::move(mesh), {testing::elastic_material("steel", kRho, kK, kG)}, {0},
                  parameters);
}

TEST(HexSolid, LumpedMassSharesEachElementsMassAmongItsNodes) {
  HexMesh mesh = box_hex_mesh(3, 2, 2, 0.3, 0.2, 0.2);
  HexSolid solid(std::move(mesh), {testing::elastic_material("steel", kRho, kK, kG)},
                 std::vector<std::int32_t>(12, 0));
  double total = 0.0;
  for (double m : solid.mesh().m)
    total += m;
  EXPECT_NEAR(total, kRho * 0.3 * 0.2 * 0.2, 1e-12 * total);
  // A corner node has one element, an interior edge node of the 3 x 2 x 2 box four.
  const double element_mass = kRho * 1e-3;
  EXPECT_NEAR(solid.mesh().m[0], element_mass / 8.0, 1e-15);
  const std::size_t centre = 1 + 4 * (1 + 3 * 1);  // node (1, 1, 1): eight elements
  EXPECT_NEAR(solid.mesh().m[centre], element_mass, 1e-14);
}

TEST(HexSolid, ViscousHourglassForceIsTheFormulasOnAnHourglassMode) {
  // On a cube of side a the orthogonalised vectors are Gamma themselves and B = +-1/(4a), so
  // the mode v_x = w Gamma_0 has g_x0 = 8 w and the force f_xI = -c_v 8 w Gamma_0I with
  // c_v = kappa rho c a^2 / 4. Exact algebra: tolerance 1e-12 relative.
  const double a = 0.01, w = 0.3, kappa = 0.1;
  HexSolid solid = one_cube(a, {HexHourglassForm::viscous, kappa});
  for (int I = 0; I < 8; ++I)
    solid.mesh().v[I] = Vec<3>(w * kHexHourglassBase[0][I], 0.0, 0.0);
  solid.start();
  const double c_v = kappa * kRho * p_wave_speed() * a * a / 4.0;
  for (int I = 0; I < 8; ++I) {
    const Vec<3> expected(-c_v * 8.0 * w * kHexHourglassBase[0][I], 0.0, 0.0);
    EXPECT_LT((solid.hourglass_nodal_forces()[I] - expected).norm(), 1e-12 * expected.norm());
    // The one-point element sees no strain: no stress force at all.
    EXPECT_LT(solid.stress_nodal_forces()[I].norm(), 1e-12 * expected.norm());
  }
}

TEST(HexSolid, StiffnessHourglassControlResistsTheModeTheOnePointElementDoesNot) {
  // The mode u_x = d Gamma_0 of a free cube of side a. The stiffness form gives f_xI = -8 c_s d
  // Gamma_0I with c_s = kappa rho c^2 V (B:B) / 8 = (3/16) kappa rho c^2 a, so with the nodal
  // mass m = rho a^3 / 8 the mode oscillates at omega^2 = 8 c_s / m = 12 kappa c^2 / a^2.
  const double a = 0.01, w = 1e-2, kappa = 0.1;
  const double c = p_wave_speed();
  const double omega = std::sqrt(12.0 * kappa) * c / a;
  const double dt = 0.01 * a / c;  // omega dt = 0.011: leapfrog's phase error (omega dt)^2 / 24
  const int quarter = static_cast<int>(std::round(0.5 * std::numbers::pi / omega / dt));
  // Without control: the one-point element gives no force; the mode moves at constant velocity.
  {
    HexSolid free = one_cube(a, {HexHourglassForm::none, 0.0});
    for (int I = 0; I < 8; ++I)
      free.mesh().v[I] = Vec<3>(w * kHexHourglassBase[0][I], 0, 0);
    free.start();
    for (int n = 0; n < quarter; ++n)
      free.step(dt);
    // Displacement w t with t = quarter dt; amplitude d / a = 1.4e-4: the second-order change of
    // B with the shape gives a stress of order (d / a)^2 G: tolerance 1e-6 relative on v.
    for (int I = 0; I < 8; ++I)
      EXPECT_NEAR(free.mesh().v[I].x(), w * kHexHourglassBase[0][I], 1e-6 * w);
  }
  HexSolid solid = one_cube(a, {HexHourglassForm::stiffness, kappa});
  for (int I = 0; I < 8; ++I)
    solid.mesh().v[I] = Vec<3>(w * kHexHourglassBase[0][I], 0, 0);
  solid.start();
  for (int n = 0; n < quarter; ++n)
    solid.step(dt);
  // After a quarter period the mode is at rest at its amplitude d = w / omega: within 1 % (the
  // rounding of the quarter period to whole steps shifts the phase by up to omega dt / 2 =
  // 0.6 %, which changes the amplitude by its square and the velocity by up to 0.6 % of w).
  const double d_expected = w / omega;
  const double c_s = 3.0 / 16.0 * kappa * kRho * c * c * a;
  for (int I = 0; I < 8; ++I) {
    const double d = (solid.mesh().x[I].x() - solid.mesh().X[I].x()) / kHexHourglassBase[0][I];
    EXPECT_NEAR(d, d_expected, 1e-2 * d_expected) << "node " << I;
    EXPECT_LT(std::abs(solid.mesh().v[I].x()), 1e-2 * w) << "node " << I;
    // The force is the formula's at the current displacement (1e-3: Q integrates c_s g with the
    // trapezoidal rule, x the midpoint rule, both to (omega dt)^2 = 1.2e-4, and c_s changes with
    // the shape to order d / a = 1.4e-4).
    const double f = solid.hourglass_nodal_forces()[I].x();
    EXPECT_NEAR(f, -8.0 * c_s * d * kHexHourglassBase[0][I], 1e-3 * 8.0 * c_s * d);
    // The one-point stiffness does not resist: its force is below 1e-3 of the control's.
    EXPECT_LT(solid.stress_nodal_forces()[I].norm(), 1e-3 * std::abs(f));
  }
  // The mode's energy went into the control's (stored) energy: total conserved to 1e-4.
  const HexSolidEnergies e = solid.energies();
  const double e0 = 0.5 * kRho * a * a * a * w * w;
  EXPECT_NEAR(e.total(), e0, 1e-4 * e0);
  EXPECT_GT(e.hourglass, 0.99 * e0);
}

// A bar of nx x 3 x 3 hexahedra (1 mm), moving at v0 along -x onto its fixed end x = 0, with
// its lateral faces held (uniaxial strain). The mesh is distorted: every node off the end planes
// moved along x by up to 0.2 mm, so the elements are not boxes and the hourglass control has
// work to do.
constexpr int kBarElements = 200, kBarSection = 3;
constexpr double kBarSpacing = 1e-3;

std::size_t bar_node(int i, int j, int k) {
  return i + (kBarElements + 1) * (j + (kBarSection + 1) * k);
}

HexSolid uniaxial_strain_bar(const Material& material, double v0) {
  const int nx = kBarElements, ny = kBarSection;
  const double dx = kBarSpacing;
  HexMesh mesh = box_hex_mesh(nx, ny, ny, nx * dx, ny * dx, ny * dx);
  std::mt19937 random(3);
  std::uniform_real_distribution<double> shift(-0.2 * dx, 0.2 * dx);
  for (int k = 0; k <= ny; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 1; i < nx; ++i)
        mesh.x[bar_node(i, j, k)].x() += shift(random);
  mesh.X = mesh.x;
  for (auto& v : mesh.v)
    v = Vec<3>(-v0, 0.0, 0.0);
  HexSolid solid(std::move(mesh), {material}, std::vector<std::int32_t>(nx * ny * ny, 0));
  for (int k = 0; k <= ny; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const std::size_t n = bar_node(i, j, k);
        if (i == 0) solid.prescribe_velocity(n, 0, 0.0);
        if (j == 0 || j == ny) solid.prescribe_velocity(n, 1, 0.0);
        if (k == 0 || k == ny) solid.prescribe_velocity(n, 2, 0.0);
      }
  solid.start();
  return solid;
}

/// Steps the solid at its stable step from t to t_end.
void run_to(HexSolid& solid, double& t, double t_end) {
  while (t < t_end) {
    const double dt = std::min(solid.stable_time_step(), t_end - t);
    solid.step(dt);
    t += dt;
  }
}

/// The mean sigma_xx of the elements whose centroid lies in (x0, x1), Pa.
double mean_axial_stress(const HexSolid& solid, double x0, double x1) {
  const Particles<3>& p = solid.points();
  double sigma = 0.0;
  int count = 0;
  for (std::size_t k = 0; k < p.size(); ++k)
    if (p.x[k].x() > x0 && p.x[k].x() < x1) {
      sigma += p.S[k](0, 0) - p.p[k] - p.q[k];
      ++count;
    }
  return sigma / count;
}

/// The mean v_x of node plane i, m/s.
double plane_velocity(const HexSolid& solid, int i) {
  double sum = 0.0;
  for (int k = 0; k <= kBarSection; ++k)
    for (int j = 0; j <= kBarSection; ++j)
      sum += solid.mesh().v[bar_node(i, j, k)].x();
  return sum / ((kBarSection + 1) * (kBarSection + 1));
}

/// The wave front: going from the free end towards x = 0, the first node plane whose mean v_x
/// rises above v_front, its position interpolated between that plane and the next (planes at
/// i dx), m.
double front_position(const HexSolid& solid, double v_front) {
  for (int i = kBarElements - 1; i > 0; --i) {
    const double vi = plane_velocity(solid, i);
    if (vi > v_front) {
      const double vn = plane_velocity(solid, i + 1);
      return (i + (v_front - vi) / (vn - vi)) * kBarSpacing;
    }
  }
  return 0.0;
}

TEST(HexSolid, ElasticWaveInABarUnderUniaxialStrainTravelsAtThePWaveSpeed) {
  // A compression wave runs from x = 0 at c = sqrt((K + 4G/3) / rho), leaving the bar at rest
  // behind it under sigma_xx = -rho c v0.
  const double v0 = 10.0;
  HexSolid solid = uniaxial_strain_bar(testing::elastic_material("steel", kRho, kK, kG), v0);
  const double e0 = solid.energies().total();
  const double c = p_wave_speed();
  const double length = kBarElements * kBarSpacing;
  double t = 0.0;
  const double t1 = 0.25 * length / c, t2 = 0.75 * length / c;
  run_to(solid, t, t1);
  const double s1 = front_position(solid, -0.5 * v0);
  run_to(solid, t, t2);
  const double s2 = front_position(solid, -0.5 * v0);
  const double speed = (s2 - s1) / (t2 - t1);
  // Within 0.5 %: the one-point hexahedron with lumped mass is dispersive (short waves lag the
  // front), but its long waves travel at c, and the front's midpoint moves with them; the
  // distortion of the mesh shifts each plane by up to 0.2 dx, a 0.4 % error over the 100 mm the
  // front covers if it did not average out over the cross-section's 16 nodes.
  EXPECT_NEAR(speed, c, 5e-3 * c) << "front at " << s1 << " and " << s2 << " m";
  // The stress behind the front, in the elements between 20 % and 60 % of the front's distance:
  // sigma_xx = -rho c v0 within 1 % (the ringing behind the front, partly damped by the bulk
  // viscosity, averages out over these 60 elements along the bar).
  const double sigma = mean_axial_stress(solid, 0.2 * s2, 0.6 * s2);
  EXPECT_NEAR(sigma, -kRho * c * v0, 1e-2 * kRho * c * v0);
  // Energy: kinetic + internal + hourglass conserved to 1e-3 of the initial kinetic energy (the
  // central difference's energy error is second order in dt; the fixed end does no work).
  const HexSolidEnergies e = solid.energies();
  EXPECT_NEAR(e.total(), e0, 1e-3 * e0);
  EXPECT_GT(e.internal, 0.3 * e0);
  // The hourglass control takes below 1 % of the internal energy.
  EXPECT_LT(std::abs(e.hourglass), 1e-2 * e.internal);
  std::printf(
      "wave speed %.2f m/s (c %.2f), sigma_xx %.4g Pa (%.4g), energy error %.3g, "
      "hourglass / internal %.3g, steps of %.3g s\n",
      speed, c, sigma, -kRho * c * v0, (e.total() - e0) / e0, e.hourglass / e.internal,
      solid.stable_time_step());
}

TEST(HexSolid, ElasticPlasticBarCarriesTheHugoniotElasticLimitInItsPrecursor) {
  // The same bar of an elastic-perfectly-plastic solid (von Mises, Y0 = 300 MPa) at v0 = 100 m/s:
  // an elastic precursor at c_L = sqrt((K + 4G/3) / rho) carries the Hugoniot elastic limit
  // sigma_xx = -Y0 (K + 4G/3) / (2G) (uniaxial strain: S_xx = 2/3 Y0 at yield), and the plastic
  // wave follows at the bulk speed c_B = sqrt(K / rho). The elements' radial return is the
  // materials' return_to_yield_surface.
  const double v0 = 100.0, Y0 = 300e6;
  Material material = testing::elastic_material("steel", kRho, kK, kG);
  material.strength = std::make_shared<VonMisesStrength>(VonMisesParameters{kG, Y0, 0.0});
  HexSolid solid = uniaxial_strain_bar(material, v0);
  const double e0 = solid.energies().total();
  const double c_L = p_wave_speed(), c_B = std::sqrt(kK / kRho);
  const double length = kBarElements * kBarSpacing;
  double t = 0.0;
  run_to(solid, t, 0.75 * length / c_L);
  const double hel = Y0 * (kK + 4.0 * kG / 3.0) / (2.0 * kG);
  // The plateau between the two fronts (c_B t = 116 mm, c_L t = 150 mm): its middle 40 %, away
  // from the fronts' ramps of a few elements. Within 2 %: the linear EOS's p = K (rho / rho0 - 1)
  // differs from K times the small strain by the strain, 0.2 % at the HEL; the rest is the ringing
  // behind the precursor front over these 14 elements.
  const double gap = (c_L - c_B) * t;
  const double plateau = mean_axial_stress(solid, c_B * t + 0.3 * gap, c_B * t + 0.7 * gap);
  EXPECT_NEAR(plateau, -hel, 2e-2 * hel);
  // Behind the plastic front the elements have flowed; ahead of the precursor none has.
  const Particles<3>& p = solid.points();
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.x[k].x() < 0.8 * c_B * t) {
      EXPECT_GT(p.eps_p[k], 1e-3) << "element " << k;
    } else if (p.x[k].x() > 1.1 * c_L * t) {
      EXPECT_EQ(p.eps_p[k], 0.0) << "element " << k;
    }
  }
  // Energy conserved to 1e-3: the plastic work goes into e through S : D.
  const HexSolidEnergies e = solid.energies();
  EXPECT_NEAR(e.total(), e0, 1e-3 * e0);
  EXPECT_LT(std::abs(e.hourglass), 1e-2 * e.internal);
  std::printf("precursor %.4g Pa (HEL %.4g), energy error %.3g, hourglass / internal %.3g\n",
              plateau, -hel, (e.total() - e0) / e0, e.hourglass / e.internal);
}

}  // namespace
}  // namespace shard
