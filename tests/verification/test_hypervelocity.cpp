// F4 (docs/validation.md): hypervelocity impact of an aluminium sphere on a thin aluminium plate,
// from the sample's own cases (samples/hypervelocity): D = 6.35 mm, t = 1.6 mm (t/D = 0.25), 6.7
// km/s along -z, Tillotson aluminium (hydrodynamic), standard SPH, pair damage at 1 GPa. The plate
// lies in -t <= z <= 0 and the impact axis is the z axis.
//
// Measured at every output interval (1 us), from the particles' centres:
//   - hole diameter D_h = 2 (r_min - dx/2): r_min the smallest distance from the axis of a particle
//     of the plate's heaviest fragment (the plate itself, not its debris) whose centre is still in
//     the plate's original thickness band -t <= z <= 0; dx/2 is the particle's half extent. Before
//     perforation D_h is the lattice's 2 (dx / sqrt 2 - dx / 2) = 0.41 dx.
//   - debris: the particles of both bodies behind the rear face, z < -t;
//   - the leading 1 %: the most advanced debris that makes up 1 % of the sphere's mass (a mass
//     quantile, so that single stray particles do not set it and it means the same at every
//     spacing);
//   - the cloud length L = -t - z_L, z_L where the leading 1 % of all the debris ends, and the
//     cloud front's speed dL/dt from L at successive samples;
//   - the leading bubble's front on the axis z_f, where the leading 1 % of the debris near the axis
//     (r < R, the sphere's radius) ends, and the mean axial speed of that leading 1 % (the
//     material's speed at the front; z_f itself falls back into the bubble as the bubble widens
//     and thins near the axis, so its differences are not the material's speed);
//   - the debris' centre-of-mass speed and the radius that holds 95 % of its mass.
//
// Checked: no NaN or infinity in any particle field at any sample; no time-step collapse (every
// step at least 0.1 of the first, taken before impact); momentum to round-off and total energy to
// 1 %; the plate is perforated, with a hole wider than the sphere (at 6.7 km/s a thin plate's hole
// outgrows the projectile), and over half of its particles stay in one piece; a leading bubble: at
// every sample the material at the front near the axis runs ahead of the debris' centre of mass,
// at a speed between V/2 (the interface velocity of a symmetric impact, which the plate's shocked
// material has before the rear face releases it) and 1.1 V (the free-surface velocity 2 u_p = V
// of that release, with a margin for the hot material's expansion); the cloud lengthens from
// sample to sample. Reported, not asserted: the front speed against the 0.85-0.95 V of
// debris-cloud radiographs of such impacts (Piekutowski's; the README says what was and was not
// checked), the hole diameter and cloud length against time, the fragments.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "shard/case/case_reader.hpp"
#include "shard/damage/fragments.hpp"
#include "shard/damage/pair_damage.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/simulation/simulation.hpp"
#include "support/sample_path.hpp"

