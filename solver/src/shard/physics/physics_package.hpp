#pragma once
// A physics package: a part of the model with state of its own (contact, crack contact, pair
// damage, flaw damage, programmed burn; the FE part later) that takes part in the step through
// one lifecycle (docs/architecture.md, "Adding a physics package"). The Simulation keeps its
// packages in a list, in the order their stages run (simulation/physics_packages.hpp), and calls
// each stage on every package in that order:
//
//   start            once, after the first pair list and reorder (bonds, potentials from p, c)
//   configure        once, before the first pair list: what the neighbour search must also list
//   advance_bodies   after the particles' drift: the package's own bodies (FE parts) take their
//                    step up to its last half kick, to the step's new time
//   set_time         after the drift, at the step's new time, before the EOS (burn fraction)
//   interaction_pairs  before the formulation's rates: the pairs it sees, and their weights
//   add_rates        after the formulation's rates: forces and heating of the package's own pairs
//   limit_time_step  after the Courant vote: a stability limit of its own, under its own name
//   end_step         after the step's kick and EOS, from the state at its end (damage growth)
//   on_reorder       after the particles were permuted for locality
//   potential_energy, write_outputs, counters: what the diagnostics, the result writer and the
//                    run's summary report of it
//
// Each stage has a default that does nothing, so a package overrides only the stages it acts in.
// The pair lists the stages take are the neighbour search's (and a package may keep lists of its
// own: the crack contact's separated pairs, an FE part's elements and surface segments); nothing
// here assumes that the package's own entities are particles.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <typeinfo>
#include <vector>

#include "shard/core/run_counter.hpp"
#include "shard/core/state_archive.hpp"
#include "shard/core/time_step_vote.hpp"
#include "shard/neighbours/bond_list.hpp"
#include "shard/neighbours/neighbour_search.hpp"
#include "shard/neighbours/pair_list.hpp"
#include "shard/particles/field_info.hpp"
#include "shard/particles/particles.hpp"

namespace shard {

/// The weights a package gives the pairs it keeps (Formulation::set_pair_weights and
/// set_bond_weights): empty spans weigh every pair 1.
struct PairWeights {
  std::span<const double> pairs;  ///< per entry of the returned pair list
  std::span<const double> bonds;  ///< per entry of the package's bond list
  long revision = 0;              ///< changes whenever the bond weights do
  /// Per particle, the crack-band damage d by which the formulation softens the particle's
  /// stress (Formulation::set_particle_damage); empty: none.
  std::span<const double> particles;
};

/// What the add_rates stage gives a package.
struct RateInputs {
  /// The pairs of particles of different bodies within the contact reach (empty without
  /// contacts; NeighbourSearch::contact_pairs).
  const PairList& contact_pairs;
  /// The step being taken, s (the last vote's; 0 before the first step).
  double dt = 0.0;
  /// The first `rated` particles are the real ones; with symmetry planes or periodic boundaries
  /// the image particles after them are partners only.
  std::size_t rated = 0;
};

/// The mass, momentum and energies of a package's own bodies that are not particles (an FE
/// part's nodes and elements), which the diagnostics and the energy guard add to the particles'
/// sums (simulation/diagnostics.hpp); zero for a package without such bodies.
struct PackageTotals {
  double mass = 0.0;                        ///< kg
  std::array<double, 3> momentum{0, 0, 0};  ///< kg m/s
  double momentum_scale = 0.0;              ///< kg m/s, sum m |v|
  double kinetic_energy = 0.0;              ///< J
  double internal_energy = 0.0;             ///< J
  /// J, the work the package's own constraints did on its bodies since the start (an FE part's
  /// prescribed components and walls: boundaries/constraint_work.hpp)
  double boundary_work = 0.0;
  /// kg m/s, the impulse the package's own constraints gave its bodies since the start
  /// (Diagnostics::external_impulse)
  std::array<double, 3> boundary_impulse{0, 0, 0};
};

/// One field of a mesh part at an output step: its declaration and its values per node or per
/// element (one of the three pointers set).
struct MeshPartField {
  FieldInfo info;
  const std::vector<double>* scalars = nullptr;
  const std::vector<Vec<3>>* vectors = nullptr;
  const std::vector<Mat<3>>* tensors = nullptr;
};

/// An FE part of 8-node hexahedra as a package hands it to the result writer (3D only): its mesh
/// (reference node positions and connectivity, the same at every step), its nodal fields and its
/// element fields (docs/results.md, "FE parts").
struct HexPartOutput {
  std::string name;
  const std::vector<Vec<3>>* reference_positions = nullptr;  ///< m, per node
  const std::vector<std::array<std::int32_t, 8>>* hexahedra =
      nullptr;                                ///< node order of fe/hex_mesh.hpp
  std::vector<MeshPartField> node_fields;     ///< the first is the current position
  std::vector<MeshPartField> element_fields;  ///< per hexahedron
};

/// Where a package's outputs go at an output step (io/result_writer.hpp). A field whose length
/// is not the particle count (no rates evaluated yet) is not written.
template <int Dim>
class PackageOutputs {
 public:
  virtual ~PackageOutputs() = default;
  /// A per-particle field, declared with its name, symbol, unit and rank.
  virtual void field(const FieldInfo& info, const std::vector<double>& values) = 0;
  virtual void field(const FieldInfo& info, const std::vector<std::int32_t>& values) = 0;
  virtual void field(const FieldInfo& info, const std::vector<Vec<Dim>>& values) = 0;
  /// Bonds with their damage D per entry: the writer finds and writes the fragments (connected
  /// components through intact bonds) and the broken bonds.
  virtual void bonds(const BondList<Dim>& bonds, std::span<const double> bond_damage) = 0;
  /// The force (N; N/m in 2D, N/m^2 in 1D) on an interface, a column "name.x", ... of the
  /// interface-force table; an interface keeps its name and its place over the run.
  virtual void interface_force(const std::string& name, const Vec<Dim>& force) = 0;
  /// An FE part's mesh and fields (3D); outputs that keep no FE parts ignore it.
  virtual void hex_part(const HexPartOutput& /*part*/) {}
};

template <int Dim>
class PhysicsPackage {
 public:
  virtual ~PhysicsPackage() = default;

