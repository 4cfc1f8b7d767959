#pragma once
// Keeps the SPH pair list of a particle set up to date with a Verlet skin.
//
// A pair (i, j) is listed when r_ij < kappa h_ij + skin, h_ij = (h_i + h_j) / 2, and i, j belong to
// the same continuum. The list stays valid, i.e. holds every pair with r_ij < kappa h_ij, while
//   2 max_i |x_i - x_i^build| + kappa max_i (h_i - h_i^build) <= skin,
// since r_ij can shrink by at most the two displacements and kappa h_ij grow by at most kappa
// times the largest growth of h. It is rebuilt when that bound is crossed.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "shard/neighbours/cell_list.hpp"
#include "shard/neighbours/pair_list.hpp"
#include "shard/particles/particles.hpp"

namespace shard {

struct NeighbourSearchSettings {
  double kappa = 2.0;          ///< kernel support in units of h
  double skin_fraction = 0.1;  ///< skin = skin_fraction * kappa * min h at build time
  int cells_per_reach = 2;     ///< cell edge = reach / cells_per_reach (see CellList)
};

template <int Dim>
class NeighbourSearch {
 public:
  explicit NeighbourSearch(NeighbourSearchSettings settings = {}) : settings_(settings) {}

  /// Sets which body pairs are in contact: reach[a * body_count + b] (m, symmetric) is the
  /// distance below which particles of bodies a and b of different continua are contact pairs; 0
  /// for no contact. Takes effect at the next build.
  void set_contact_reach(std::vector<double> reach, int body_count);

  /// Lists neighbours for the first `rows` particles only from the next build on (the others get
  /// empty rows, though they are still neighbours of the first): the mirrored particles of
  /// symmetry planes, when the formulation reads only their state. Default: every particle.
  void set_row_limit(std::size_t rows) { row_limit_ = rows; }
  /// Whether the pairs within reach are listed in pairs() (the default). Without, every row of
  /// pairs() is empty from the next build on, and nothing is kept for them: the cells, the
  /// contact pairs, the skin test and the rebuild count are those of a listing search (total-
  /// Lagrangian SPH, whose bonds are its own, where no package reads the pairs).
  void set_list_pairs(bool list) { list_pairs_ = list; }
  bool lists_pairs() const { return list_pairs_; }
  /// The entries of particle i's row as a listing search has them at the last build (i's
  /// neighbours within reach at the positions and h of that build): counted again from the cells,
  /// for a search that does not list them. `continuum` is the particles' (unchanged since).
  std::size_t listed_count(std::span<const std::int32_t> continuum, std::size_t i) const;

  /// Rebuilds the pair list if the skin bound is crossed (or nothing was built yet).
  /// Returns true when it rebuilt.
  bool update(const Particles<Dim>& particles);
  /// Whether update() would rebuild: the skin bound is crossed, the particle count changed or
  /// nothing was built yet.
  bool needs_rebuild(const Particles<Dim>& particles) const;
  /// Rebuilds unconditionally.
  void rebuild(const Particles<Dim>& particles);

  const PairList& pairs() const { return pairs_; }
  /// Pairs of particles of different continua in contact (empty when no body pair is).
  const PairList& contact_pairs() const { return contact_pairs_; }
  const CellList<Dim>& cells() const { return cells_; }
  double skin() const { return skin_; }
  long rebuild_count() const { return rebuilds_; }
  /// Puts what decides later results under `prefix`: the pair and contact lists in their order,
  /// the cells, the positions and h at the last build (the skin test), the skin, the rebuild
  /// count (which triggers re-sorting) and the row limit; and takes them back.
  void save_state(StateArchive& archive, const std::string& prefix) const;
  void restore_state(const StateArchive& archive, const std::string& prefix);

 private:
  bool skin_exceeded(const Particles<Dim>& particles) const;
  /// Prefix-sums list.offsets (counts) and copies the per-thread lists into list.neighbours.
  void assemble(PairList& list, const std::vector<std::vector<std::uint32_t>>& thread_lists);

  NeighbourSearchSettings settings_;
  CellList<Dim> cells_;
  PairList pairs_;
  PairList contact_pairs_;
  std::vector<double> contact_reach_;  ///< body_count^2, m; empty: no contact
  int contact_body_count_ = 0;
  std::vector<std::vector<std::uint32_t>> thread_lists_;     ///< per-thread neighbours, reused
  std::vector<std::vector<std::uint32_t>> thread_contacts_;  ///< per-thread contact pairs, reused
  std::vector<std::size_t> thread_first_;                    ///< first particle of each thread
  std::vector<Vec<Dim>> x_at_build_;
  std::vector<double> h_at_build_;
  double skin_ = 0.0;
  long rebuilds_ = 0;
  std::size_t row_limit_ = static_cast<std::size_t>(-1);
  bool list_pairs_ = true;
};

/// Every pair with r_ij < kappa h_ij + skin within one continuum, by testing all pairs: the
/// reference the cell-list search is tested against (docs/validation.md, case A5). O(n^2).
template <int Dim>
PairList brute_force_pairs(const Particles<Dim>& particles, double kappa, double skin);

/// Every contact pair (different continua, r_ij < reach[body_i * body_count + body_j] + skin) by
/// testing all pairs: the reference for the contact list of NeighbourSearch. O(n^2).
template <int Dim>
PairList brute_force_contact_pairs(const Particles<Dim>& particles, std::span<const double> reach,
                                   int body_count, double skin);

extern template class NeighbourSearch<1>;
extern template class NeighbourSearch<2>;
extern template class NeighbourSearch<3>;

}  // namespace shard