namespace shard {
namespace {

/// The geometry of the case, read from its file.
struct ImpactGeometry {
  double plate_thickness = 0.0;  ///< m, t
  double rear_face = 0.0;        ///< m, z of the plate's rear face, -t
  double front_face = 0.0;       ///< m, z of the plate's impacted face, 0
  double sphere_radius = 0.0;    ///< m, R
  double impact_speed = 0.0;     ///< m/s, V
  double spacing = 0.0;          ///< m, dx of the plate
  int plate = -1;                ///< body index
  int sphere = -1;
};

ImpactGeometry impact_geometry(const CaseSpec& spec) {
  ImpactGeometry g;
  for (std::size_t b = 0; b < spec.bodies.size(); ++b) {
    const BodySpec& body = spec.bodies[b];
    if (body.name == "plate") {
      g.plate = static_cast<int>(b);
      g.plate_thickness = body.shape.size[2];
      g.front_face = body.shape.centre[2] + 0.5 * g.plate_thickness;
      g.rear_face = g.front_face - g.plate_thickness;
      g.spacing = body.spacing;
    } else if (body.name == "sphere") {
      g.sphere = static_cast<int>(b);
      g.sphere_radius = body.shape.radius;
      g.impact_speed = -body.velocity[2];
    }
  }
  return g;
}

struct CloudSample {
  double time = 0.0;                  ///< s
  double hole_diameter = 0.0;         ///< m
  bool has_front = false;             ///< enough debris near the axis for the 1 % quantile
  double front = 0.0;                 ///< m, z_f
  double front_material_speed = 0.0;  ///< m/s, -mean v_z of the leading 1 % near the axis
  double cloud_length = 0.0;          ///< m, -t - z_L (0 while less than 1 % is behind the plate)
  double cloud_front_speed = 0.0;     ///< m/s, dL/dt from the previous sample (0 for the first)
  double debris_mass = 0.0;           ///< kg behind the rear face
  double debris_cm_speed = 0.0;       ///< m/s, -sum m v_z / sum m of the debris
  double debris_radius_95 = 0.0;      ///< m, radius holding 95 % of the debris mass
  std::size_t fragments = 0;
  std::size_t plate_particles = 0;  ///< in the plate's heaviest fragment
  std::size_t non_finite_fields = 0;
};

template <class T>
bool all_finite(const std::vector<T>& a) {
  if constexpr (std::is_floating_point_v<T>) {
    return std::all_of(a.begin(), a.end(), [](T x) { return std::isfinite(x); });
  } else if constexpr (std::is_integral_v<T>) {
    return true;
  } else {
    return std::all_of(a.begin(), a.end(), [](const T& x) { return x.allFinite(); });
  }
}

CloudSample measure(const Simulation<3>& simulation, const ImpactGeometry& g, double sphere_mass) {
  const Particles<3>& p = simulation.particles();
  CloudSample s;
  s.time = simulation.time();
  p.for_each_field([&](const FieldInfo&, const auto& array) {
    if (!all_finite(array)) ++s.non_finite_fields;
  });

  const FragmentTable<3> table =
      find_fragments(p, simulation.package<PairDamage<3>>().bonds(),
                     simulation.package<PairDamage<3>>().bond_damage(), Kernel<3>::support());
  s.fragments = table.fragments.size();
  std::int32_t plate_fragment = -1;
  for (std::size_t f = 0; f < table.fragments.size() && plate_fragment < 0; ++f)
    if (table.fragments[f].body == g.plate) plate_fragment = static_cast<std::int32_t>(f);

  double r_min = std::numeric_limits<double>::infinity();
  struct Debris {
    double z, r, m, v_z;
  };
  std::vector<Debris> debris, axial;
  double momentum = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double z = p.x[i][2];
    const double r = std::hypot(p.x[i][0], p.x[i][1]);
    if (p.body[i] == g.plate && table.fragment_of[i] == plate_fragment) {
      ++s.plate_particles;
      if (z >= g.rear_face && z <= g.front_face) r_min = std::min(r_min, r);
    }
    if (z < g.rear_face) {
      debris.push_back({z, r, p.m[i], p.v[i][2]});
      if (r < g.sphere_radius) axial.push_back(debris.back());
      s.debris_mass += p.m[i];
      momentum += p.m[i] * p.v[i][2];
    }
  }
  // No plate particle left in the band: no plate to have a hole in (NaN fails the checks).
  s.hole_diameter = std::isfinite(r_min) ? 2.0 * (r_min - 0.5 * g.spacing)
                                         : std::numeric_limits<double>::quiet_NaN();
  if (s.debris_mass > 0.0) s.debris_cm_speed = -momentum / s.debris_mass;

  std::sort(debris.begin(), debris.end(),
            [](const Debris& a, const Debris& b) { return a.r < b.r; });
  double held = 0.0;
  for (const Debris& d : debris) {
    held += d.m;
    if (held >= 0.95 * s.debris_mass) {
      s.debris_radius_95 = d.r;
      break;
    }
  }

