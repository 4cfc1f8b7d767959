#include <algorithm>

#include "shard/case/section_readers.hpp"

namespace shard::case_reading {
namespace {

constexpr std::string_view initial_crack_keys[] = {"point", "normal", "extent"};

}  // namespace

std::vector<InitialCrackSpec> read_initial_cracks(const TableReader& document, int dimension,
                                                  const std::vector<MaterialSpec>& materials) {
  std::vector<InitialCrackSpec> cracks;
  const toml::array* array = document.read_array_of_tables("initial_cracks");
  if (!array) return cracks;
  const bool damageable =
      std::any_of(materials.begin(), materials.end(),
                  [](const MaterialSpec& m) { return m.model.damage.has_value(); });
  for (std::size_t i = 0; i < array->size(); ++i) {
    const TableReader reader(*array->get(i)->as_table(), indexed("initial_cracks", i),
                             initial_crack_keys, document.file());
    if (!damageable) {
      reader.fail_here(
          "an initial crack breaks the bonds of pair damage, and no material has "
          "[materials.damage]");
    }
    InitialCrackSpec crack;
    crack.where = reader.position();
    reader.read_required("point", crack.point, dimension);
    read_required_direction(reader, "normal", dimension, crack.normal);
    reader.read("extent", crack.extent, positive);
    cracks.push_back(crack);
  }
  return cracks;
}

}  // namespace shard::case_reading
