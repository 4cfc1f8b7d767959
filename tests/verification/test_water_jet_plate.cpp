// The water jet of samples/water-jet-plate (docs/validation.md, cases G1 and G2) run from the
// samples' cases: a water cylinder (SPH, R = 5 mm, 100 m/s) on an FE plate, a quarter of it by
// symmetry planes, through the SPH-FE contact (fe/particle_face_contact.hpp).
//
// G1, the rigid plate (every node held): Wilbeck's analysis of bird strike (Wilbeck 1978,
// AFML-TR-77-134) gives the Hugoniot pressure P_H = rho0 (c0 + s u0) u0 = 184.2 MPa at the
// plate's centre on impact and, in steady flow, the stagnation pressure rho0 u0^2 / 2 = 5.0 MPa
// there, with the total force the jet's momentum flux rho0 u0^2 A (196.3 N on the quarter). The
// gauge is the contact's force on the plate's nodes within 1 mm of the centre over their
// tributary area. At the samples' 0.5 mm (10 particles across the radius) the shock is smeared
// over about three spacings and released from the edge within R / Us = 2.7 us, so the peak is
// short of P_H (measured 119 MPa, -35 %; 177 MPa, -4 %, at 0.25 mm: README.md); this test holds
// the peak within [0.55, 1.1] P_H and the mean total force over 60-120 us (the steady flow) within
// 15 % of the momentum flux, and reports the centre's mean pressure there.
// G2, the aluminium plate clamped along its edges: the z-momentum the particles and the nodes
// have changes only by the clamps' impulse, to round-off; no particle gets behind the plate's
// face; the peak deflection under the centre is reported (README.md compares it with a finer
// run's).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "shard/case/case_reader.hpp"
#include "shard/fe/fe_parts.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/simulation/run.hpp"
#include "support/sample_path.hpp"

namespace shard {
namespace {

constexpr double kRho = 1000.0, kSpeed = 100.0, kRadius = 0.005;
const double kHugoniot = kRho * (1650.0 + 1.92 * kSpeed) * kSpeed;
const double kFlux = kRho * kSpeed * kSpeed * M_PI * kRadius * kRadius / 4.0;  // the quarter

/// Per step: the contact's force on the plate (z), the gauge's pressure, the total z-momentum,
/// the clamps' z-reaction, the centre's deflection and the lowest particle over the face.
class JetRecorder final : public Observer<3> {
 public:
  void on_start(const Simulation<3>& s) override { record(s); }
  void on_step(const Simulation<3>& s) override { record(s); }

  std::vector<double> time, force, gauge, momentum, reaction, deflection;
  double momentum_scale = 0.0;
  HexSolidEnergies plate_energies;  ///< at the last step
  long behind = 0;

