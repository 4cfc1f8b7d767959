#pragma once
// The points of a 3D lattice that fall in a box, as candidates for a fill (shape_fill.hpp keeps
// those inside a shape).

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>
#include <vector>

#include "shard/core/tensor_types.hpp"

namespace shard {

enum class LatticeType {
  cubic,  ///< simple cubic: spacing s between neighbours, s^3 per point
  hcp,    ///< hexagonal close-packed (ABAB layers): s between nearest neighbours, 12 of them,
          ///< s^3 / sqrt(2) per point (Kittel, Introduction to Solid State Physics, ch. 1)
};

/// The most lattice points one fill lays over a bounding box (24 bytes each): a guard against a
/// spacing given in the wrong unit, which would otherwise exhaust the memory.
inline constexpr double kMaxLatticePoints = 2e9;

/// The volume one lattice point represents at nearest-neighbour spacing s.
double lattice_point_volume(LatticeType type, double spacing);

/// How lattice_points lays the cubic lattice over its box (the hcp lattice ignores it).
struct LatticeLayout {
  /// Stretch the pitch along each direction to L / n (n points, L the box's length), so that the
  /// outer layers lie half a pitch inside the box's faces whatever the spacing: a cylinder's end
  /// layers, and the outermost points on a round shape's axes, stand half a pitch inside its
  /// surface, as a box's whole cells do (issue 29: a lattice bar whose length the spacing does not
  /// divide started its first layer 0.127 mm above the wall at 0.381 mm, not 0.19 mm).
  bool fit_pitch = false;
  /// Directions whose point count is made even (lattice_point_count), so that the box's
  /// mid-plane normal to them lies between two layers: a symmetry plane through the centre of a
  /// symmetric shape, whose image of a particle on the plane would coincide with it.
  std::array<bool, 3> even_count{false, false, false};
};

/// The number of lattice points along a length at a pitch: round(length / pitch), at least 1;
/// with `even`, the nearest even number, at least 2.
inline long lattice_point_count(double length, double pitch, bool even) {
  return even ? std::max(2L, 2L * std::lround(length / (2.0 * pitch)))
              : std::max(1L, std::lround(length / pitch));
}

/// Lattice points in [min, max]: lattice_point_count of them along each direction, centred, so
/// that a box filled on the cubic lattice has its particles half a spacing in from its faces when
/// the spacing divides its sides (for any spacing with layout.fit_pitch), and any shape gets
/// equal margins at both ends of its bounding box (the hcp rows and layers are shifted as the
/// packing needs). Throws std::invalid_argument unless spacing > 0 and max >= min, and when there
/// would be more than kMaxLatticePoints.
std::vector<Vec<3>> lattice_points(LatticeType type, const Vec<3>& min, const Vec<3>& max,
                                   double spacing, const LatticeLayout& layout = {});

/// The area one point of a 2D lattice represents at nearest-neighbour spacing s: s^2 for the
/// square lattice (LatticeType::cubic), s^2 sqrt(3) / 2 for the hexagonal one (LatticeType::hcp,
/// the close packing of the plane: 6 neighbours at s).
double lattice_point_area(LatticeType type, double spacing);

/// Points of the square or hexagonal lattice in [min, max] of the plane, laid out as
/// lattice_points lays out one layer. Throws as lattice_points does.
std::vector<Vec<2>> lattice_points_2d(LatticeType type, const Vec<2>& min, const Vec<2>& max,
                                      double spacing, const LatticeLayout& layout = {});

}  // namespace shard
