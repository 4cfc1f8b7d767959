// Symmetry planes (boundaries/symmetry_plane.hpp, image_particles.hpp): a model of the half,
// quarter or eighth of a symmetric problem must follow the whole problem's particles exactly,
// up to the round-off of a different summation order. The problem: an elastic-plastic aluminium
// block [-L, L]^Dim squeezed by a velocity field with both normal and shear components, even
// under each mirror x_d -> -x_d, run for 4 us (plastic flow from the first microsecond), with a
// thin Verlet skin so that the pair list is rebuilt and the particles re-sorted many times.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>

#include "shard/formulations/total_lagrangian.hpp"
#include "shard/materials/material_library.hpp"
#include "shard/preprocessor/lattice_fill.hpp"
#include "shard/preprocessor/staggered_fill.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard {
namespace {

constexpr double kHalfWidth = 0.006;  // m, L
constexpr double kSqueeze = 50.0;     // m/s, V

struct Variant {
  std::string formulation;
  DensityMethod density = DensityMethod::continuity;
  ArtificialViscosityType viscosity = ArtificialViscosityType::monaghan;
  /// total-lagrangian: FormulationSettings::reference_update_strain (0: no updates).
  double reference_update_strain = 0.0;
};

/// The whole block (planes = 0) or its part on the positive side of the first `planes`
/// coordinate planes, which become symmetry planes.
/// For stress-point the staggered sets of a box of per_side + 1 cells, [-L - dx/2, L + dx/2]^Dim,
/// so that the planes x_d = 0 lie between two layers of nodes (at -dx/2 and dx/2) and cut the
/// middle cells between their Gauss points.
template <int Dim>
Model<Dim> squeezed_block(const Variant& variant, int per_side, int planes) {
  const double dx = 2.0 * kHalfWidth / per_side;
  const bool staggered = variant.formulation == "stress-point";
  struct {
    std::vector<Vec<Dim>> x;
    std::vector<double> volume;
  } fill;
  std::vector<std::int32_t> stress;
  if (staggered) {
    const double half = kHalfWidth + 0.5 * dx;
    const auto sets = stagger_box<Dim>(Vec<Dim>::Constant(-half), Vec<Dim>::Constant(half), dx, 2);
    fill.x = sets.velocity_x;
    fill.volume = sets.velocity_volume;
    stress.assign(fill.x.size(), 0);
    for (const Vec<Dim>& x : sets.stress_x) {
      fill.x.push_back(x);
      fill.volume.push_back(sets.stress_volume);
      stress.push_back(1);
    }
  } else {
    const auto lattice =
        fill_box<Dim>(Vec<Dim>::Constant(-kHalfWidth), Vec<Dim>::Constant(kHalfWidth), dx);
    fill.x = lattice.x;
    fill.volume.assign(lattice.x.size(), lattice.particle_volume);
    stress.assign(lattice.x.size(), 0);
  }
  Model<Dim> model;
  model.materials = {make_material(find_material_preset("al-6061-t6"), "al")};
  const Material& al = model.materials[0];
  auto& p = model.particles;
  for (std::size_t k = 0; k < fill.x.size(); ++k) {
    const Vec<Dim>& x = fill.x[k];
    bool kept = true;
    for (int d = 0; d < planes; ++d)
      kept = kept && x[d] > 0.0;
    if (!kept) continue;
    const std::size_t i = p.size();
    p.resize(i + 1);
    p.x[i] = x;
    p.stress_point[i] = stress[k];
    const Vec<Dim> s = x / kHalfWidth;
    // Odd in x_d for component d, even in the other coordinates: symmetric about every plane.
    p.v[i] = -kSqueeze * s;
    p.v[i][0] *= 1.0 + 0.5 * s[1] * s[1];
    p.v[i][1] *= 1.0 + 0.5 * std::cos(std::numbers::pi * s[0]);
    p.rho[i] = al.reference_density;
    p.m[i] = al.reference_density * fill.volume[k];
    p.T[i] = 293.0;
    p.id[i] = static_cast<std::int64_t>(k);
  }
  for (int d = 0; d < planes; ++d)
    model.symmetry_planes.push_back({Vec<Dim>::Zero(), Vec<Dim>::Unit(d)});
  model.formulation = kFormulationNames.parse(variant.formulation, "formulation");
  model.formulation_settings.density = variant.density;
  model.formulation_settings.viscosity.type = variant.viscosity;
  model.formulation_settings.viscosity.monaghan = {0.5, 1.0};
  model.formulation_settings.reference_update_strain = variant.reference_update_strain;
  model.end_time = 4.0e-6;
  // A thin skin: many rebuilds, so the mirrored particles are picked again many times and the
  // particles are re-sorted (every 20 rebuilds) during the run.
  model.neighbour_skin_fraction = 0.01 * per_side / 24.0;  // the same skin in metres
  return model;
}

struct Mismatch {
  double position = 0.0;        ///< largest |x - x_whole| / dx
  double velocity = 0.0;        ///< largest |v - v_whole| / V
  double stress = 0.0;          ///< largest |S - S_whole| / largest |S_whole|
  double density = 0.0;         ///< largest |rho - rho_whole| / rho0
  double energy = 0.0;          ///< |E - E_whole / 2^planes| / E_whole
  double plastic_strain = 0.0;  ///< the whole block's largest equivalent plastic strain
  long steps = 0, whole_steps = 0, rebuilds = 0;
  std::size_t ghosts = 0;
  long reference_updates = 0;  ///< total-lagrangian's, in the part (the whole's must be equal)
  long whole_reference_updates = 0;
};

template <int Dim>
Mismatch compare_with_whole(const Variant& variant, int per_side, int planes) {
  Simulation<Dim> whole(squeezed_block<Dim>(variant, per_side, 0));
  Simulation<Dim> part(squeezed_block<Dim>(variant, per_side, planes));
  Mismatch m;
  m.ghosts = part.images().ghost_count();
  const double e0_whole = whole.diagnostics().total_energy();
  m.energy =
      std::abs(part.diagnostics().total_energy() * std::pow(2.0, planes) - e0_whole) / e0_whole;
  while (!whole.finished())
    whole.step();
  while (!part.finished())
    part.step();
  m.steps = part.step_index();
  m.whole_steps = whole.step_index();
  m.rebuilds = part.neighbour_rebuilds();
  if (variant.formulation == "total-lagrangian") {
    const auto reference_updates = [](const Simulation<Dim>& s) {
      return dynamic_cast<const TotalLagrangianSph<Dim>&>(s.formulation()).reference_updates();
    };
    m.reference_updates = reference_updates(part);
    m.whole_reference_updates = reference_updates(whole);
  }
  const auto& w = whole.particles();
  const auto& p = part.particles();
  std::map<std::int64_t, std::size_t> index_of_id;
  double s_max = 0.0;
  for (std::size_t j = 0; j < w.size(); ++j) {
    index_of_id[w.id[j]] = j;
    s_max = std::max(s_max, w.S[j].norm());
    m.plastic_strain = std::max(m.plastic_strain, w.eps_p[j]);
  }
  const double dx = 2.0 * kHalfWidth / per_side, rho0 = w.rho[0] > 0 ? 2700.0 : 1.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::size_t j = index_of_id.at(p.id[i]);
    m.position = std::max(m.position, (p.x[i] - w.x[j]).norm() / dx);
    m.velocity = std::max(m.velocity, (p.v[i] - w.v[j]).norm() / kSqueeze);
    m.stress = std::max(m.stress, (p.S[i] - w.S[j]).norm() / s_max);
    m.density = std::max(m.density, std::abs(p.rho[i] - w.rho[j]) / rho0);
  }
  m.energy = std::max(m.energy, std::abs(part.diagnostics().total_energy() * std::pow(2.0, planes) -
                                         whole.diagnostics().total_energy()) /
                                    e0_whole);
  return m;
}

