#pragma once
// The time loop of one model: Simulation<Dim>::step() advances the state by one time step.

#include <memory>
#include <span>
#include <vector>

#include "shard/boundaries/image_particles.hpp"
#include "shard/contact/body_contact.hpp"
#include "shard/contact/crack_contact.hpp"
#include "shard/damage/flaw_damage.hpp"
#include "shard/damage/pair_damage.hpp"
#include "shard/formulations/formulation.hpp"
#include "shard/integration/leapfrog.hpp"
#include "shard/neighbours/neighbour_search.hpp"
#include "shard/simulation/diagnostics.hpp"
#include "shard/simulation/model.hpp"
#include "shard/simulation/time_step.hpp"

namespace shard {

template <int Dim>
class Simulation {
 public:
  /// Takes the model, sets h from the particle volumes, evaluates the EOS, builds the pair list
  /// and the first rates. Throws std::invalid_argument for an unknown formulation.
  explicit Simulation(Model<Dim> model);

  /// One step: time-step vote, kick-drift, neighbours, material state, rates, kick.
  void step();
  bool finished() const;

  const Particles<Dim>& particles() const { return model_.particles; }
  const Model<Dim>& model() const { return model_; }
  /// The pair list of the last rate evaluation. With symmetry planes or periodic boundaries its
  /// indices from particles().size() on are image particles, which exist only during the
  /// evaluation.
  const PairList& pairs() const { return neighbours_.pairs(); }
  /// Pairs of particles of bodies in contact (empty without contacts).
  const PairList& contact_pairs() const { return neighbours_.contact_pairs(); }
  /// The contact package: its interactions (with the stiffness each resolved to), the force
  /// between each body pair, the contact energy and per-particle fields as of the last rates.
  const BodyContact<Dim>& contact() const { return contact_; }
  /// The pair-damage package: bonds, their damage and the per-particle damage fields (inactive
  /// when no material has pair damage).
  const PairDamage<Dim>& damage() const { return damage_; }
  /// The Grady-Kipp flaws of the brittle particles (inactive when no material has tensile damage).
  const FlawDamage<Dim>& flaws() const { return flaws_; }
  /// The image particles of the symmetry planes and periodic boundaries (inactive without them).
  const ImageParticles<Dim>& images() const { return images_; }
  /// The formulation the model names (its own state: total-lagrangian's reference updates).
  const Formulation<Dim>& formulation() const { return *formulation_; }
  double time() const { return time_; }
  long step_index() const { return step_; }
  /// The vote that set the last step (or, before the first step, the next one).
  const TimeStepVote& last_vote() const { return vote_; }
  long neighbour_rebuilds() const { return neighbours_.rebuild_count(); }
  /// The force (N) each rigid plane of the model exerted on the bodies over the last step.
  std::span<const Vec<Dim>> plane_forces() const { return plane_forces_; }
  /// The force (N) each rigid surface of the model exerted on the bodies over the last step.
  std::span<const Vec<Dim>> surface_forces() const { return surface_forces_; }
  /// Mass, momentum and energies now (contact and gravitational potential included), with time,
  /// dt and step filled in.
  Diagnostics diagnostics() const;

 private:
  /// The rates at the current state; the image particles are removed even if it throws.
  void evaluate_rates();
  void evaluate_rates_with_images();
  void reorder_for_locality();
  /// Brings the pair list up to date (rebuilt when `rebuild` or the skin is crossed); with
  /// symmetry planes or periodic boundaries, first appends the image particles, picked again
  /// at each rebuild (when the real particles are also wrapped into the periodic cell).
  void refresh_neighbours(bool rebuild);
  /// Formulation::follow_velocities on v (the real particles' velocities, after the kinematic
  /// constraints), with the image particles' entries from their sources.
  void follow_velocities(std::span<Vec<Dim>> v);
  /// The formulation's signal-speed factors of the real particles (time_step.hpp).
  std::span<const double> signal_speed_factors() const;
  /// The depth of the layer of images (m): the kernel supports the formulation's rates read and
  /// the skin's margin.
  double image_layer() const;
  double beta_for_signal_speed() const;
  /// vote_ from the last rates: vote_time_step, then the formulation's and the contact's own
  /// limits.
  void vote_for_time_step(double previous_dt);

  Model<Dim> model_;
  std::unique_ptr<Formulation<Dim>> formulation_;
  NeighbourSearch<Dim> neighbours_;
  BodyContact<Dim> contact_;
  PairDamage<Dim> damage_;
  FlawDamage<Dim> flaws_;
  ImageParticles<Dim> images_;       // symmetry planes and periodic boundaries
  double contact_reach_ = 0.0;       // m, the largest contact reach (0 without contacts)
  CrackContact<Dim> crack_contact_;  // closure = contact of the pair damage
  ProgrammedBurn<Dim> burn_;         // materials/programmed_burn.hpp
  Leapfrog<Dim> integrator_;
  TimeStepVote vote_;
  double time_ = 0.0;
  long step_ = 0;
  long rebuilds_at_last_reorder_ = 0;
  std::vector<Vec<Dim>> follow_buffer_;  // follow_velocities with images: real, then images
  std::vector<Vec<Dim>> plane_forces_;
  std::vector<Vec<Dim>> surface_forces_;
};

extern template class Simulation<1>;
extern template class Simulation<2>;
extern template class Simulation<3>;

}  // namespace shard
