// The SPH-FE contact of a case (docs/solver.md, "SPH-FE contact"; fe/particle_face_contact.hpp):
// an SPH block dropped on a free FE plate exchanges momentum with it to round-off, conserves
// energy (the contact is conservative, the elements' and the particles' schemes are), leaves no
// particle behind the plate's face at several impact speeds, reports the force on the interface
// as the particles' momentum change, and restarts bit for bit.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "shard/case/case_reader.hpp"
#include "shard/fe/fe_parts.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/simulation/run.hpp"
#include "support/saved_state.hpp"

namespace shard {
namespace {

/// An elastic aluminium plate of 16 x 16 x 2 mm (FE, 1 mm hexahedra) at z in [-2, 0] mm and an
/// elastic aluminium block of 6 x 6 x 4 mm (SPH, 1 mm spacing) above it, its lowest particles
/// `gap` (m) above the plate, falling at `speed` (m/s). `extra` goes into the [[contacts]] entry.
std::string drop_case(double speed, double end_time, double gap = 1.5e-3,
                      const std::string& extra = "") {
  const double z0 = gap - 0.5e-3;  // the block's lower face: its particles are 0.5 mm inside
  char text[2048];
  std::snprintf(text, sizeof text, R"(
[run]
dimension = 3
end_time = %.17g
[[materials]]
name = "al"
eos = "linear"
strength = "von-mises"
parameters = { density = 2700, linear.bulk_modulus = 7.0e10, von_mises.shear_modulus = 2.6e10, von_mises.yield_stress = 1.0e12 }
[[bodies]]
name = "plate"
material = "al"
discretisation = "fe"
shape = { type = "box", min = [-0.008, -0.008, -0.002], max = [0.008, 0.008, 0.0] }
spacing = 0.001
[[bodies]]
name = "block"
material = "al"
shape = { type = "box", min = [-0.003, -0.003, %.17g], max = [0.003, 0.003, %.17g] }
spacing = 0.001
velocity = [0.0, 0.0, %.17g]
[[contacts]]
bodies = ["block", "plate"]
%s
)",
                end_time, z0, z0 + 0.004, -speed, extra.c_str());
  return text;
}

Model<3> build(const std::string& text) {
  return build_model<3>(read_case_string(text, "drop.toml"));
}

/// What a drop does over its steps.
class DropRecorder final : public Observer<3> {
 public:
  void on_start(const Simulation<3>& s) override { record(s); }
  void on_step(const Simulation<3>& s) override { record(s); }

  std::vector<double> time, energy, momentum_z, particle_momentum_z, interface_force_z;
  double momentum_scale = 0.0, fastest_rebound = 0.0;
  /// The smallest height of a particle over the plate's top face (m; negative: in the plate).
  double lowest = 1.0;
  long behind = 0;

 private:
  void record(const Simulation<3>& s) {
    const Diagnostics d = s.diagnostics();
    const Particles<3>& p = s.particles();
    const HexMesh& plate = s.package<FeParts>().parts()[0].mesh();
    double particles_z = 0.0, centre_v = 0.0, mass = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      particles_z += p.m[i] * p.v[i].z();
      mass += p.m[i];
      lowest = std::min(lowest, p.x[i].z() - top_of(plate, p.x[i]));
    }
    centre_v = particles_z / mass;
    fastest_rebound = std::max(fastest_rebound, centre_v);
    const ParticleFaceContact& contact = s.package<FeParts>().contacts()[0];
    time.push_back(s.time());
    energy.push_back(d.total_energy());
    momentum_z.push_back(d.momentum[2]);
    particle_momentum_z.push_back(particles_z);
    interface_force_z.push_back(contact.interaction_forces()[0].z());
    momentum_scale = std::max(momentum_scale, d.momentum_scale);
    behind += contact.penetrating_particles();
  }

  /// The plate's top face under y: the bilinear interpolation of its top nodes' heights in the
  /// cell of the 16 x 16 grid of 1 mm (fe/hex_mesh.hpp's numbering) that y's x and y are in.
  static double top_of(const HexMesh& plate, const Vec<3>& y) {
    const int n = 16;
    const double u = std::clamp((y.x() + 0.008) / 0.001, 0.0, n - 1e-9);
    const double v = std::clamp((y.y() + 0.008) / 0.001, 0.0, n - 1e-9);
    const int i = static_cast<int>(u), j = static_cast<int>(v);
    const auto z = [&](int a, int b) {
      return plate.x[static_cast<std::size_t>(a + (n + 1) * (b + (n + 1) * 2))].z();
    };
    const double s = u - i, t = v - j;
    return (1 - s) * (1 - t) * z(i, j) + s * (1 - t) * z(i + 1, j) + (1 - s) * t * z(i, j + 1) +
           s * t * z(i + 1, j + 1);
  }
};

DropRecorder drop(double speed, double end_time, double gap = 1.5e-3) {
  Simulation<3> simulation(build(drop_case(speed, end_time, gap)));
  DropRecorder recorder;
  Observer<3>* observers[] = {&recorder};
  const RunOutcome outcome = run(simulation, std::span<Observer<3>* const>(observers));
  EXPECT_TRUE(outcome.completed()) << outcome.status_text();
  return recorder;
}

