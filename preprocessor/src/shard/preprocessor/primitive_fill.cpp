#include "shard/preprocessor/primitive_fill.hpp"

#include <stdexcept>
#include <string>

#include "shard/preprocessor/compensated_sum.hpp"
#include "shard/preprocessor/fill_resolution.hpp"

namespace shard {

namespace {

/// The candidate points of a Dim-dimensional lattice over box.
template <int Dim>
std::vector<Vec<Dim>> lattice_candidates(LatticeType type, const BoxShape<Dim>& box, double spacing,
                                         const LatticeLayout& layout) {
  if constexpr (Dim == 3) {
    return lattice_points(type, box.min, box.max, spacing, layout);
  } else {
    return lattice_points_2d(type, box.min, box.max, spacing, layout);
  }
}

/// The volume (area in 2D) one lattice point stands for.
template <int Dim>
double lattice_point_measure(LatticeType type, double spacing) {
  return Dim == 3 ? lattice_point_volume(type, spacing) : lattice_point_area(type, spacing);
}

}  // namespace

template <int Dim>
void settle_volumes(PrimitiveFill<Dim>& fill, std::vector<double> shares, std::string_view shape,
                    double spacing) {
  refuse_unresolved_fill(shape, spacing, fill.x.size(), fill.raw_volume, fill.shape_volume,
                         Dim == 3 ? "volume" : "area", "is it in metres?");
  const double correction = fill.shape_volume / compensated_sum(shares);
  for (double& share : shares)
    share *= correction;
  fill.volume = std::move(shares);
}

template <class Shape>
PrimitiveFill<Shape::dimension> fill_primitive_lattice(const Shape& shape, LatticeType type,
                                                       double spacing,
                                                       const LatticeLayout& layout) {
  constexpr int Dim = Shape::dimension;
  if (!(spacing > 0.0)) throw std::invalid_argument(shape.describe() + ": spacing must be > 0");
  PrimitiveFill<Dim> fill;
  for (const Vec<Dim>& x : lattice_candidates<Dim>(type, shape.bounds(), spacing, layout))
    if (shape.contains(x)) fill.x.push_back(x);
  if (fill.x.empty())
    throw std::invalid_argument(shape.describe() + ": no lattice point at spacing " +
                                std::to_string(spacing) +
                                " m falls inside the shape: use a smaller spacing");
  fill.shape_volume = shape.volume();
  const double point = lattice_point_measure<Dim>(type, spacing);
  fill.raw_volume = point * static_cast<double>(fill.x.size());
  // Equal shares: shape_volume / count, the lattice point's volume corrected.
  settle_volumes(fill, std::vector<double>(fill.x.size(), point), shape.describe(), spacing);
  return fill;
}

template void settle_volumes(PrimitiveFill<2>&, std::vector<double>, std::string_view, double);
template void settle_volumes(PrimitiveFill<3>&, std::vector<double>, std::string_view, double);

template PrimitiveFill<2> fill_primitive_lattice(const BoxShape<2>&, LatticeType, double,
                                                 const LatticeLayout&);
template PrimitiveFill<3> fill_primitive_lattice(const BoxShape<3>&, LatticeType, double,
                                                 const LatticeLayout&);
template PrimitiveFill<3> fill_primitive_lattice(const CylinderShape&, LatticeType, double,
                                                 const LatticeLayout&);
template PrimitiveFill<3> fill_primitive_lattice(const SphereShape&, LatticeType, double,
                                                 const LatticeLayout&);
template PrimitiveFill<2> fill_primitive_lattice(const DiscShape&, LatticeType, double,
                                                 const LatticeLayout&);

}  // namespace shard
