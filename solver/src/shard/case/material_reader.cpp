#include <span>
#include <stdexcept>

#include "shard/case/section_readers.hpp"
#include "shard/core/name_table.hpp"
#include "shard/materials/johnson_cook_strength.hpp"
#include "shard/materials/material_library.hpp"
#include "shard/materials/model_registry.hpp"

namespace shard::case_reading {
namespace {

constexpr std::string_view material_keys[] = {"name",  "preset",     "eos",    "strength",
                                              "gamma", "parameters", "damage", "failure"};
constexpr std::string_view johnson_cook_failure_keys[] = {
    "D1", "D2", "D3", "D4", "D5", "reference_strain_rate", "room_temperature", "melt_temperature"};
constexpr std::string_view grady_kipp_keys[] = {"weibull_k", "weibull_m", "crack_speed_factor",
                                                "seed"};
constexpr std::string_view failure_keys[] = {"model",
                                             "D1",
                                             "D2",
                                             "D3",
                                             "D4",
                                             "D5",
                                             "reference_strain_rate",
                                             "room_temperature",
                                             "melt_temperature",
                                             "weibull_k",
                                             "weibull_m",
                                             "crack_speed_factor",
                                             "seed"};
/// The models of [materials.failure], by the names of its model key.
enum class FailureModel { johnson_cook, grady_kipp };
constexpr NameTable<FailureModel, 2> kFailureModelNames{{{
    {FailureModel::johnson_cook, "johnson-cook"},
    {FailureModel::grady_kipp, "grady-kipp"},
}}};
constexpr std::string_view damage_keys[] = {"criterion",
                                            "strength",
                                            "strain",
                                            "tuler_butcher_exponent",
                                            "tuler_butcher_integral",
                                            "evolution",
                                            "softening_strain",
                                            "failure_time",
                                            "weibull_modulus",
                                            "seed",
                                            "closure"};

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

/// [materials.damage]: the pair-damage model (damage/pair_damage_model.hpp). Each key belongs to a
/// criterion or evolution; one given for another is refused, and so is a missing one.
void read_damage(const TableReader& reader, MaterialSpec& material) {
  const toml::table* table = reader.read_table("damage");
  if (!table) return;
  const TableReader damage(*table, reader.path_of("damage"), damage_keys, reader.file());
  PairDamageModel model;
  std::string criterion(kPairDamageCriterionNames.name(model.criterion));
  std::string evolution(kPairDamageEvolutionNames.name(model.evolution));
  damage.read("criterion", criterion, kPairDamageCriterionNames.names(), "damage criterion");
  damage.read("evolution", evolution, kPairDamageEvolutionNames.names(), "damage evolution");
  model.criterion = *kPairDamageCriterionNames.find(criterion);
  model.evolution = *kPairDamageEvolutionNames.find(evolution);
  const bool stress = model.criterion == PairDamageCriterion::stress;
  const bool tuler_butcher = model.criterion == PairDamageCriterion::tuler_butcher;
  // Which keys the choices take: the others are refused rather than ignored.
  const std::pair<std::string_view, bool> takes[] = {
      {"strength", stress || tuler_butcher},
      {"strain", model.criterion == PairDamageCriterion::strain},
      {"tuler_butcher_exponent", tuler_butcher},
      {"tuler_butcher_integral", tuler_butcher},
      {"softening_strain", model.evolution == PairDamageEvolution::linear_strain},
      {"failure_time", model.evolution == PairDamageEvolution::linear_time}};
  for (const auto& [key, taken] : takes) {
    const toml::node* node = damage.find(key);
    if (node && !taken)
      damage.fail_at(*node, key,
                     "not a parameter of criterion = " + in_quotes(criterion) +
                         " with evolution = " + in_quotes(evolution));
  }
  const auto required = [&](std::string_view key, double& out, Allowed allowed,
                            std::string_view what) {
    if (!damage.read(key, out, allowed)) damage.fail_missing(key, "missing " + std::string(what));
  };
  if (stress) required("strength", model.strength, positive, "the pair's tensile strength (Pa)");
  if (model.criterion == PairDamageCriterion::strain)
    required("strain", model.strain, positive, "the pair stretch at which bonds fail (1)");
  if (tuler_butcher) {
    required("strength", model.strength, non_negative, "the threshold stress sigma_0 (Pa)");
    damage.read("tuler_butcher_exponent", model.tuler_butcher_exponent, Allowed{1.0, false});
    required("tuler_butcher_integral", model.tuler_butcher_integral, positive,
             "the critical integral K_f (Pa^lambda s)");
  }
  if (model.evolution == PairDamageEvolution::linear_strain)
    required("softening_strain", model.softening_strain, positive,
             "the further stretch from the onset to D = 1");
  if (model.evolution == PairDamageEvolution::linear_time)
    required("failure_time", model.failure_time, positive, "the time from the onset to D = 1 (s)");
  damage.read("weibull_modulus", model.weibull_modulus, non_negative);
  std::string closure(kCrackClosureNames.name(model.closure));
  damage.read("closure", closure, kCrackClosureNames.names(), "crack closure");
  model.closure = *kCrackClosureNames.find(closure);
  long seed = 1;
  if (damage.read("seed", seed, 0)) model.seed = static_cast<std::uint64_t>(seed);
  model.validate();
  material.damage = model;
}

/// model = "grady-kipp": flaw-based tensile damage (damage/grady_kipp_model.hpp). weibull_k and
/// weibull_m are required.
void read_grady_kipp(const TableReader& failure, MaterialSpec& material) {
  GradyKippParameters parameters;
  if (!failure.read("weibull_k", parameters.weibull_k, positive))
    failure.fail_missing("weibull_k", "missing k of the Weibull flaws n = k eps^m (1/m^3)");
  if (!failure.read("weibull_m", parameters.weibull_m, positive))
    failure.fail_missing("weibull_m", "missing m of the Weibull flaws n = k eps^m");
  failure.read("crack_speed_factor", parameters.crack_speed_factor, positive);
  long seed = 1;
  if (failure.read("seed", seed, 0)) parameters.seed = static_cast<std::uint64_t>(seed);
  try {
    parameters.validate();
  } catch (const std::invalid_argument& error) {
    failure.fail_here(error.what());
  }
  material.tensile_damage = parameters;
}

/// [materials.failure]: Johnson-Cook fracture (johnson_cook_failure.hpp) or Grady-Kipp damage.
/// For Johnson-Cook D1..D5 are required; the reference strain rate and the temperatures default to
/// those of a Johnson-Cook strength. A key of the other model is refused.
void read_failure(const TableReader& reader, MaterialSpec& material) {
  const toml::table* table = reader.read_table("failure");
  if (!table) return;
  const TableReader failure(*table, reader.path_of("failure"), failure_keys, reader.file());
  std::string model(kFailureModelNames.name(FailureModel::johnson_cook));
  failure.read("model", model, kFailureModelNames.names(), "failure model");
  const bool grady_kipp = kFailureModelNames.find(model) == FailureModel::grady_kipp;
  if (material.model.strength.model == &hydrodynamic_strength_model())
    failure.fail_here(grady_kipp ? "Grady-Kipp damage needs a solid with strength (E from K and G)"
                                 : "a material without strength has no plastic strain to fail by");
  for (const std::string_view key :
       grady_kipp ? std::span<const std::string_view>(johnson_cook_failure_keys)
                  : std::span<const std::string_view>(grady_kipp_keys))
    if (const toml::node* node = failure.find(key))
      failure.fail_at(*node, key, "not a parameter of model = " + in_quotes(model));
  if (grady_kipp) {
    read_grady_kipp(failure, material);
    return;
  }
  JohnsonCookFailureParameters parameters;
  const StrengthChoice& strength = material.model.strength;
  const bool johnson_cook_strength = strength.model == &johnson_cook_strength_model();
  if (johnson_cook_strength) {
    parameters.reference_strain_rate = strength.value("reference_strain_rate");
    parameters.room_temperature = strength.value("room_temperature");
    parameters.melt_temperature = strength.value("melt_temperature");
  }
  const std::pair<std::string_view, double*> constants[] = {{"D1", &parameters.D1},
                                                            {"D2", &parameters.D2},
                                                            {"D3", &parameters.D3},
                                                            {"D4", &parameters.D4},
                                                            {"D5", &parameters.D5}};
  for (const auto& [key, value] : constants)
    if (!failure.read(key, *value))
      failure.fail_missing(key, "missing the Johnson-Cook fracture constant " + std::string(key));
  const std::string from_strength = " (the strength's when it is Johnson-Cook)";
  if (!failure.read("reference_strain_rate", parameters.reference_strain_rate, positive) &&
      !johnson_cook_strength)
    failure.fail_missing("reference_strain_rate", "missing eps_dot_0 (1/s)" + from_strength);
  if (!failure.read("room_temperature", parameters.room_temperature, positive) &&
      !johnson_cook_strength)
    failure.fail_missing("room_temperature", "missing T_r (K)" + from_strength);
  if (!failure.read("melt_temperature", parameters.melt_temperature, positive) &&
      !johnson_cook_strength)
    failure.fail_missing("melt_temperature", "missing T_m (K)" + from_strength);
  try {
    parameters.validate();
  } catch (const std::invalid_argument& error) {
    failure.fail_here(error.what());
  }
  material.failure = parameters;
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
    check_models(reader, material);
    read_damage(reader, material);
    read_failure(reader, material);
    materials.push_back(std::move(material));
  }
  return materials;
}

}  // namespace shard::case_reading