void expect_exact(const Mismatch& m, const std::string& what) {
  std::printf(
      "%s: %ld steps (whole %ld), %ld rebuilds, %zu mirrored at t = 0, largest eps_p "
      "%.3f, %ld reference updates; "
      "mismatch: x %.2e dx, v %.2e V, S %.2e, rho %.2e, energy %.2e\n",
      what.c_str(), m.steps, m.whole_steps, m.rebuilds, m.ghosts, m.plastic_strain,
      m.reference_updates, m.position, m.velocity, m.stress, m.density, m.energy);
  EXPECT_EQ(m.steps, m.whole_steps) << what;
  EXPECT_EQ(m.reference_updates, m.whole_reference_updates) << what;
  EXPECT_GT(m.rebuilds, 20) << what << ": picked again many times, and re-sorted";
  EXPECT_GT(m.plastic_strain, 0.01) << what << ": the block must flow plastically";
  EXPECT_LT(m.position, 1e-10) << what;
  EXPECT_LT(m.velocity, 1e-9) << what;
  EXPECT_LT(m.stress, 1e-9) << what;
  EXPECT_LT(m.density, 1e-10) << what;
  EXPECT_LT(m.energy, 1e-10) << what;
}

class SymmetryPlanes : public ::testing::TestWithParam<Variant> {};

