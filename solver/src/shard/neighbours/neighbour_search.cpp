#include "shard/neighbours/neighbour_search.hpp"

#include <omp.h>
#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "shard/core/parallel.hpp"

namespace shard {

namespace {

/// Whether (i, j) interact: same continuum and r_ij < kappa h_ij + skin.
template <int Dim>
bool within_reach(const Particles<Dim>& p, std::size_t i, std::size_t j, double kappa,
                  double skin) {
  if (i == j || p.continuum[i] != p.continuum[j]) return false;
  const double reach = kappa * 0.5 * (p.h[i] + p.h[j]) + skin;
  return (p.x[i] - p.x[j]).squaredNorm() < reach * reach;
}

}  // namespace

template <int Dim>
bool NeighbourSearch<Dim>::skin_exceeded(const Particles<Dim>& p) const {
  const std::size_t n = p.size();
  if (n != x_at_build_.size()) return true;
  double max_displacement2 = 0.0, max_growth = 0.0;
#pragma omp parallel for reduction(max                              \
                                   : max_displacement2, max_growth) \
    schedule(static) if (parallel_worth(n))
  for (std::size_t i = 0; i < n; ++i) {
    max_displacement2 = std::max(max_displacement2, (p.x[i] - x_at_build_[i]).squaredNorm());
    max_growth = std::max(max_growth, p.h[i] - h_at_build_[i]);
  }
  return 2.0 * std::sqrt(max_displacement2) + settings_.kappa * max_growth > skin_;
}

template <int Dim>
bool NeighbourSearch<Dim>::needs_rebuild(const Particles<Dim>& particles) const {
  return rebuilds_ == 0 || skin_exceeded(particles);
}

template <int Dim>
bool NeighbourSearch<Dim>::update(const Particles<Dim>& particles) {
  if (!needs_rebuild(particles)) return false;
  rebuild(particles);
  return true;
}

template <int Dim>
void NeighbourSearch<Dim>::set_contact_reach(std::vector<double> reach, int body_count) {
  if (reach.size() != static_cast<std::size_t>(body_count) * static_cast<std::size_t>(body_count))
    throw std::invalid_argument(
        "NeighbourSearch::set_contact_reach: the table is not body_count^2");
  const bool any = std::any_of(reach.begin(), reach.end(), [](double r) { return r > 0.0; });
  contact_reach_ = any ? std::move(reach) : std::vector<double>{};
  contact_body_count_ = any ? body_count : 0;
}

template <int Dim>
void NeighbourSearch<Dim>::rebuild(const Particles<Dim>& p) {
  const std::size_t n = p.size();
  const double kappa = settings_.kappa;
  double h_min = std::numeric_limits<double>::max(), h_max = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    h_min = std::min(h_min, p.h[i]);
    h_max = std::max(h_max, p.h[i]);
  }
  if (n == 0) h_min = h_max = 1.0;
  skin_ = settings_.skin_fraction * kappa * h_min;
  const bool contact = !contact_reach_.empty();
  const double contact_reach_max =
      contact ? *std::max_element(contact_reach_.begin(), contact_reach_.end()) : 0.0;
  cells_.build(p.x, std::max(kappa * h_max, contact_reach_max) + skin_, settings_.cells_per_reach);

  // One pass over the cells: each thread takes one contiguous block of particles (static
  // schedule), appends their neighbours (and contact partners) to its own lists and records the
  // counts; the lists are then copied into place after a prefix sum of the counts.
  const int threads = omp_get_max_threads();
  thread_lists_.resize(threads);
  thread_contacts_.resize(threads);
  thread_first_.assign(threads, n);
  pairs_.offsets.assign(n + 1, 0);
  contact_pairs_.offsets.assign(contact ? n + 1 : 0, 0);
  const std::size_t bodies = static_cast<std::size_t>(contact_body_count_);
#pragma omp parallel if (parallel_worth_pairs(n * kBondsPerParticleEstimate <Dim>))
  {
    // The lists and the first index live on this thread's stack while it fills them: vector
    // headers side by side in thread_lists_ would share a cache line (false sharing).
    const int t = omp_get_thread_num();
    std::vector<std::uint32_t> list = std::move(thread_lists_[t]);
    std::vector<std::uint32_t> contacts = std::move(thread_contacts_[t]);
    list.clear();
    contacts.clear();
    std::size_t first = n;
#pragma omp for schedule(static) nowait
    for (std::size_t i = 0; i < n; ++i) {
      if (first == n) first = i;
      if (i >= row_limit_) continue;  // an empty row (its counts stay 0)
      const std::size_t before = list.size(), contacts_before = contacts.size();
      cells_.for_each_nearby(cells_.cell_of(p.x[i]), [&](std::size_t j) {
        if (within_reach(p, i, j, kappa, skin_)) {
          if (list_pairs_) list.push_back(static_cast<std::uint32_t>(j));
        } else if (contact && p.continuum[i] != p.continuum[j]) {
          const double reach = contact_reach_[static_cast<std::size_t>(p.body[i]) * bodies +
                                              static_cast<std::size_t>(p.body[j])];
          if (reach > 0.0 && (p.x[i] - p.x[j]).squaredNorm() < (reach + skin_) * (reach + skin_))
            contacts.push_back(static_cast<std::uint32_t>(j));
        }
      });
      pairs_.offsets[i + 1] = list.size() - before;
      if (contact) contact_pairs_.offsets[i + 1] = contacts.size() - contacts_before;
    }
    thread_first_[t] = first;
    thread_lists_[t] = std::move(list);
    thread_contacts_[t] = std::move(contacts);
  }
  assemble(pairs_, thread_lists_);
  if (contact) {
    assemble(contact_pairs_, thread_contacts_);
  } else {
    contact_pairs_.neighbours.clear();
  }
  x_at_build_.assign(p.x.begin(), p.x.end());
  h_at_build_.assign(p.h.begin(), p.h.end());
  ++rebuilds_;
}