  // The leading 1 % of the sphere's mass: over all the debris for the cloud's length, near the
  // axis for the bubble's front.
  const double leading_mass = 0.01 * sphere_mass;
  const auto ahead = [](const Debris& a, const Debris& b) { return a.z < b.z; };
  std::sort(debris.begin(), debris.end(), ahead);
  double mass = 0.0;
  for (const Debris& d : debris) {
    mass += d.m;
    if (mass >= leading_mass) {
      s.cloud_length = g.rear_face - d.z;
      break;
    }
  }
  std::sort(axial.begin(), axial.end(), ahead);
  mass = 0.0;
  double leading_momentum = 0.0;
  for (const Debris& d : axial) {
    mass += d.m;
    leading_momentum += d.m * d.v_z;
    if (mass >= leading_mass) {
      s.has_front = true;
      s.front = d.z;
      s.front_material_speed = -leading_momentum / mass;
      break;
    }
  }
  return s;
}

struct ImpactRun {
  ImpactGeometry geometry;
  std::vector<CloudSample> samples;
  std::size_t particles = 0;
  std::size_t plate_particles = 0;
  long steps = 0;
  double first_dt = 0.0;
  double smallest_dt = 0.0;
  double energy_change = 0.0;    ///< relative
  double momentum_change = 0.0;  ///< |P - P0| / sum m|v|
};

ImpactRun run_impact(const std::string& case_file) {
  const CaseSpec spec = read_case_file(testing::sample_path(case_file));
  ImpactRun run;
  run.geometry = impact_geometry(spec);
  const ImpactGeometry& g = run.geometry;
  Simulation<3> simulation(build_model<3>(spec));
  if (!simulation.package<PairDamage<3>>().active())
    throw std::invalid_argument(case_file + ": the measurement needs pair damage (fragments)");
  const Particles<3>& p = simulation.particles();
  run.particles = p.size();
  double sphere_mass = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.body[i] == g.sphere) sphere_mass += p.m[i];
    if (p.body[i] == g.plate) ++run.plate_particles;
  }
  const Diagnostics d0 = simulation.diagnostics();
  run.first_dt = simulation.last_vote().dt;
  run.smallest_dt = run.first_dt;
  const double interval = spec.output.interval;
  for (int k = 1; !simulation.finished(); ++k) {
    const double sample_time = std::min(k * interval, spec.run.end_time);
    while (!simulation.finished() && simulation.time() < sample_time * (1.0 - 1e-12)) {
      simulation.step();
      if (simulation.last_vote().limit != TimeStepLimit::end_time)
        run.smallest_dt = std::min(run.smallest_dt, simulation.last_vote().dt);
    }
    CloudSample s = measure(simulation, g, sphere_mass);
    if (!run.samples.empty() && run.samples.back().cloud_length > 0.0)
      s.cloud_front_speed =
          (s.cloud_length - run.samples.back().cloud_length) / (s.time - run.samples.back().time);
    run.samples.push_back(s);
  }
  run.steps = simulation.step_index();
  const Diagnostics d = simulation.diagnostics();
  run.energy_change = (d.total_energy() - d0.total_energy()) / d0.total_energy();
  run.momentum_change = std::hypot(d.momentum[0] - d0.momentum[0], d.momentum[1] - d0.momentum[1],
                                   d.momentum[2] - d0.momentum[2]) /
                        d.momentum_scale;

  std::printf(
      "F4 %s: %zu particles, spacing %.3g mm, %ld steps; smallest dt %.3g s = %.3f of the "
      "first (%.3g s); energy change %.2e, momentum change %.2e of sum m|v|\n",
      case_file.c_str(), run.particles, g.spacing * 1e3, run.steps, run.smallest_dt,
      run.smallest_dt / run.first_dt, run.first_dt, run.energy_change, run.momentum_change);
  std::printf(
      "  t[us]  D_h[mm]  D_h/D  L[mm]  (dL/dt)/V  z_f[mm]  v_f/V  v_cm/V  r95[mm]  "
      "debris/m_s  fragments  plate  non-finite\n");
  const double V = g.impact_speed, D = 2.0 * g.sphere_radius;
  for (const CloudSample& s : run.samples)
    std::printf(
        "  %5.2f  %7.2f  %5.2f  %5.2f  %9.3f  %7.2f  %5.3f  %6.3f  %7.2f  %10.3f  %9zu  "
        "%5zu  %zu\n",
        s.time * 1e6, s.hole_diameter * 1e3, s.hole_diameter / D, s.cloud_length * 1e3,
        s.cloud_front_speed / V, s.front * 1e3, s.front_material_speed / V, s.debris_cm_speed / V,
        s.debris_radius_95 * 1e3, s.debris_mass / sphere_mass, s.fragments, s.plate_particles,
        s.non_finite_fields);
  return run;
}

void check_impact(const ImpactRun& run) {
  const ImpactGeometry& g = run.geometry;
  const double V = g.impact_speed, D = 2.0 * g.sphere_radius;
  ASSERT_GE(run.samples.size(), 3u);
  for (const CloudSample& s : run.samples)
    EXPECT_EQ(s.non_finite_fields, 0u) << "at t = " << s.time << " s";
  EXPECT_GT(run.smallest_dt, 0.1 * run.first_dt);
  EXPECT_LT(run.momentum_change, 1e-12);
  EXPECT_LT(std::abs(run.energy_change), 1e-2);

  const CloudSample& last = run.samples.back();
  EXPECT_GT(last.hole_diameter, D) << "the plate is perforated with a hole wider than the sphere";
  EXPECT_GT(last.plate_particles, run.plate_particles / 2) << "a plate with a hole, not shattered";
  ASSERT_TRUE(last.has_front);
  for (std::size_t k = 0; k < run.samples.size(); ++k) {
    const CloudSample& s = run.samples[k];
    if (!s.has_front) continue;
    EXPECT_GT(s.front_material_speed, 0.5 * V) << "at t = " << s.time << " s";
    EXPECT_LT(s.front_material_speed, 1.1 * V) << "at t = " << s.time << " s";
    EXPECT_GT(s.front_material_speed, s.debris_cm_speed)
        << "the bubble leads the cloud, at t = " << s.time << " s";
    if (k > 0 && run.samples[k - 1].cloud_length > 0.0) {
      EXPECT_GT(s.cloud_length, run.samples[k - 1].cloud_length) << "at t = " << s.time << " s";
    }
  }
}

TEST(HypervelocityImpact, DebrisCloudWithLeadingBubbleAtCiResolution) {
  check_impact(run_impact("hypervelocity/hypervelocity-ci.toml"));
}

// The sample's full case (half the spacing, about 63 000 particles, minutes on one thread): run
// with --gtest_also_run_disabled_tests for the README's table.
TEST(HypervelocityImpact, DISABLED_DebrisCloudWithLeadingBubbleAtFullResolution) {
  check_impact(run_impact("hypervelocity/hypervelocity.toml"));
}

}  // namespace
}  // namespace shard
