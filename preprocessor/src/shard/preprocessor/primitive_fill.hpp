#pragma once
// Particles that fill a primitive shape (primitive_shape.hpp) on the cubic or hcp lattice of
// lattice_points.hpp, with volumes scaled to the shape's exact volume, as geometry files are
// filled (shape_fill.hpp) but with an exact inside test instead of a surface mesh. The polar fill
// of round shapes is in polar_fill.hpp.

#include <optional>
#include <string_view>
#include <vector>

#include "shard/preprocessor/lattice_points.hpp"
#include "shard/preprocessor/primitive_shape.hpp"
#include "shard/preprocessor/relaxation_report.hpp"

namespace shard {

/// A filled primitive: particle centres and the volume each represents.
template <int Dim>
struct PrimitiveFill {
  std::vector<Vec<Dim>> x;     ///< m
  std::vector<double> volume;  ///< m^Dim (area per unit thickness in 2D); adds up to shape_volume
  double shape_volume = 0.0;   ///< m^Dim, the shape's exact volume
  /// m^Dim, the particle count times the volume one particle stands for at the requested spacing
  /// (the lattice point's volume; spacing^Dim for a polar fill), before any correction. Its error
  /// against shape_volume measures how well the spacing resolves the shape.
  double raw_volume = 0.0;
  /// The relaxed fill's report (relaxed_fill.hpp); empty for the other fills.
  std::optional<RelaxationReport> relaxation;
};

/// The lattice points of type (at nearest-neighbour distance spacing) that the shape contains,
/// laid over its bounding box as lattice_points does with `layout`: round(L / pitch) points per
/// direction (even where the layout asks), centred, so that the cubic lattice covers a shape that
/// is symmetric about its centre symmetrically. Each particle gets shape volume / particle count,
/// so that the volumes add up to
/// the exact volume. Throws std::invalid_argument for spacing <= 0, when no point falls inside,
/// or when the raw volume is more than 50 % off (fill_resolution.hpp).
/// Defined for BoxShape<2>, BoxShape<3>, CylinderShape, SphereShape and DiscShape.
template <class Shape>
PrimitiveFill<Shape::dimension> fill_primitive_lattice(const Shape& shape, LatticeType type,
                                                       double spacing,
                                                       const LatticeLayout& layout = {});

/// Completes a fill whose particles fill.x have their shares of the shape's volume in shares
/// (m^Dim each): refuses it, as fill_primitive_lattice does, when fill.raw_volume is more than
/// 50 % off fill.shape_volume, then sets fill.volume to the shares scaled by shape_volume / their
/// sum, so that they add up to the exact volume. shape names the shape for the message.
template <int Dim>
void settle_volumes(PrimitiveFill<Dim>& fill, std::vector<double> shares, std::string_view shape,
                    double spacing);

}  // namespace shard
