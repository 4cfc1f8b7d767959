#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "shard/case/section_readers.hpp"
#include "shard/materials/elastic_constants.hpp"
#include "shard/materials/fracture_model_descriptor.hpp"
#include "shard/materials/material.hpp"
#include "shard/materials/material_library.hpp"
#include "shard/materials/model_choice.hpp"
#include "shard/materials/model_registry.hpp"

namespace shard::case_reading {
namespace {

constexpr std::string_view material_keys[] = {
    "name",   "preset", "eos", "strength", "gamma", "parameters", "elastic_constants",
    "damage", "failure"};
constexpr std::string_view elastic_keys[] = {"youngs_modulus", "poisson_ratio", "bulk_modulus",
                                             "shear_modulus", "bulk_sound_speed"};

std::vector<std::string_view> preset_names() {
  std::vector<std::string_view> names;
  for (const MaterialPreset& preset : material_presets())
    names.push_back(preset.name);
  return names;
}

/// Sets each entry of the [materials.parameters] table on the model, refusing a name the model
/// does not take and a value that is not a finite number. A parameter "model.name" may be written
/// as a dotted key (johnson_cook.A = 90e6, TOML's sub-table johnson_cook) or quoted
/// ("johnson_cook.A" = 90e6).
void read_parameters(const TableReader& reader, MaterialPreset& model) {
  const toml::table* table = reader.read_table("parameters");
  if (!table) return;
  const std::vector<std::string_view> names = material_parameter_names(model);
  // The keys the table takes: every name as it is, and the model prefixes of the dotted ones.
  std::vector<std::string_view> keys(names.begin(), names.end());
  for (const std::string_view name : names) {
    const auto dot = name.find('.');
    if (dot == std::string_view::npos) continue;
    const std::string_view prefix = name.substr(0, dot);
    if (std::find(keys.begin(), keys.end(), prefix) == keys.end()) keys.push_back(prefix);
  }
  const TableReader parameters(*table, reader.path_of("parameters"), keys, reader.file());
  for (const std::string_view name : names) {
    double value = 0.0;
    if (parameters.read(name, value)) set_material_parameter(model, name, value);
  }
  for (const std::string_view prefix : keys) {
    const toml::node* node = parameters.find(prefix);
    if (!node || std::find(names.begin(), names.end(), prefix) != names.end()) continue;
    if (!node->is_table()) {
      parameters.fail_at(*node, prefix,
                         "expected the parameters of " + in_quotes(prefix) + " as a table (" +
                             std::string(prefix) + ".name = value), got " + type_name(*node));
    }
    std::vector<std::string_view> suffixes;
    for (const std::string_view name : names) {
      if (name.size() > prefix.size() && name.starts_with(prefix) && name[prefix.size()] == '.')
        suffixes.push_back(name.substr(prefix.size() + 1));
    }
    const TableReader group(*node->as_table(), parameters.path_of(prefix), suffixes, reader.file());
    for (const std::string_view suffix : suffixes) {
      double value = 0.0;
      if (group.read(suffix, value)) {
        set_material_parameter(model, std::string(prefix) + "." + std::string(suffix), value);
      }
    }
  }
}

/// A library preset, with overrides: the preset fixes its models.
void read_preset_material(const TableReader& reader, MaterialSpec& material) {
  const std::vector<std::string_view> names = preset_names();
  reader.read("preset", material.preset, names, "material preset");
  for (const std::string_view key : {"eos", "strength", "gamma"}) {
    if (const toml::node* node = reader.find(key)) {
      reader.fail_at(*node, key,
                     "a preset fixes its models and their parameters; override single values "
                     "in parameters, or define the material without preset");
    }
  }
  material.model = find_material_preset(material.preset);
  material.model.sources = {};
  read_parameters(reader, material.model);
}

/// A material defined in the case: an EOS, a strength model and every parameter they need.
void read_defined_material(const TableReader& reader, MaterialSpec& material) {
  std::string eos(ideal_gas_model().name), strength(hydrodynamic_strength_model().name);
  const std::vector<std::string_view> eos_names = eos_model_names();
  const std::vector<std::string_view> strength_names = strength_model_names();
  reader.read("eos", eos, eos_names, "equation of state");
  reader.read("strength", strength, strength_names, "strength model");
  material.model.name = material.name;
  material.model.eos = EosChoice(*find_eos_model(eos));
  material.model.strength = StrengthChoice(*find_strength_model(strength));
  if (material.ideal_gas()) {
    double gamma = material.model.eos.value("gamma");
    reader.read("gamma", gamma, above_one);
    material.model.eos.set("gamma", gamma);
    if (material.model.strength.model != &hydrodynamic_strength_model()) {
      reader.fail_at(*reader.find("strength"), "strength",
                     "an ideal gas has no strength (strength = 'hydrodynamic')");
    }
    if (const toml::node* node = reader.find("parameters")) {
      reader.fail_at(*node, "parameters", "an ideal gas takes gamma only");
    }
    return;
  }
  if (const toml::node* node = reader.find("gamma")) {
    reader.fail_at(*node, "gamma",
                   "gamma is the ideal gas's; eos = " + in_quotes(eos) +
                       " takes its parameters in parameters");
  }
  read_parameters(reader, material.model);
  const toml::table* parameters = reader.read_table("parameters");
  const std::string problem =
      "missing the reference density rho0 (kg/m^3) of eos = " + in_quotes(eos);
  if (!parameters) reader.fail_missing("parameters.density", problem);
  if (!parameters->contains("density")) reader.fail_at(*parameters, "parameters.density", problem);
}

/// Whether the material's parameters table gives `name` ("linear.bulk_modulus"), dotted or quoted.
bool parameters_give(const TableReader& reader, std::string_view name) {
  const toml::table* parameters = reader.read_table("parameters");
  if (!parameters) return false;
  if (parameters->contains(name)) return true;
  const auto dot = name.find('.');
  const toml::node* group = parameters->get(name.substr(0, dot));
  return group && group->is_table() && group->as_table()->contains(name.substr(dot + 1));
}

/// [materials.elastic_constants]: two of E, nu, K, G, c0 (materials/elastic_constants.hpp), set
/// once on the EOS's bulk stiffness (linear.bulk_modulus, polynomial.C1, tillotson.A = K;
/// mie_gruneisen.c0 = sqrt(K / rho0)) and the strength model's shear modulus. Refused for an EOS or
/// a strength model without such a parameter, and where parameters gives the same one.
void read_elastic_constants(const TableReader& reader, MaterialSpec& material) {
  const toml::table* table = reader.read_table("elastic_constants");
  if (!table) return;
  const TableReader elastic(*table, reader.path_of("elastic_constants"), elastic_keys,
                            reader.file());
  if (material.ideal_gas())
    reader.fail_at(*table, "elastic_constants", "an ideal gas has no elastic constants");
  ElasticInput input;
  elastic.read("youngs_modulus", input.youngs_modulus, positive);
  elastic.read("poisson_ratio", input.poisson_ratio);
  elastic.read("bulk_modulus", input.bulk_modulus, positive);
  elastic.read("shear_modulus", input.shear_modulus, positive);
  elastic.read("bulk_sound_speed", input.bulk_sound_speed, positive);
  ElasticConstants constants;
  try {
    constants = elastic_constants_from(input, material.model.density);
  } catch (const std::invalid_argument& error) {
    elastic.fail_here(error.what());
  }
  const std::string_view eos = material.model.eos.model->prefix;
  std::string bulk;
  double bulk_value = constants.bulk_modulus;
  if (eos == "linear") {
    bulk = "linear.bulk_modulus";
  } else if (eos == "polynomial") {
    bulk = "polynomial.C1";
  } else if (eos == "tillotson") {
    bulk = "tillotson.A";
  } else if (eos == "mie_gruneisen") {
    bulk = "mie_gruneisen.c0";
    bulk_value = std::sqrt(constants.bulk_modulus / material.model.density);
  } else {
    elastic.fail_here("eos = " + in_quotes(material.model.eos.model->name) +
                      " has no bulk stiffness that elastic constants could set");
  }
  std::string shear;
  for (const std::string_view name : material_parameter_names(material.model))
    if (name.ends_with(".shear_modulus") || name.ends_with(".G0")) shear = name;
  if (shear.empty())
    elastic.fail_here("strength = " + in_quotes(material.model.strength.model->name) +
                      " has no shear modulus (a material without strength): give its bulk "
                      "stiffness in parameters");
  for (const std::string& name : {bulk, shear})
    if (parameters_give(reader, name))
      elastic.fail_here("parameters." + name + " and elastic_constants both set it: give one");
  set_material_parameter(material.model, bulk, bulk_value);
  set_material_parameter(material.model, shear, constants.shear_modulus);
  material.elastic = constants;
}

/// The interval of a parameter as the reader checks and describes it.
Allowed allowed_of(const ParameterBounds& bounds) {
  return {bounds.lower, bounds.lower_open, bounds.upper, bounds.upper_open};
}

/// "criterion = 'stress' with evolution = 'instantaneous'": the model (where the table names it
/// by model_key) and the choices that say which of its keys apply.
std::string choices_text(const FractureModelDescriptor& model,
                         std::span<const ParameterValue> values, std::string_view model_key) {
  std::vector<std::string> parts;
  if (!model_key.empty()) parts.push_back(std::string(model_key) + " = " + in_quotes(model.name));
  for (const std::string_view key : model.condition_keys()) {
    parts.push_back(std::string(key) + " = " +
                    in_quotes(std::get<std::string_view>(values[*model.find(key)])));
  }
  std::string text;
  for (const std::string& part : parts)
    text += (text.empty() ? "" : " with ") + part;
  return text;
}

/// "criterion = 'stress' or criterion = 'tuler-butcher'": when the rows of key apply.
std::string conditions_of(const FractureModelDescriptor& model, std::string_view key) {
  std::string text;
  for (const ModelParameter& row : model.parameters) {
    if (row.key != key || row.only_when.always()) continue;
    text += (text.empty() ? "" : " or ") + std::string(row.only_when.key) + " = " +
            in_quotes(row.only_when.value);
  }
  return text;
}

/// The value of row at node: an integer for an integer (a seed of 2.5 is refused, not rounded), a
/// finite number otherwise, in the row's bounds.
ParameterValue read_value(const TableReader& reader, const toml::node& node,
                          const ModelParameter& row) {
  const Allowed allowed = allowed_of(row.bounds);
  if (row.kind == ParameterKind::integer) {
    const auto* integer = node.as_integer();
    if (!integer) reader.fail_at(node, row.key, "expected an integer, got " + type_name(node));
    const std::int64_t value = integer->get();
    if (!allowed.contains(static_cast<double>(value))) {
      reader.fail_at(node, row.key,
                     "must be " + allowed.describe() + " (got " + std::to_string(value) + ")");
    }
    return value;
  }
  return reader.number(node, row.key, allowed);
}

/// Whether the value a row starts from (its default, or the material's parameter its default_from
/// names) is one a model may take, so that a case need not give it.
bool has_valid_default(const ModelParameter& row, const ParameterValue& value) {
  if (const auto* real = std::get_if<double>(&value)) return row.bounds.contains(*real);
  if (const auto* integer = std::get_if<std::int64_t>(&value))
    return row.bounds.contains(static_cast<double>(*integer));
  return true;
}

/// The table table_key of a material ([materials.failure], [materials.damage]): a model of the
/// registry's family `models`, named by model_key (empty: the family has one model), with its
/// parameters, read through its descriptor (materials/fracture_model_descriptor.hpp). A key no
/// model of the family has is refused with the nearest one; a key of another model, or of another
/// choice of this one (pair damage's strain with criterion = "stress"), is refused at the key; a
/// missing value without a default, a value outside its bounds or of another kind are refused;
/// values the model refuses together are refused at the table. nullopt when there is no table.
template <class Descriptor>
std::optional<ModelChoice<Descriptor>> read_fracture_model(
    const TableReader& reader, std::string_view table_key, std::string_view model_key,
    std::span<const Descriptor* const> models, const MaterialPreset& material) {
  const toml::table* table = reader.read_table(table_key);
  if (!table) return std::nullopt;
  std::vector<std::string_view> known;
  if (!model_key.empty()) known.push_back(model_key);
  for (const Descriptor* model : models) {
    for (const std::string_view key : model->keys())
      if (std::find(known.begin(), known.end(), key) == known.end()) known.push_back(key);
  }
  const TableReader fracture(*table, reader.path_of(table_key), known, reader.file());
  if (model_key.empty() && models.size() != 1) {
    throw std::logic_error("[materials." + std::string(table_key) +
                           "] has several models and no key to choose one");
  }
  const Descriptor* model = models.front();
  if (!model_key.empty()) {
    std::vector<std::string_view> names;
    for (const Descriptor* candidate : models)
      names.push_back(candidate->name);
    std::string name(model->name);
    fracture.read(model_key, name, names, std::string(table_key) + " model");
    model = *std::find_if(models.begin(), models.end(),
                          [&](const Descriptor* candidate) { return candidate->name == name; });
  }
  if (!has_strength(material) && !model->needs_strength.empty())
    fracture.fail_here(std::string(model->needs_strength));
  ModelChoice<Descriptor> choice = fracture_choice_for(material, *model);
  const std::vector<ModelParameter>& rows = model->parameters;
  // The choices first: they say which of the other keys apply.
  for (std::size_t k = 0; k < rows.size(); ++k) {
    if (rows[k].kind != ParameterKind::choice || !model->applies(k, choice.values)) continue;
    std::string name(std::get<std::string_view>(choice.values[k]));
    if (fracture.read(rows[k].key, name, rows[k].choices,
                      std::string(table_key) + " " + std::string(rows[k].key)))
      choice.values[k] = model->stored(k, std::string_view(name));
  }
  for (const std::string_view key : known) {
    const toml::node* node = fracture.find(key);
    if (!node || key == model_key || model->find(key, choice.values)) continue;
    std::string problem = "not a parameter of " + choices_text(*model, choice.values, model_key);
    if (model->find(key)) {
      problem += " (only with " + conditions_of(*model, key) + ")";
    } else {
      std::vector<std::string_view> owners;
      for (const Descriptor* other : models)
        if (other->find(key)) owners.push_back(other->name);
      problem += " (a parameter of " + list_of(owners) + ")";
    }
    fracture.fail_at(*node, key, problem);
  }
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const ModelParameter& row = rows[k];
    if (row.kind == ParameterKind::choice || !model->applies(k, choice.values)) continue;
    if (const toml::node* node = fracture.find(row.key)) {
      choice.values[k] = read_value(fracture, *node, row);
    } else if (!has_valid_default(row, choice.values[k])) {
      std::string problem = "missing " + std::string(row.doc) + " (" + std::string(row.unit) + ")";
      if (!row.only_when.always()) problem += ", required with " + conditions_of(*model, row.key);
      if (!row.default_from.empty()) {
        problem += "; its default is the material's " + std::string(row.default_from) +
                   ", which this material does not have";
      }
      fracture.fail_missing(row.key, problem);
    }
  }
  // What the model refuses of its values together (a melt temperature below the room
  // temperature), at the table.
  try {
    Material probe;
    choice.make(probe);
  } catch (const std::invalid_argument& error) {
    fracture.fail_here(error.what());
  }
  return choice;
}

/// Makes the material's models once, so that an impossible parameter is refused here, located,
/// rather than when the run starts.
void check_models(const TableReader& reader, const MaterialSpec& material) {
  try {
    (void)make_material(material.model, material.name);
  } catch (const std::invalid_argument& error) {
    const toml::node* parameters = reader.find("parameters");
    if (parameters) reader.fail_at(*parameters, "parameters", error.what());
    reader.fail_here(error.what());
  }
}

}  // namespace

std::vector<MaterialSpec> read_materials(const TableReader& document) {
  const toml::array* array = document.read_array_of_tables("materials");
  if (!array) document.fail_missing("materials", "at least one [[materials]] entry is required");
  if (array->empty()) {
    document.fail_at(*array, "materials", "at least one [[materials]] entry is required");
  }
  std::vector<MaterialSpec> materials;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const TableReader reader(*array->get(i)->as_table(), indexed("materials", i), material_keys,
                             document.file());
    MaterialSpec material;
    material.where = reader.position();
    reader.read_required("name", material.name);
    refuse_duplicate_name(reader, material.name, materials, "material");
    if (reader.find("preset")) {
      read_preset_material(reader, material);
    } else {
      read_defined_material(reader, material);
    }
    read_elastic_constants(reader, material);
    check_models(reader, material);
    if (auto damage = read_fracture_model(reader, "damage", "", damage_models(), material.model))
      material.model.damage = std::move(*damage);
    if (auto failure =
            read_fracture_model(reader, "failure", "model", failure_models(), material.model))
      material.model.failure = std::move(*failure);
    materials.push_back(std::move(material));
  }
  return materials;
}

}  // namespace shard::case_reading
