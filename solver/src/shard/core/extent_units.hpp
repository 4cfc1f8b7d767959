#pragma once
// Units of extensive quantities in a model of fewer than three dimensions. A 2D model is a slice
// of unit thickness (plane strain) and a 1D model a column of unit cross-section, so what it sums
// over its particles -- mass, energy, force, momentum, power -- is per metre of thickness (kg/m,
// J/m, N/m, N s/m, W/m) or per square metre of cross-section (kg/m^2, J/m^2, N/m^2, N s/m^2,
// W/m^2). Intensive units (m, m/s, Pa, kg/m^3, J/kg, 1) are the same in every dimension. Every
// writer and reader of a unit for a model's dimension goes through unit_in_dimension.

#include <array>
#include <string_view>

namespace shard {

/// One extensive unit: as in 3D, then per metre (2D) and per square metre (1D).
struct ExtensiveUnit {
  std::string_view three_d;
  std::string_view per_metre;
  std::string_view per_square_metre;
};

/// The extensive units the project writes ("kg m/s" per metre is N s/m: momentum N s per metre).
inline constexpr std::array<ExtensiveUnit, 5> kExtensiveUnits{{
    {"kg", "kg/m", "kg/m^2"},
    {"J", "J/m", "J/m^2"},
    {"N", "N/m", "N/m^2"},
    {"kg m/s", "N s/m", "N s/m^2"},
    {"W", "W/m", "W/m^2"},
}};

/// The unit, in a model of dimension `dim` (1, 2 or 3), of a quantity whose 3D unit is `unit`:
/// itself for an intensive unit or in 3D, else per metre of thickness (2D) or per square metre of
/// cross-section (1D).
constexpr std::string_view unit_in_dimension(std::string_view unit, int dim) {
  if (dim == 3) return unit;
  for (const ExtensiveUnit& extensive : kExtensiveUnits)
    if (extensive.three_d == unit)
      return dim == 2 ? extensive.per_metre : extensive.per_square_metre;
  return unit;
}

}  // namespace shard
