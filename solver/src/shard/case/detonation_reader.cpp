#include <algorithm>

#include "shard/case/section_readers.hpp"
#include "shard/materials/jwl_eos.hpp"

namespace shard::case_reading {
namespace {

constexpr std::string_view detonation_keys[] = {"point", "time", "velocity", "bodies"};
constexpr std::string_view burn_keys[] = {"width", "compression"};

/// The [[materials]] entry of a body (the body reader has checked that it exists).
const MaterialSpec& material_of(const BodySpec& body, const std::vector<MaterialSpec>& materials) {
  return *std::find_if(materials.begin(), materials.end(),
                       [&](const MaterialSpec& m) { return m.name == body.material; });
}

const BodySpec& body_called(const std::string& name, const std::vector<BodySpec>& bodies) {
  return *std::find_if(bodies.begin(), bodies.end(),
                       [&](const BodySpec& b) { return b.name == name; });
}

}  // namespace

std::vector<DetonationSpec> read_detonations(const TableReader& document, int dimension,
                                             const std::vector<BodySpec>& bodies,
                                             const std::vector<MaterialSpec>& materials) {
  std::vector<DetonationSpec> detonations;
  const toml::array* array = document.read_array_of_tables("detonations");
  if (!array) return detonations;
  std::vector<std::string_view> body_names;
  for (const BodySpec& body : bodies)
    body_names.push_back(body.name);
  const auto explosive = [&](const BodySpec& body) {
    return material_of(body, materials).model.eos.model == &jwl_eos_model();
  };

  for (std::size_t i = 0; i < array->size(); ++i) {
    const TableReader reader(*array->get(i)->as_table(), indexed("detonations", i), detonation_keys,
                             document.file());
    DetonationSpec detonation;
    detonation.where = reader.position();
    reader.read_required("point", detonation.point, dimension);
    reader.read("time", detonation.time, non_negative);
    reader.read("velocity", detonation.velocity, positive);
    if (reader.find("bodies")) {
      detonation.bodies = read_names(reader, "bodies", body_names, "body");
      const toml::array& named = *reader.find("bodies")->as_array();
      for (std::size_t k = 0; k < detonation.bodies.size(); ++k) {
        const BodySpec& body = body_called(detonation.bodies[k], bodies);
        if (explosive(body)) continue;
        reader.fail_at(*named.get(k), indexed("bodies", k),
                       "body " + in_quotes(body.name) + " is of material " +
                           in_quotes(body.material) + " (eos " +
                           in_quotes(material_of(body, materials).model.eos.model->name) +
                           "): only a body of a JWL explosive (eos 'jwl') detonates");
      }
    } else {
      for (const BodySpec& body : bodies)
        if (explosive(body)) detonation.bodies.push_back(body.name);
      if (detonation.bodies.empty()) {
        reader.fail_here(
            "no body to detonate: a detonation lights bodies of a JWL explosive (eos 'jwl'), and "
            "no body's material is one");
      }
    }
    detonations.push_back(std::move(detonation));
  }
  return detonations;
}

BurnSpec read_burn(const TableReader& document, const std::vector<DetonationSpec>& detonations) {
  BurnSpec burn;
  const toml::table* table = document.read_table("burn");
  if (!table) return burn;
  const TableReader reader(*table, "burn", burn_keys, document.file());
  if (detonations.empty()) {
    reader.fail_here(
        "[burn] tunes the programmed burn of [[detonations]], and the case has no detonation");
  }
  reader.read("width", burn.width, positive);
  reader.read("compression", burn.compression);
  return burn;
}

}  // namespace shard::case_reading
