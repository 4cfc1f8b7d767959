#include "shard/damage/fragments.hpp"

#include "shard/materials/material.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace shard {

namespace {
/// Disjoint sets with path halving and union by size.
class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n), size_(n, 1) {
    std::iota(parent_.begin(), parent_.end(), std::size_t{0});
  }
  std::size_t find(std::size_t a) {
    while (parent_[a] != a) {
      parent_[a] = parent_[parent_[a]];
      a = parent_[a];
    }
    return a;
  }
  void unite(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (size_[a] < size_[b]) std::swap(a, b);
    parent_[b] = a;
    size_[a] += size_[b];
  }

 private:
  std::vector<std::size_t> parent_, size_;
};
}  // namespace

template <int Dim>
FragmentTable<Dim> find_fragments(const Particles<Dim>& p, const BondList<Dim>& bonds,
                                  std::span<const double> bond_damage, double kappa) {
  const std::size_t n = p.size();
  if (bonds.particle_count() != n || bond_damage.size() != bonds.bond_entries())
    throw std::invalid_argument("find_fragments: the bonds are not those of these particles");
  DisjointSets sets(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = bonds.offsets[i]; k < bonds.offsets[i + 1]; ++k) {
      const std::size_t j = bonds.neighbours[k];
      if (j < i || bond_damage[k] >= 1.0 || p.body[i] != p.body[j]) continue;
      if (has_failed(p, i) || has_failed(p, j)) continue;  // a failed particle holds nothing
      const double reach = kappa * 0.5 * (p.h[i] + p.h[j]);
      if ((p.x[i] - p.x[j]).squaredNorm() < reach * reach) sets.unite(i, j);
    }
  }
  // Components in the order of their first particle, then sums over them.
  FragmentTable<Dim> table;
  table.fragment_of.assign(n, -1);
  std::vector<std::int32_t> component_of_root(n, -1);
  std::vector<std::int64_t> lowest_id;
  std::vector<Fragment<Dim>> found;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t root = sets.find(i);
    if (component_of_root[root] < 0) {
      component_of_root[root] = static_cast<std::int32_t>(found.size());
      found.emplace_back();
      found.back().body = p.body[i];
      lowest_id.push_back(p.id[i]);
    }
    const std::int32_t c = component_of_root[root];
    table.fragment_of[i] = c;
    Fragment<Dim>& f = found[static_cast<std::size_t>(c)];
    f.particle_count += 1;
    f.mass += p.m[i];
    f.centroid += p.m[i] * p.x[i];
    f.velocity += p.m[i] * p.v[i];
    lowest_id[static_cast<std::size_t>(c)] =
        std::min(lowest_id[static_cast<std::size_t>(c)], p.id[i]);
  }
  for (Fragment<Dim>& f : found) {
    f.centroid /= f.mass;
    f.velocity /= f.mass;
  }
  for (std::size_t i = 0; i < n; ++i) {
    Fragment<Dim>& f = found[static_cast<std::size_t>(table.fragment_of[i])];
    f.radius_of_gyration += p.m[i] * (p.x[i] - f.centroid).squaredNorm();
  }
  for (Fragment<Dim>& f : found)
    f.radius_of_gyration = std::sqrt(f.radius_of_gyration / f.mass);

  // Renumber by decreasing mass.
  std::vector<std::size_t> order(found.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (found[a].mass != found[b].mass) return found[a].mass > found[b].mass;
    return lowest_id[a] < lowest_id[b];
  });
  std::vector<std::int32_t> rank(found.size());
  table.fragments.resize(found.size());
  for (std::size_t r = 0; r < order.size(); ++r) {
    rank[order[r]] = static_cast<std::int32_t>(r);
    table.fragments[r] = found[order[r]];
  }
  for (std::int32_t& c : table.fragment_of)
    c = rank[static_cast<std::size_t>(c)];
  return table;
}

template FragmentTable<1> find_fragments(const Particles<1>&, const BondList<1>&,
                                         std::span<const double>, double);
template FragmentTable<2> find_fragments(const Particles<2>&, const BondList<2>&,
                                         std::span<const double>, double);
template FragmentTable<3> find_fragments(const Particles<3>&, const BondList<3>&,
                                         std::span<const double>, double);

}  // namespace shard