TEST(FeContactCase, ABlockBouncesOffAFreePlateConservingMomentumAndEnergy) {
  // 50 m/s from 1 mm over the plate: the block's lowest layer comes to dp / 2 after 10 us (its
  // potential is negligible at the start: (W(2 mm) / W(dp))^4 = 8e-6); the impact lasts about
  // twice the block's height over its wave speed (1.5 us) and the plate's response.
  const DropRecorder r = drop(50.0, 30e-6, 1e-3);
  // Momentum: the contact's forces on the particles and the nodes are equal and opposite and
  // both take them in the same half kicks: the total is constant to round-off of its scale.
  for (std::size_t k = 0; k < r.time.size(); ++k)
    ASSERT_NEAR(r.momentum_z[k], r.momentum_z[0], 1e-12 * r.momentum_scale) << "step " << k;
  // The block came back up: the contact passed its momentum to the plate and took some back.
  const double p0 = r.particle_momentum_z.front();
  EXPECT_LT(p0, 0.0);
  EXPECT_GT(r.fastest_rebound, 0.0) << "the block did not rebound";
  // The interface force, in the same half kicks (the force of step k acts over half of step k
  // and half of step k + 1), integrates to the particles' momentum change: within 1e-9 of the
  // initial momentum (the rest is the SPH sums', which cancel).
  double impulse = 0.0;
  for (std::size_t k = 0; k + 1 < r.time.size(); ++k)
    impulse +=
        0.5 * (r.interface_force_z[k] + r.interface_force_z[k + 1]) * (r.time[k + 1] - r.time[k]);
  EXPECT_NEAR(r.particle_momentum_z.back() - p0, impulse, 1e-9 * std::abs(p0));
  // Energy: the contact potential is conservative and stored in the balance; the particles'
  // artificial viscosity and the elements' bulk viscosity turn kinetic into internal energy,
  // also in it. Within 1 % of the initial (kinetic) energy over the impact.
  double worst = 0.0;
  for (const double e : r.energy)
    worst = std::max(worst, std::abs(e - r.energy.front()) / r.energy.front());
  EXPECT_LT(worst, 1e-2);
  // No particle got behind the plate's face.
  EXPECT_EQ(r.behind, 0);
  EXPECT_GT(r.lowest, 0.0);
  std::printf("drop at 50 m/s: rebound %.3g m/s, energy error %.3g, lowest particle %.3g mm\n",
              r.fastest_rebound, worst, 1e3 * r.lowest);
}

TEST(FeContactCase, NoParticlePassesThePlateAtSeveralSpeeds) {
  // Up to a tenth of the wave speed: the potential's linear piece below d* never weakens, so a
  // particle is stopped before it is through the 2 mm plate (which the block drives down at
  // up to about half its speed); it may get behind the face, but never to the plate's
  // mid-plane.
  for (const double speed : {100.0, 300.0, 600.0}) {
    const double end_time = 1.3e-3 / speed + 8e-6;  // the gap closed, then the impact
    const DropRecorder r = drop(speed, end_time);
    for (std::size_t k = 0; k < r.time.size(); ++k)
      ASSERT_NEAR(r.momentum_z[k], r.momentum_z[0], 1e-12 * r.momentum_scale) << speed;
    EXPECT_GT(r.lowest, -1e-3) << speed << " m/s: a particle reached the plate's mid-plane";
    if (r.lowest < 0.0) EXPECT_GT(r.behind, 0) << "a particle behind the face was not seen";
    std::printf("drop at %.0f m/s: lowest particle %.3g mm, particle-steps behind the face %ld\n",
                speed, 1e3 * r.lowest, r.behind);
  }
}

TEST(FeContactCase, ARestartWithContactAndFrictionEqualsTheUninterruptedRun) {
  // The block slides as it falls (a tangential velocity), with Coulomb friction.
  std::string text = drop_case(30.0, 1.0, 0.6e-3, "static_friction = 0.3");
  text.replace(text.find("velocity = [0.0, 0.0, "), 22, "velocity = [5.0, 0.0, ");
  Simulation<3> whole(build(text));
  StateArchive checkpoint;
  const long steps = 90, k = 41;
  while (whole.step_index() < steps) {
    whole.step();
    if (whole.step_index() == k) checkpoint = testing::saved_state(whole);
  }
  ASSERT_GT(std::abs(whole.package<FeParts>().contacts()[0].interaction_forces()[0].x()), 0.0)
      << "no friction acted";
  Simulation<3> restarted(build(text));
  restarted.restore_state(checkpoint);
  EXPECT_TRUE(testing::saved_state(restarted) == checkpoint) << "restore lost state";
  while (restarted.step_index() < steps)
    restarted.step();
  EXPECT_TRUE(testing::saved_state(whole) == testing::saved_state(restarted));
  const Particles<3>& a = whole.particles();
  const Particles<3>& b = restarted.particles();
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_EQ(std::memcmp(a.v[i].data(), b.v[i].data(), sizeof(Vec<3>)), 0) << i;
}

}  // namespace
}  // namespace shard