template <int Dim>
void NeighbourSearch<Dim>::assemble(PairList& list,
                                    const std::vector<std::vector<std::uint32_t>>& thread_lists) {
  const std::size_t n = list.offsets.size() - 1;
  std::partial_sum(list.offsets.begin(), list.offsets.end(), list.offsets.begin());
  list.neighbours.resize(list.offsets[n]);
  const int threads = static_cast<int>(thread_lists.size());
#pragma omp parallel for schedule(static, 1)
  for (int t = 0; t < threads; ++t) {
    if (thread_first_[t] == n) continue;
    std::copy(
        thread_lists[t].begin(), thread_lists[t].end(),
        list.neighbours.begin() + static_cast<std::ptrdiff_t>(list.offsets[thread_first_[t]]));
  }
}

template <int Dim>
std::size_t NeighbourSearch<Dim>::listed_count(std::span<const std::int32_t> continuum,
                                               std::size_t i) const {
  const std::size_t n = x_at_build_.size();
  if (i >= n || i >= row_limit_ || continuum.size() < n) return 0;
  std::size_t count = 0;
  // within_reach at the build's positions and h.
  cells_.for_each_nearby(cells_.cell_of(x_at_build_[i]), [&](std::size_t j) {
    if (j == i || continuum[i] != continuum[j]) return;
    const double reach = settings_.kappa * 0.5 * (h_at_build_[i] + h_at_build_[j]) + skin_;
    if ((x_at_build_[i] - x_at_build_[j]).squaredNorm() < reach * reach) ++count;
  });
  return count;
}

template <int Dim>
PairList brute_force_pairs(const Particles<Dim>& p, double kappa, double skin) {
  const std::size_t n = p.size();
  PairList pairs;
  pairs.offsets.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (within_reach(p, i, j, kappa, skin))
        pairs.neighbours.push_back(static_cast<std::uint32_t>(j));
    }
    pairs.offsets[i + 1] = pairs.neighbours.size();
  }
  return pairs;
}

template <int Dim>
PairList brute_force_contact_pairs(const Particles<Dim>& p, std::span<const double> reach,
                                   int body_count, double skin) {
  const std::size_t n = p.size(), bodies = static_cast<std::size_t>(body_count);
  PairList pairs;
  pairs.offsets.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (p.continuum[i] == p.continuum[j]) continue;
      const double r =
          reach[static_cast<std::size_t>(p.body[i]) * bodies + static_cast<std::size_t>(p.body[j])];
      if (r > 0.0 && (p.x[i] - p.x[j]).norm() < r + skin)
        pairs.neighbours.push_back(static_cast<std::uint32_t>(j));
    }
    pairs.offsets[i + 1] = pairs.neighbours.size();
  }
  return pairs;
}

template <int Dim>
void NeighbourSearch<Dim>::save_state(StateArchive& archive, const std::string& prefix) const {
  cells_.save_state(archive, prefix + "cells/");
  pairs_.save_state(archive, prefix + "pairs/");
  contact_pairs_.save_state(archive, prefix + "contact_pairs/");
  archive.put(prefix + "x_at_build", x_at_build_);
  archive.put(prefix + "h_at_build", h_at_build_);
  archive.put_value(prefix + "skin", skin_);
  archive.put_value(prefix + "rebuilds", rebuilds_);
  archive.put_value(prefix + "row_limit", row_limit_);
}

template <int Dim>
void NeighbourSearch<Dim>::restore_state(const StateArchive& archive, const std::string& prefix) {
  cells_.restore_state(archive, prefix + "cells/");
  pairs_.restore_state(archive, prefix + "pairs/");
  contact_pairs_.restore_state(archive, prefix + "contact_pairs/");
  archive.get(prefix + "x_at_build", x_at_build_);
  archive.get(prefix + "h_at_build", h_at_build_);
  skin_ = archive.get_value<double>(prefix + "skin");
  rebuilds_ = archive.get_value<long>(prefix + "rebuilds");
  row_limit_ = archive.get_value<std::size_t>(prefix + "row_limit");
}

template class NeighbourSearch<1>;
template class NeighbourSearch<2>;
template class NeighbourSearch<3>;
template PairList brute_force_pairs(const Particles<1>&, double, double);
template PairList brute_force_pairs(const Particles<2>&, double, double);
template PairList brute_force_pairs(const Particles<3>&, double, double);
template PairList brute_force_contact_pairs(const Particles<1>&, std::span<const double>, int,
                                            double);
template PairList brute_force_contact_pairs(const Particles<2>&, std::span<const double>, int,
                                            double);
template PairList brute_force_contact_pairs(const Particles<3>&, std::span<const double>, int,
                                            double);

}  // namespace shard