 private:
  void record(const Simulation<3>& s) {
    const FeParts& fe = s.package<FeParts>();
    const HexSolid& plate = fe.parts()[0];
    const HexMesh& mesh = plate.mesh();
    double gauge_force = 0.0, gauge_area = 0.0, clamp = 0.0;
    std::size_t centre = 0;
    const double e = 0.0005, edge = mesh.X[mesh.node_count() - 1].x();
    for (std::size_t n = 0; n < mesh.node_count(); ++n) {
      const Vec<3>& X = mesh.X[n];
      if (std::abs(X.z()) < 1e-9 && std::hypot(X.x(), X.y()) < 1e-3 + 1e-9) {
        const auto side = [&](double c) { return c < 1e-9 || c > edge - 1e-9 ? e / 2 : e; };
        gauge_force += plate.external_forces()[n].z();
        gauge_area += side(X.x()) * side(X.y());
      }
      if (X.squaredNorm() < 1e-18) centre = n;
      clamp += plate.constraint_force(n).z();
    }
    const Diagnostics d = s.diagnostics();
    time.push_back(s.time());
    force.push_back(fe.contacts()[0].interaction_forces()[0].z());  // on the jet, up
    gauge.push_back(-gauge_force / gauge_area);
    momentum.push_back(d.momentum[2]);
    reaction.push_back(clamp);
    deflection.push_back(mesh.x[centre].z() - mesh.X[centre].z());
    momentum_scale = std::max(momentum_scale, d.momentum_scale);
    behind += fe.contacts()[0].penetrating_particles();
    plate_energies = plate.energies();
  }
};

JetRecorder run_sample(const char* file, double end_time) {
  CaseSpec spec = read_case_file(testing::sample_path(file));
  spec.run.end_time = end_time;
  Simulation<3> simulation(build_model<3>(spec));
  JetRecorder recorder;
  Observer<3>* observers[] = {&recorder};
  const RunOutcome outcome = run(simulation, std::span<Observer<3>* const>(observers));
  EXPECT_TRUE(outcome.completed()) << outcome.status_text();
  return recorder;
}

/// The time average of `values` over [from, to] (trapezoids on the steps).
double mean_over(const JetRecorder& r, const std::vector<double>& values, double from, double to) {
  double sum = 0.0, span = 0.0;
  for (std::size_t k = 0; k + 1 < r.time.size(); ++k) {
    if (r.time[k] < from || r.time[k + 1] > to) continue;
    const double dt = r.time[k + 1] - r.time[k];
    sum += 0.5 * (values[k] + values[k + 1]) * dt;
    span += dt;
  }
  return sum / span;
}

TEST(WaterJetPlate, G1RigidPlateHugoniotPeakAndSteadyMomentumFlux) {
  const JetRecorder r = run_sample("water-jet-plate/rigid-plate.toml", 120e-6);
  const double peak = *std::max_element(r.gauge.begin(), r.gauge.begin() + r.gauge.size() / 4);
  const double steady_force = mean_over(r, r.force, 60e-6, 120e-6);
  const double steady_centre = mean_over(r, r.gauge, 60e-6, 120e-6);
  std::printf(
      "G1: peak %.1f MPa (P_H %.1f, %+.1f %%), steady force %.1f N (flux %.1f, %+.1f %%), "
      "centre %.2f MPa (stagnation %.2f)\n",
      peak / 1e6, kHugoniot / 1e6, 100 * (peak / kHugoniot - 1), steady_force, kFlux,
      100 * (steady_force / kFlux - 1), steady_centre / 1e6, 0.5 * kRho * kSpeed * kSpeed / 1e6);
  EXPECT_GT(peak, 0.55 * kHugoniot);
  EXPECT_LT(peak, 1.1 * kHugoniot);
  EXPECT_NEAR(steady_force, kFlux, 0.15 * kFlux);
  EXPECT_EQ(r.behind, 0);
}

TEST(WaterJetPlate, G2ClampedPlateTakesTheMomentumAndNoParticlePasses) {
  const JetRecorder r = run_sample("water-jet-plate/aluminium-plate.toml", 60e-6);
  // P(t) - P(0) = the clamps' impulse, sum of dt (R_k + R_{k+1}) / 2 (their reaction is held over
  // the step as the contact's forces are).
  double impulse = 0.0, worst = 0.0;
  for (std::size_t k = 0; k + 1 < r.time.size(); ++k) {
    impulse += 0.5 * (r.reaction[k] + r.reaction[k + 1]) * (r.time[k + 1] - r.time[k]);
    worst = std::max(worst, std::abs(r.momentum[k + 1] - r.momentum[0] - impulse));
  }
  EXPECT_LT(worst, 1e-12 * r.momentum_scale);
  EXPECT_GT(std::abs(impulse), 0.1 * std::abs(r.momentum[0])) << "the clamps took little";
  EXPECT_EQ(r.behind, 0);
  const double peak = *std::min_element(r.deflection.begin(), r.deflection.end());
  std::printf(
      "G2: peak deflection %.3f mm; momentum balance to %.2g of sum m|v|; clamps' "
      "impulse %.4g of the jet's momentum; the plate's hourglass energy %.3g of its internal\n",
      1e3 * peak, worst / r.momentum_scale, impulse / r.momentum[0],
      r.plate_energies.hourglass / r.plate_energies.internal);
  EXPECT_LT(peak, -1e-4);  // the plate deflected (README.md: 0.98 mm at 40 us)
}

}  // namespace
}  // namespace shard
