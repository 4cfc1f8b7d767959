#include "shard/contact/body_contact.hpp"

#include <omp.h>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "shard/core/parallel.hpp"

namespace shard {

template <int Dim>
BodyContact<Dim>::BodyContact(std::vector<ContactInteraction> interactions,
                              std::vector<std::string> body_names, KernelType kernel)
    : interactions_(std::move(interactions)),
      interaction_of_(body_names.size() * body_names.size(), -1),
      body_names_(std::move(body_names)),
      body_count_(body_names_.size()),
      kernel_(kernel),
      interaction_forces_(interactions_.size(), Vec<Dim>::Zero()) {
  for (std::size_t k = 0; k < interactions_.size(); ++k) {
    const auto a = static_cast<std::size_t>(interactions_[k].body_a);
    const auto b = static_cast<std::size_t>(interactions_[k].body_b);
    if (a >= body_count_ || b >= body_count_)
      throw std::invalid_argument("BodyContact: a body index is out of range");
    if (interaction_of_[a * body_count_ + b] >= 0)
      throw std::invalid_argument("BodyContact: a body pair is listed twice");
    interaction_of_[a * body_count_ + b] = interaction_of_[b * body_count_ + a] =
        static_cast<int>(k);
  }
}

template <int Dim>
std::vector<double> BodyContact<Dim>::reach_table() const {
  std::vector<double> reach(body_count_ * body_count_, 0.0);
  for (std::size_t cell = 0; cell < reach.size(); ++cell) {
    const int k = interaction_of_[cell];
    if (k >= 0) reach[cell] = Kernel<Dim>::support() * interactions_[k].smoothing_length;
  }
  return reach;
}

template <int Dim>
void BodyContact<Dim>::configure(NeighbourSearch<Dim>& search) const {
  search.set_contact_reach(reach_table(), static_cast<int>(body_count_));
}

template <int Dim>
double BodyContact<Dim>::reach() const {
  const std::vector<double> reach = reach_table();
  return reach.empty() ? 0.0 : *std::max_element(reach.begin(), reach.end());
}

template <int Dim>
void BodyContact<Dim>::write_outputs(PackageOutputs<Dim>& out) const {
  out.field(fields::contact_force, particle_force_);
  out.field(fields::contact_pressure, particle_pressure_);
  out.field(fields::contact_energy, particle_energy_);
  for (std::size_t k = 0; k < interactions_.size(); ++k) {
    const ContactInteraction& c = interactions_[k];
    out.interface_force("contact(" + body_names_[static_cast<std::size_t>(c.body_a)] + "," +
                            body_names_[static_cast<std::size_t>(c.body_b)] + ")",
                        interaction_forces_[k]);
  }
}

template <int Dim>
void BodyContact<Dim>::add_rates(Particles<Dim>& p, const PairList& contact_pairs, double dt,
                                 std::size_t rated) {
  const std::size_t n = std::min(p.size(), rated);
  particle_force_.assign(n, Vec<Dim>::Zero());
  particle_pressure_.assign(n, 0.0);
  particle_energy_.assign(n, 0.0);
  particle_interaction_.assign(n, -1);
  const std::size_t count = interactions_.size();
  const int threads = omp_get_max_threads();
  thread_forces_.assign(static_cast<std::size_t>(threads) * count, Vec<Dim>::Zero());
  if (contact_pairs.particle_count() != p.size()) {
    energy_ = 0.0;
    for (Vec<Dim>& f : interaction_forces_)
      f.setZero();
    return;
  }

  const double support = Kernel<Dim>::support();
  const double face_exponent = static_cast<double>(Dim - 1) / Dim;
  double energy = 0.0;
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : energy) if (parallel_worth_pairs(contact_pairs.pair_entries()))
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t first = contact_pairs.offsets[i], last = contact_pairs.offsets[i + 1];
    // Stress particles carry no momentum of their own (formulations/stress_point.hpp): the
    // contact acts on the velocity particles, and the stress particles follow them.
    if (first == last || p.stress_point[i] != 0) continue;
    Vec<Dim>* sums = thread_forces_.data() + static_cast<std::size_t>(omp_get_thread_num()) * count;
    const double v_i = p.m[i] / p.rho[i];
    const std::size_t row = static_cast<std::size_t>(p.body[i]) * body_count_;
    Vec<Dim> normal_force = Vec<Dim>::Zero(), friction_force = Vec<Dim>::Zero();
    double pair_energy = 0.0, heat = 0.0;
    for (std::size_t slot = first; slot < last; ++slot) {
      const std::size_t j = contact_pairs.neighbours[slot];
      const int k = interaction_of_[row + static_cast<std::size_t>(p.body[j])];
      if (k < 0 || p.stress_point[j] != 0) continue;
      const ContactInteraction& c = interactions_[static_cast<std::size_t>(k)];
      const Vec<Dim> x_ij = p.x[i] - p.x[j];
      const double r = x_ij.norm();
      if (!(r < support * c.smoothing_length) || !(r > 0.0)) continue;
      const double w = kernel_.value(r, c.smoothing_length);
      const double volumes = v_i * p.m[j] / p.rho[j];
      // F_ij = -V_i V_j p_c grad_i W, grad_i W = W'(r) x_ij / r (W' < 0: repulsive).
      const Vec<Dim> f_n = (-volumes * c.potential.pair_pressure(w) *
                            kernel_.derivative(r, c.smoothing_length) / r) *
                           x_ij;
      Vec<Dim> f = f_n;
      if (c.friction.active()) {
        const Vec<Dim> v_ij = p.v[i] - p.v[j];
        const Vec<Dim> e = x_ij / r;
        const Vec<Dim> v_t = v_ij - v_ij.dot(e) * e;
        const double reduced_mass = p.m[i] * p.m[j] / (p.m[i] + p.m[j]);
        const Vec<Dim> f_t = c.friction.force<Dim>(f_n.norm(), v_t, reduced_mass, dt);
        f += f_t;
        friction_force += f_t;
        heat -= 0.5 * f_t.dot(v_t);  // half the pair's dissipated power, >= 0
      }
      normal_force += f_n;
      pair_energy += 0.5 * volumes * c.potential.pair_energy_density(w);
      if (p.body[i] == c.body_a) sums[k] += f;
      particle_interaction_[i] = k;
    }
    const Vec<Dim> total = normal_force + friction_force;
    p.a[i] += total / p.m[i];
    p.de[i] += heat / p.m[i];
    particle_force_[i] = total;
    particle_pressure_[i] = normal_force.norm() / std::pow(v_i, face_exponent);
    particle_energy_[i] = pair_energy;
    energy += pair_energy;
  }
  energy_ = energy;
  for (std::size_t k = 0; k < count; ++k) {
    interaction_forces_[k].setZero();
    for (int t = 0; t < threads; ++t)
      interaction_forces_[k] += thread_forces_[static_cast<std::size_t>(t) * count + k];
  }
}