TEST_P(SymmetryPlanes, AHalfAndAQuarterFollowTheWholeBlockIn2D) {
  const Variant& variant = GetParam();
  for (const int planes : {1, 2}) {
    const Mismatch m = compare_with_whole<2>(variant, 24, planes);
    expect_exact(m, variant.formulation + (planes == 1 ? " 2D half" : " 2D quarter"));
    if (variant.reference_update_strain > 0.0) {
      EXPECT_GE(m.reference_updates, 3) << "the mirrored reference must be taken again";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Formulations, SymmetryPlanes,
    ::testing::Values(Variant{"standard"}, Variant{"standard", DensityMethod::summation},
                      Variant{"cnsph"}, Variant{"moving-referential"},
                      // The bulk viscosity q_j comes from the neighbour's own div v: two supports.
                      Variant{"standard", DensityMethod::continuity,
                              ArtificialViscosityType::von_neumann_richtmyer},
                      Variant{"moving-referential", DensityMethod::continuity,
                              ArtificialViscosityType::von_neumann_richtmyer},
                      // The stress particles' stencils: two supports.
                      Variant{"stress-point", DensityMethod::continuity,
                              ArtificialViscosityType::von_neumann_richtmyer},
                      // Its own mirrored reference bonds (formulations/total_lagrangian.hpp),
                      // taken again at each reference update (the squeeze reaches a strain of
                      // about 0.03: several updates).
                      Variant{"total-lagrangian"},
                      Variant{"total-lagrangian", DensityMethod::continuity,
                              ArtificialViscosityType::monaghan, 0.005}),
    [](const ::testing::TestParamInfo<Variant>& info) {
      std::string name = info.param.formulation +
                         (info.param.density == DensityMethod::summation ? "_summation" : "") +
                         (info.param.viscosity == ArtificialViscosityType::von_neumann_richtmyer
                              ? "_bulk_viscosity"
                              : "") +
                         (info.param.reference_update_strain > 0.0 ? "_reference_updates" : "");
      for (char& c : name)
        if (c == '-') c = '_';
      return name;
    });

TEST(SymmetryPlanes, AnEighthFollowsTheWhole3DBlock) {
  expect_exact(compare_with_whole<3>(Variant{"standard"}, 12, 3), "standard 3D eighth");
  expect_exact(compare_with_whole<3>(Variant{"total-lagrangian"}, 12, 3),
               "total-lagrangian 3D eighth");
}

TEST(SymmetryPlanes, AreRefusedWhereMirroredParticlesCannotServe) {
  // total-lagrangian mirrors its bonds across symmetry planes, but a periodic wrap would move a
  // particle by a whole period, which its deformation gradient would take as a stretch.
  auto model = squeezed_block<2>(Variant{"total-lagrangian"}, 8, 1);
  model.symmetry_planes.clear();
  model.periodic_boundaries.push_back(
      {Vec<2>::Constant(-kHalfWidth), Vec<2>::Unit(1), 2.0 * kHalfWidth});
  EXPECT_THROW(Simulation<2>{model}, std::invalid_argument);
  model.formulation =
      FormulationKind::standard;  // the same periodic block is valid with image particles
  EXPECT_NO_THROW(Simulation<2>{model});
  model = squeezed_block<2>(Variant{"standard"}, 8, 1);
  model.materials[0].pair_damage = PairDamageModel{};
  EXPECT_THROW(Simulation<2>{model}, std::invalid_argument);
}

}  // namespace
}  // namespace shard
