#include "shard/contact/crack_contact.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "shard/contact/contact_interaction.hpp"
#include "shard/core/parallel.hpp"

namespace shard {

namespace {
constexpr double kExponent = 4.0;  // n, the body contact's default
}  // namespace

template <int Dim>
CrackContact<Dim>::CrackContact(const std::vector<Material>& materials, const Particles<Dim>& p,
                                KernelType kernel)
    : kernel_(kernel) {
  resolve(materials, p);
}

template <int Dim>
CrackContact<Dim>::CrackContact(std::vector<Material> materials, KernelType kernel,
                                const PairDamage<Dim>& damage)
    : materials_(std::move(materials)), damage_(&damage), kernel_(kernel) {}

template <int Dim>
void CrackContact<Dim>::start(const Particles<Dim>& p) {
  resolve(materials_, p);
  materials_.clear();
}

template <int Dim>
void CrackContact<Dim>::add_rates(Particles<Dim>& p, const RateInputs& /*inputs*/) {
  if (active()) add_rates(p, damage_->separated_pairs());
}

template <int Dim>
void CrackContact<Dim>::resolve(const std::vector<Material>& materials, const Particles<Dim>& p) {
  closure_of_.assign(materials.size(), -1);
  potentials_.clear();
  const auto means =
      particle_group_means(p, std::span<const std::int32_t>(p.material), materials.size());
  for (std::size_t k = 0; k < materials.size(); ++k) {
    const auto& damage = materials[k].pair_damage;
    if (!damage || damage->closure != CrackClosure::contact || means[k].count == 0) continue;
    const double spacing = means[k].spacing, h = means[k].smoothing_length;
    const double modulus = means[k].modulus;
    if (!(modulus > 0.0))
      throw std::invalid_argument("material '" + materials[k].name +
                                  "': crack closure by contact needs rho c^2 > 0 at t = 0");
    Closure closure;
    closure.smoothing_length = h;
    closure.potential.exponent = kExponent;
    closure.potential.kernel_at_dp = kernel_.value(spacing, h);
    closure.potential.stiffness = contact_stiffness_rule(modulus, kExponent, spacing, h, kernel_);
    closure_of_[k] = static_cast<int>(potentials_.size());
    potentials_.push_back(closure);
  }
}

template <int Dim>
double CrackContact<Dim>::smoothing_length(std::size_t material) const {
  if (material >= closure_of_.size() || closure_of_[material] < 0) return 0.0;
  return potentials_[static_cast<std::size_t>(closure_of_[material])].smoothing_length;
}

template <int Dim>
void CrackContact<Dim>::add_rates(Particles<Dim>& p, const PairList& separated) {
  energy_ = 0.0;
  if (!active() || separated.particle_count() != p.size()) return;
  const std::size_t n = p.size();
  const double support = Kernel<Dim>::support();
  double energy = 0.0;
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : energy) if (parallel_worth_pairs(separated.pair_entries()))
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t first = separated.offsets[i], last = separated.offsets[i + 1];
    if (first == last) continue;
    const double v_i = p.m[i] / p.rho[i];
    Vec<Dim> force = Vec<Dim>::Zero();
    for (std::size_t slot = first; slot < last; ++slot) {
      const std::size_t j = separated.neighbours[slot];
      const int k = closure_of_[static_cast<std::size_t>(std::min(p.material[i], p.material[j]))];
      if (k < 0) continue;
      const Closure& c = potentials_[static_cast<std::size_t>(k)];
      const Vec<Dim> x_ij = p.x[i] - p.x[j];
      const double r = x_ij.norm();
      if (!(r < support * c.smoothing_length) || !(r > 0.0)) continue;
      const double w = kernel_.value(r, c.smoothing_length);
      const double w_dp = c.potential.kernel_at_dp;
      if (!(w > w_dp)) continue;  // at or beyond the spacing: no force
      const double volumes = v_i * p.m[j] / p.rho[j];
      const double K = c.potential.stiffness, exponent = c.potential.exponent;
      // p_c - K n: the body contact's pair pressure less its value at dp.
      const double pressure = c.potential.pair_pressure(w) - K * exponent;
      force -= (volumes * pressure * kernel_.derivative(r, c.smoothing_length) / r) * x_ij;
      // Half of E_ij per entry: both entries of the pair are listed.
      energy += 0.5 * volumes *
                (c.potential.pair_energy_density(w) - K * w_dp - K * exponent * (w - w_dp));
    }
    p.a[i] += force / p.m[i];
  }
  energy_ = energy;
}

template <int Dim>
void CrackContact<Dim>::save_state(StateArchive& archive) const {
  archive.put_value("energy", energy_);
}

template <int Dim>
void CrackContact<Dim>::restore_state(const StateArchive& archive) {
  energy_ = archive.get_value<double>("energy");
}

template class CrackContact<1>;
template class CrackContact<2>;
template class CrackContact<3>;

}  // namespace shard