template <int Dim>
void BodyContact<Dim>::limit_time_step(const Particles<Dim>& p, double cfl,
                                       TimeStepVote& vote) const {
  const std::size_t n = std::min(p.size(), particle_interaction_.size());
  for (std::size_t i = 0; i < n; ++i) {
    const int k = particle_interaction_[i];
    if (k < 0) continue;
    const ContactInteraction& c = interactions_[static_cast<std::size_t>(k)];
    const double dt = cfl * c.smoothing_length / std::sqrt(c.modulus / p.rho[i]);
    if (dt < vote.dt) {
      vote.dt = dt;
      vote.limit = TimeStepLimit::contact;
      vote.particle = i;
      vote.particle_id = p.id[i];
    }
  }
}

template <int Dim>
void BodyContact<Dim>::save_state(StateArchive& archive) const {
  archive.put("particle_force", particle_force_);
  archive.put("particle_pressure", particle_pressure_);
  archive.put("particle_energy", particle_energy_);
  archive.put("interaction_forces", interaction_forces_);
  archive.put("particle_interaction", particle_interaction_);
  archive.put_value("energy", energy_);
}

template <int Dim>
void BodyContact<Dim>::restore_state(const StateArchive& archive) {
  archive.get("particle_force", particle_force_);
  archive.get("particle_pressure", particle_pressure_);
  archive.get("particle_energy", particle_energy_);
  archive.get("interaction_forces", interaction_forces_);
  archive.get("particle_interaction", particle_interaction_);
  energy_ = archive.get_value<double>("energy");
}

template class BodyContact<1>;
template class BodyContact<2>;
template class BodyContact<3>;

}  // namespace shard
