#include "shard/damage/flaw_damage.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "shard/core/parallel.hpp"
#include "shard/core/permutation.hpp"
#include "shard/core/splitmix64.hpp"
#include "shard/damage/grady_kipp_model.hpp"

namespace shard {

namespace {

/// The largest principal value of the Cauchy stress sigma = -p I + S, Pa (tension positive), over
/// the full 3 x 3 tensor: below three dimensions the out-of-plane normal stresses
/// (materials/deviatoric_stress.hpp: traceless S, zero shear out of the plane) are included.
template <int Dim>
double largest_principal_stress(const Mat<Dim>& S, double p) {
  if constexpr (Dim == 1) {
    return std::max(S(0, 0), -0.5 * S(0, 0)) - p;
  } else if constexpr (Dim == 2) {
    const double mean = 0.5 * (S(0, 0) + S(1, 1));
    const double half_difference = 0.5 * (S(0, 0) - S(1, 1));
    const double radius = std::hypot(half_difference, 0.5 * (S(0, 1) + S(1, 0)));
    return std::max(mean + radius, -(S(0, 0) + S(1, 1))) - p;
  } else {
    const Mat<3> symmetric = 0.5 * (S + S.transpose());
    Eigen::SelfAdjointEigenSolver<Mat<3>> solver;
    solver.computeDirect(symmetric, Eigen::EigenvaluesOnly);
    return solver.eigenvalues().maxCoeff() - p;
  }
}

}  // namespace

template <int Dim>
FlawDamage<Dim>::FlawDamage(const std::vector<Material>& materials, const Particles<Dim>& p,
                            double support_radius)
    : materials_(materials), support_radius_(support_radius) {
  const std::size_t n = p.size();
  row_.assign(n, -1);
  // The brittle particles of each (material, body), in the order of their ids.
  std::map<std::pair<int, int>, std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < n; ++i) {
    const Material& material = materials.at(static_cast<std::size_t>(p.material[i]));
    if (!material.tensile_damage) continue;
    groups[{p.material[i], p.body[i]}].push_back(i);
  }
  for (const Material& material : materials) {
    if (!material.tensile_damage) continue;
    material.tensile_damage->validate();
    if (!material.strength)
      throw std::invalid_argument("material '" + material.name +
                                  "': Grady-Kipp damage needs a strength model (E from K and G)");
  }
  active_ = !groups.empty();
  std::vector<std::vector<double>> flaws_of(n);
  for (auto& [key, members] : groups) {
    const GradyKippParameters& model =
        *materials[static_cast<std::size_t>(key.first)].tensile_damage;
    std::sort(members.begin(), members.end(),
              [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
    std::vector<double> cumulative_volume(members.size());
    double V = 0.0;
    for (std::size_t k = 0; k < members.size(); ++k) {
      const std::size_t i = members[k];
      if (!(p.m[i] > 0.0) || !(p.rho[i] > 0.0))
        throw std::invalid_argument("Grady-Kipp damage: particle id " + std::to_string(p.id[i]) +
                                    " has no volume (m or rho not > 0)");
      V += p.m[i] / p.rho[i];
      cumulative_volume[k] = V;
    }
    // Flaws j = 1, 2, ... each to a particle drawn by volume, until every particle has one.
    SplitMix64 random(model.seed * 0xD1B54A32D192ED03ULL ^
                      (static_cast<std::uint64_t>(key.second) + 1) * 0x632BE59BD9B4E019ULL);
    std::size_t uncovered = members.size();
    for (std::size_t j = 1; uncovered > 0; ++j) {
      const double target = random.uniform() * V;
      const auto found =
          std::upper_bound(cumulative_volume.begin(), cumulative_volume.end(), target);
      const std::size_t k =
          std::min(static_cast<std::size_t>(found - cumulative_volume.begin()), members.size() - 1);
      std::vector<double>& flaws = flaws_of[members[k]];
      if (flaws.empty()) --uncovered;
      flaws.push_back(flaw_threshold(model, static_cast<double>(j), V));
    }
  }
  offsets_.assign(1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (flaws_of[i].empty()) continue;
    row_[i] = static_cast<std::int32_t>(offsets_.size() - 1);
    thresholds_.insert(thresholds_.end(), flaws_of[i].begin(), flaws_of[i].end());
    offsets_.push_back(thresholds_.size());
  }
}

template <int Dim>
void FlawDamage<Dim>::end_step(Particles<Dim>& p, double /*t*/, double dt) {
  advance(materials_, p, dt);
}

template <int Dim>
void FlawDamage<Dim>::advance(const std::vector<Material>& materials, Particles<Dim>& p,
                              double dt) const {
  if (!active_) return;
  const std::size_t n = p.size();
#pragma omp parallel for schedule(static) if (parallel_worth(n))
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t row = row_[i];
    if (row < 0 || p.D_t[i] >= 1.0) continue;
    const Material& material = materials[static_cast<std::size_t>(p.material[i])];
    const GradyKippParameters& model = *material.tensile_damage;
    const double D = p.D_t[i];
    const double intact = 1.0 - D;
    // The stress on the intact part, and the strain it gives with the intact moduli.
    const double p_intact = p.p[i] >= 0.0 ? p.p[i] : p.p[i] / intact;
    const double sigma_t = largest_principal_stress<Dim>(p.S[i] / intact, p_intact);
    const double G = material.strength->shear_modulus(strength_state(material, p, i));
    const double c_l = p.c[i];  // the longitudinal speed update_thermodynamic_state set
    const double K = p.rho[i] * c_l * c_l - 4.0 * G / 3.0;
    const double strain = sigma_t / youngs_modulus(K, G);
    const std::size_t begin = offsets_[static_cast<std::size_t>(row)];
    const int n_total = static_cast<int>(offsets_[static_cast<std::size_t>(row) + 1] - begin);
    int n_active = p.flaws_active[i];
    while (n_active < n_total && thresholds_[begin + static_cast<std::size_t>(n_active)] <= strain)
      ++n_active;
    p.flaws_active[i] = n_active;
    const double grown = grown_damage<Dim>(D, n_active, n_total, model.crack_speed_factor * c_l,
                                           support_radius_ * p.h[i], dt);
    if (grown == D) continue;
    if (grown >= kFailedDamage) {
      p.D_t[i] = 1.0;
      p.S[i].setZero();
      p.p[i] = std::max(p.p[i], 0.0);
      p.sigma_eq[i] = 0.0;
      continue;
    }
    const double scale = (1.0 - grown) / intact;
    p.D_t[i] = grown;
    p.S[i] *= scale;
    if (p.p[i] < 0.0) p.p[i] *= scale;
    p.sigma_eq[i] *= scale;
  }
}

template <int Dim>
std::span<const double> FlawDamage<Dim>::thresholds(std::size_t i) const {
  if (i >= row_.size() || row_[i] < 0) return {};
  const auto row = static_cast<std::size_t>(row_[i]);
  return std::span<const double>(thresholds_)
      .subspan(offsets_[row], offsets_[row + 1] - offsets_[row]);
}

template <int Dim>
void FlawDamage<Dim>::on_reorder(std::span<const std::size_t> new_to_old) {
  if (row_.empty()) return;
  if (new_to_old.size() != row_.size())
    throw std::invalid_argument("FlawDamage::on_reorder: reorder of a different particle count");
  permute_per_particle(row_, row_scratch_, new_to_old);
}

template <int Dim>
void FlawDamage<Dim>::save_state(StateArchive& archive) const {
  archive.put_value("active", active_);
  archive.put("offsets", offsets_);
  archive.put("thresholds", thresholds_);
  archive.put("row", row_);
}

template <int Dim>
void FlawDamage<Dim>::restore_state(const StateArchive& archive) {
  active_ = archive.get_value<bool>("active");
  archive.get("offsets", offsets_);
  archive.get("thresholds", thresholds_);
  archive.get("row", row_);
}

template class FlawDamage<1>;
template class FlawDamage<2>;
template class FlawDamage<3>;

}  // namespace shard
