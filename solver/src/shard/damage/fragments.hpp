#pragma once
// Fragments: the connected components of the particles through their intact bonds (the issue's
// "connected components of particles through intact bonds"; docs/validation.md, case F3). Two
// particles are connected when they share a bond of one body with D_ij < 1 whose length is still
// inside the kernel support, r_ij < kappa h_ij (a bond stretched past the support no longer carries
// a force, whether or not its damage law broke it), and neither particle has failed (Johnson-Cook
// fracture, materials/johnson_cook_failure.hpp, or Grady-Kipp damage, damage/grady_kipp_model.hpp:
// a failed particle is debris of its own). Each fragment reports its body, particle count, mass,
// centroid, velocity (of the centre of mass) and radius of gyration sqrt(sum m |x - x_c|^2 / M).
// Fragments are numbered by decreasing mass (ties: the smaller lowest particle id first), so
// fragment 0 is the largest. In 2D masses are per unit thickness (kg/m), in 1D per unit area.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "shard/neighbours/bond_list.hpp"
#include "shard/particles/field_info.hpp"
#include "shard/particles/particles.hpp"

namespace shard {

namespace fields {
inline constexpr FieldInfo fragment{"fragment", "frag", "1",
                                    "index of the particle's fragment (0: the heaviest)",
                                    FieldRank::scalar};
}  // namespace fields

template <int Dim>
struct Fragment {
  std::int32_t body = 0;
  std::size_t particle_count = 0;
  double mass = 0.0;  ///< kg (kg/m in 2D, kg/m^2 in 1D)
  Vec<Dim> centroid = Vec<Dim>::Zero();
  Vec<Dim> velocity = Vec<Dim>::Zero();
  double radius_of_gyration = 0.0;  ///< m
};

template <int Dim>
struct FragmentTable {
  std::vector<std::int32_t> fragment_of;  ///< per particle, fields::fragment
  std::vector<Fragment<Dim>> fragments;   ///< by decreasing mass
};

/// The fragments of `particles` through `bonds` (built on these particles, in their order) with
/// damage `bond_damage` per bond entry; kappa is the kernel support in units of h.
template <int Dim>
FragmentTable<Dim> find_fragments(const Particles<Dim>& particles, const BondList<Dim>& bonds,
                                  std::span<const double> bond_damage, double kappa);

extern template FragmentTable<1> find_fragments(const Particles<1>&, const BondList<1>&,
                                                std::span<const double>, double);
extern template FragmentTable<2> find_fragments(const Particles<2>&, const BondList<2>&,
                                                std::span<const double>, double);
extern template FragmentTable<3> find_fragments(const Particles<3>&, const BondList<3>&,
                                                std::span<const double>, double);

}  // namespace shard