  /// Sets what the neighbour search must list for the package (contact pairs and their reach)
  /// before its first rebuild.
  virtual void configure(NeighbourSearch<Dim>& /*search*/) const {}
  /// The largest distance (m) beyond a kernel support over which the package's rates read
  /// other particles (the contact reach); image particles are picked that deep. 0: none.
  virtual double reach() const { return 0.0; }
  /// Called once, after the first pair list and the first reorder, before the first rates.
  virtual void start(const Particles<Dim>& /*particles*/) {}

  /// After the particles' drift of the step of dt (s) that ends at time t (s): the package's own
  /// bodies that are not particles move to t, so that add_rates sees them and the particles at
  /// one time (an FE part's first half kick, drift and internal forces; its last half kick is in
  /// end_step).
  virtual void advance_bodies(double /*t*/, double /*dt*/) {}
  /// The state that follows from the time alone, at the step's new time t (s): after the drift,
  /// before the equation of state.
  virtual void set_time(Particles<Dim>& /*particles*/, double /*t*/) {}
  /// The pairs the formulation's rates take from `pairs` (all of them by default); a package that
  /// removes or weights pairs returns its own list (valid until its next call) and sets
  /// `weights`.
  /// Whether interaction_pairs reads `pairs` (the default passes them on unread): a package that
  /// overrides it says so, or the Simulation may hand it an empty list where the formulation does
  /// not read the pairs (Formulation::reads_pairs).
  virtual bool reads_pairs() const { return false; }
  virtual const PairList& interaction_pairs(const PairList& pairs,
                                            const Particles<Dim>& /*particles*/,
                                            PairWeights& /*weights*/) {
    return pairs;
  }
  /// Adds the package's own forces to p.a and its heating to p.de, after the formulation's rates.
  virtual void add_rates(Particles<Dim>& /*particles*/, const RateInputs& /*inputs*/) {}
  /// Lowers vote.dt where the package has a stability limit of its own, as of its last
  /// add_rates, naming its limit and the particle; cfl is the model's Courant number.
  virtual void limit_time_step(const Particles<Dim>& /*particles*/, double /*cfl*/,
                               TimeStepVote& /*vote*/) const {}
  /// After the step of dt that ended at time t (s), from the state at its end.
  virtual void end_step(Particles<Dim>& /*particles*/, double /*t*/, double /*dt*/) {}
  /// Follows a reorder of the particles: new particle k is old particle new_to_old[k].
  virtual void on_reorder(std::span<const std::size_t> /*new_to_old*/) {}

  /// The potential energy the package stores (J; J/m in 2D, J/m^2 in 1D), as of its last rates.
  virtual double potential_energy() const { return 0.0; }
  /// The mass, momentum and energies of the package's bodies that are not particles (FE parts).
  virtual PackageTotals totals() const { return {}; }
  /// Hands the package's outputs to `out`, in a fixed order.
  virtual void write_outputs(PackageOutputs<Dim>& /*out*/) const {}
  /// The counts the package keeps over a run that the run's summary reports.
  virtual std::vector<RunCounter> counters() const { return {}; }

  /// Puts the package's state that decides later results (bonds and their damage, flaws, the
  /// forces and energies of its last rates) into `archive`, for a checkpoint
  /// (simulation/simulation_state.cpp). There is no default: a package that does not say what
  /// its state is makes a checkpoint fail, rather than a restart restore half of it.
  virtual void save_state(StateArchive& /*archive*/) const {
    throw StateArchiveError(std::string("physics package ") + typeid(*this).name() +
                            " cannot save its state: no checkpoint or restart with it");
  }
  /// Takes back what save_state put, into a package made from the same model (whose start()
  /// has run); throws StateArchiveError when the archive lacks it.
  virtual void restore_state(const StateArchive& /*archive*/) {
    throw StateArchiveError(std::string("physics package ") + typeid(*this).name() +
                            " cannot restore its state: no restart with it");
  }
};

}  // namespace shard
