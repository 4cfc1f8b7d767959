// The registry of material models: the names in their order, lookups, the parameter tables, and
// bounds that agree with the checks of the models' constructors; for the failure and damage
// models also the kinds (an integer seed, choices), the keys that apply only with one choice and
// defaults that are the parameter structs'.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "shard/materials/fracture_model_descriptor.hpp"
#include "shard/materials/johnson_cook_strength.hpp"
#include "shard/materials/material_library.hpp"
#include "shard/materials/model_registry.hpp"
#include "shard/materials/polynomial_eos.hpp"
#include "shard/materials/von_mises_strength.hpp"

namespace shard {
namespace {

TEST(ModelRegistry, ListsTheModelsInTheOrderOfTheBuild) {
  EXPECT_EQ(eos_model_names(),
            (std::vector<std::string_view>{"ideal-gas", "linear", "polynomial", "mie-gruneisen",
                                           "tillotson", "jwl"}));
  EXPECT_EQ(strength_model_names(),
            (std::vector<std::string_view>{"hydrodynamic", "elastic", "von-mises", "johnson-cook",
                                           "steinberg-guinan"}));
}

TEST(ModelRegistry, FindsModelsByName) {
  ASSERT_NE(find_eos_model("tillotson"), nullptr);
  EXPECT_EQ(find_eos_model("tillotson")->prefix, "tillotson");
  EXPECT_EQ(find_eos_model("mie-gruneisen")->prefix, "mie_gruneisen");
  EXPECT_EQ(find_eos_model("tillotsen"), nullptr);
  ASSERT_NE(find_strength_model("johnson-cook"), nullptr);
  EXPECT_EQ(find_strength_model("johnson-cook")->qualified_names.at(1), "johnson_cook.A");
  EXPECT_EQ(find_strength_model("johnson-cook"), &johnson_cook_strength_model());
  EXPECT_EQ(find_strength_model("johnson"), nullptr);
}

TEST(ModelRegistry, EveryParameterIsDescribedOnce) {
  std::set<std::string> names;
  const auto check = [&](const auto& model) {
    SCOPED_TRACE(model.name);
    EXPECT_FALSE(model.prefix.empty());
    EXPECT_FALSE(model.source.empty());
    ASSERT_EQ(model.qualified_names.size(), model.parameters.size());
    for (std::size_t k = 0; k < model.parameters.size(); ++k) {
      const ModelParameter& parameter = model.parameters[k];
      EXPECT_FALSE(parameter.unit.empty()) << parameter.key;
      EXPECT_FALSE(parameter.doc.empty()) << parameter.key;
      EXPECT_TRUE(names.insert(model.qualified_names[k]).second) << model.qualified_names[k];
    }
  };
  for (const EosDescriptor* model : eos_models())
    check(*model);
  for (const StrengthDescriptor* model : strength_models())
    check(*model);
}

TEST(ModelRegistry, OnlyTheSofteningStrengthModelsNeedATemperature) {
  for (const StrengthDescriptor* model : strength_models()) {
    const bool softens = model->name == "johnson-cook" || model->name == "steinberg-guinan";
    EXPECT_EQ(model->temperature_dependent, softens) << model->name;
  }
}

// The values just outside the finite bounds.
std::vector<double> outside(const ParameterBounds& bounds) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<double> out;
  if (std::isfinite(bounds.lower))
    out.push_back(bounds.lower_open ? bounds.lower : std::nextafter(bounds.lower, -inf));
  if (std::isfinite(bounds.upper))
    out.push_back(bounds.upper_open ? bounds.upper : std::nextafter(bounds.upper, inf));
  return out;
}

// Each parameter of a valid choice, moved just outside its bounds: the model's constructor refuses
// it (the bounds are necessary; a relation to another parameter, Y_max >= Y0, is the doc's).
template <class Choice, class... Context>
void expect_bounds_are_the_constructors(const Choice& valid, Context... context) {
  ASSERT_NO_THROW(valid.make(context...));
  for (std::size_t k = 0; k < valid.model->parameters.size(); ++k) {
    for (const double value : outside(valid.model->parameters[k].bounds)) {
      SCOPED_TRACE(valid.model->qualified_names[k] + " = " + std::to_string(value));
      Choice choice = valid;
      choice.values[k] = value;
      EXPECT_THROW(choice.make(context...), std::invalid_argument);
    }
  }
}

TEST(ModelRegistry, BoundsAreThoseTheModelsCheck) {
  for (const MaterialPreset& preset : material_presets()) {
    SCOPED_TRACE(preset.name);
    expect_bounds_are_the_constructors(preset.eos, preset.density);
    expect_bounds_are_the_constructors(preset.strength);
  }
  expect_bounds_are_the_constructors(EosChoice(ideal_gas_model()), 0.0);
  const EosChoice polynomial(polynomial_eos_model(), {{"C1", 1e9}, {"C4", 1.0}});
  expect_bounds_are_the_constructors(polynomial, 1000.0);
}

TEST(ModelRegistry, RequiredParametersHaveNoValidDefault) {
  const StrengthDescriptor& johnson_cook = johnson_cook_strength_model();
  EXPECT_TRUE(johnson_cook.parameters[*johnson_cook.find("shear_modulus")].required());
  EXPECT_FALSE(johnson_cook.parameters[*johnson_cook.find("n")].required());
  EXPECT_EQ(johnson_cook.parameters[*johnson_cook.find("reference_strain_rate")].default_value,
            1.0);
  EXPECT_FALSE(johnson_cook.find("Q").has_value());
}

TEST(ModelRegistry, AChoiceHoldsItsModelsParametersOnly) {
  StrengthChoice choice(von_mises_strength_model(), {{"shear_modulus", 26e9}});
  EXPECT_EQ(choice.values.size(), 3u);
  EXPECT_EQ(choice.value("shear_modulus"), 26e9);
  EXPECT_EQ(choice.value("yield_stress"), 0.0);
  EXPECT_THROW(choice.set("A", 1.0), std::invalid_argument);
  EXPECT_EQ(choice.make()->name(), "von-mises");
}

TEST(ModelRegistry, ListsTheFailureAndDamageModels) {
  EXPECT_EQ(failure_model_names(), (std::vector<std::string_view>{"johnson-cook", "grady-kipp"}));
  EXPECT_EQ(damage_model_names(), (std::vector<std::string_view>{"pair"}));
  ASSERT_NE(find_failure_model("grady-kipp"), nullptr);
  EXPECT_EQ(find_failure_model("grady-kipp")->prefix, "grady_kipp");
  EXPECT_EQ(find_failure_model("johnson-cook")->qualified_names.at(0), "johnson_cook_failure.D1");
  EXPECT_EQ(find_failure_model("grady_kipp"), nullptr);
  ASSERT_NE(find_damage_model("pair"), nullptr);
  EXPECT_EQ(find_damage_model("pair")->prefix, "pair_damage");
  EXPECT_EQ(find_damage_model("stress"), nullptr);
}

// Every row has a unit and a doc; a qualified name is another model's never, and repeats within a
// model only as rows of one key for different names of one choice (the descriptor refuses others).
TEST(ModelRegistry, EveryFailureAndDamageParameterIsDescribed) {
  std::set<std::string> names;
  for (const EosDescriptor* model : eos_models())
    names.insert(model->qualified_names.begin(), model->qualified_names.end());
  for (const StrengthDescriptor* model : strength_models())
    names.insert(model->qualified_names.begin(), model->qualified_names.end());
  const auto check = [&](const FractureModelDescriptor& model) {
    SCOPED_TRACE(model.name);
    EXPECT_FALSE(model.prefix.empty());
    EXPECT_FALSE(model.source.empty());
    ASSERT_EQ(model.qualified_names.size(), model.parameters.size());
    std::set<std::string> own;
    for (std::size_t k = 0; k < model.parameters.size(); ++k) {
      const ModelParameter& parameter = model.parameters[k];
      EXPECT_FALSE(parameter.unit.empty()) << parameter.key;
      EXPECT_FALSE(parameter.doc.empty()) << parameter.key;
      EXPECT_EQ(parameter.kind == ParameterKind::choice, !parameter.choices.empty())
          << parameter.key;
      own.insert(model.qualified_names[k]);
    }
    EXPECT_EQ(own.size(), model.keys().size());
    for (const std::string& name : own)
      EXPECT_TRUE(names.insert(name).second) << name;
  };
  for (const FailureDescriptor* model : failure_models())
    check(*model);
  for (const DamageDescriptor* model : damage_models())
    check(*model);
}

TEST(ModelRegistry, AFractureDescriptorRefusesRowsThatDescribeNoModel) {
  constexpr std::string_view names[] = {"a", "b"};
  const auto make = [](const ModelValues&, Material&) {};
  const auto descriptor = [&](std::vector<ModelParameter> rows) {
    return FailureDescriptor("test", "test", "none", std::move(rows), "", make);
  };
  const ModelParameter choice{"choice", "-", 0.0, kAnyValue, "a or b", ParameterKind::choice,
                              names};
  EXPECT_NO_THROW(descriptor(
      {choice, {"x", "1", 0.0, kAnyValue, "x", ParameterKind::real, {}, {"choice", "a"}}}));
  // A condition on a key that is no choice, or on a name the choice lacks.
  EXPECT_THROW(descriptor({{"y", "1", 0.0, kAnyValue, "y"},
                           {"x", "1", 0.0, kAnyValue, "x", ParameterKind::real, {}, {"y", "a"}}}),
               std::logic_error);
  EXPECT_THROW(
      descriptor(
          {choice, {"x", "1", 0.0, kAnyValue, "x", ParameterKind::real, {}, {"choice", "c"}}}),
      std::logic_error);
  // Two rows of one key that can apply together.
  EXPECT_THROW(descriptor({{"x", "1", 0.0, kAnyValue, "x"}, {"x", "1", 0.0, kAnyValue, "x"}}),
               std::logic_error);
  // A choice whose default is not one of its names.
  EXPECT_THROW(descriptor({{"choice", "-", 2.0, kAnyValue, "c", ParameterKind::choice, names}}),
               std::logic_error);
}

TEST(ModelRegistry, PairDamageKeysApplyOnlyWithTheirChoice) {
  const DamageDescriptor& pair = *find_damage_model("pair");
  DamageChoice damage(pair);
  EXPECT_EQ(std::get<std::string_view>(damage.value("criterion")), "stress");
  EXPECT_EQ(std::get<std::string_view>(damage.value("evolution")), "instantaneous");
  EXPECT_EQ(std::get<std::string_view>(damage.value("closure")), "sph");
  EXPECT_FALSE(pair.find("failure_time", damage.values).has_value());
  EXPECT_THROW(damage.value("failure_time"), std::invalid_argument);
  damage.set("evolution", std::string_view("linear-time"));
  EXPECT_TRUE(pair.find("failure_time", damage.values).has_value());
  // strength: > 0 as the spall strength, >= 0 as the Tuler-Butcher threshold; none for strain.
  EXPECT_FALSE(pair.parameters[*pair.find("strength", damage.values)].bounds.contains(0.0));
  damage.set("criterion", std::string_view("tuler-butcher"));
  EXPECT_TRUE(pair.parameters[*pair.find("strength", damage.values)].bounds.contains(0.0));
  damage.set("criterion", std::string_view("strain"));
  EXPECT_FALSE(pair.find("strength", damage.values).has_value());
  EXPECT_EQ(pair.condition_keys(), (std::vector<std::string_view>{"criterion", "evolution"}));
  EXPECT_THROW(damage.set("criterion", std::string_view("spall")), std::invalid_argument);
  EXPECT_THROW(damage.set("criterion", 1.0), std::invalid_argument);
}

TEST(ModelRegistry, AnIntegerIsNeverAReal) {
  FailureChoice flaws(*find_failure_model("grady-kipp"));
  EXPECT_EQ(std::get<std::int64_t>(flaws.value("seed")), 1);
  EXPECT_THROW(flaws.set("seed", 2.5), std::invalid_argument);
  EXPECT_THROW(flaws.set("seed", 2.0), std::invalid_argument);
  flaws.set("seed", std::int64_t{9007199254740993});  // 2^53 + 1: no double holds it
  flaws.set("weibull_k", 4e35);
  flaws.set("weibull_m", std::int64_t{9});  // an integer for a real is the real
  EXPECT_EQ(std::get<double>(flaws.value("weibull_m")), 9.0);
  Material material;
  flaws.make(material);
  ASSERT_TRUE(material.tensile_damage.has_value());
  EXPECT_EQ(material.tensile_damage->seed, 9007199254740993u);
  // A value of the wrong kind is refused by make too, where a form sets values directly.
  flaws.values[*flaws.model->find("seed")] = 3.0;
  EXPECT_THROW(flaws.make(material), std::invalid_argument);
}

// Valid choices of each failure and damage model: every criterion and evolution of pair damage.
std::vector<FailureChoice> valid_failure_choices() {
  return {
      FailureChoice(*find_failure_model("johnson-cook"), {{"D1", 0.05},
                                                          {"D2", 3.44},
                                                          {"D3", -2.12},
                                                          {"D4", 0.002},
                                                          {"D5", 0.61},
                                                          {"reference_strain_rate", 1.0},
                                                          {"room_temperature", 298.0},
                                                          {"melt_temperature", 1793.0}}),
      FailureChoice(*find_failure_model("grady-kipp"), {{"weibull_k", 4e35}, {"weibull_m", 9.0}})};
}

std::vector<DamageChoice> valid_damage_choices() {
  std::vector<DamageChoice> choices;
  for (const std::string_view criterion : kPairDamageCriterionNames.names()) {
    for (const std::string_view evolution : kPairDamageEvolutionNames.names()) {
      // The crack band's onset is the particles' stress: it takes criterion = "stress" only.
      if (evolution == "crack-band" && criterion != "stress") continue;
      DamageChoice d(*find_damage_model("pair"),
                     {{"criterion", criterion}, {"evolution", evolution}});
      for (const auto& [key, value] : {std::pair<std::string_view, double>{"strength", 1e9},
                                       {"strain", 0.1},
                                       {"tuler_butcher_integral", 1e12},
                                       {"softening_strain", 0.1},
                                       {"failure_time", 1e-7},
                                       {"fracture_energy", 300.0}})
        if (d.model->find(key, d.values)) d.set(key, value);
      choices.push_back(d);
    }
  }
  return choices;
}

// Each real or integer parameter that applies, moved just outside its bounds, or left without a
// value where it has no default, is refused when the model is made.
template <class Choice>
void expect_fracture_bounds_are_checked(const Choice& valid) {
  Material material;
  ASSERT_NO_THROW(valid.make(material));
  for (std::size_t k = 0; k < valid.values.size(); ++k) {
    const ModelParameter& row = valid.model->parameters[k];
    if (row.kind == ParameterKind::choice || !valid.model->applies(k, valid.values)) continue;
    std::vector<ParameterValue> refused;
    for (const double value : outside(row.bounds)) {
      if (row.kind == ParameterKind::integer)
        refused.emplace_back(static_cast<std::int64_t>(std::floor(value)));
      else
        refused.emplace_back(value);
    }
    if (row.required()) refused.emplace_back(row.default_value);
    for (const ParameterValue& value : refused) {
      SCOPED_TRACE(valid.model->qualified_names[k]);
      Choice choice = valid;
      choice.values[k] = value;
      EXPECT_THROW(choice.make(material), std::invalid_argument);
    }
  }
}

TEST(ModelRegistry, FailureAndDamageBoundsAreChecked) {
  for (const FailureChoice& choice : valid_failure_choices())
    expect_fracture_bounds_are_checked(choice);
  for (const DamageChoice& choice : valid_damage_choices())
    expect_fracture_bounds_are_checked(choice);
}

// The descriptors' defaults are the parameter structs' (what a case gets for a key it omits).
TEST(ModelRegistry, FailureAndDamageDefaultsAreTheParameterStructs) {
  Material material;
  valid_failure_choices()[1].make(material);
  const GradyKippParameters flaws{};
  EXPECT_EQ(material.tensile_damage->crack_speed_factor, flaws.crack_speed_factor);
  EXPECT_EQ(material.tensile_damage->seed, flaws.seed);
  DamageChoice(*find_damage_model("pair"), {{"strength", 1e9}}).make(material);
  const PairDamageModel pair{};
  EXPECT_EQ(material.pair_damage->criterion, pair.criterion);
  EXPECT_EQ(material.pair_damage->evolution, pair.evolution);
  EXPECT_EQ(material.pair_damage->tuler_butcher_exponent, pair.tuler_butcher_exponent);
  EXPECT_EQ(material.pair_damage->weibull_modulus, pair.weibull_modulus);
  EXPECT_EQ(material.pair_damage->seed, pair.seed);
  EXPECT_EQ(material.pair_damage->closure, pair.closure);
  EXPECT_EQ(material.pair_damage->strain, pair.strain);
}

// A preset holds its failure and damage models by their values; make_material sets them, and
// refuses a failure model that needs strength on a fluid.
TEST(ModelRegistry, AMaterialsFailureAndDamageAreMadeWithIt) {
  MaterialPreset steel = find_material_preset("4340-steel");
  EXPECT_FALSE(steel.failure.has_value());
  EXPECT_FALSE(steel.damage.has_value());
  EXPECT_FALSE(make_material(steel, "steel").failure.has_value());
  steel.failure = fracture_choice_for(steel, *find_failure_model("johnson-cook"));
  EXPECT_EQ(std::get<double>(steel.failure->value("melt_temperature")),
            steel.strength.value("melt_temperature"));
  EXPECT_THROW(make_material(steel, "steel"), std::invalid_argument);  // D1 .. D5 not given
  for (const std::string_view D : {"D1", "D2", "D3", "D4", "D5"})
    steel.failure->set(D, 0.5);
  steel.damage = DamageChoice(*find_damage_model("pair"), {{"strength", 1e9}});
  const Material made = make_material(steel, "steel");
  ASSERT_TRUE(made.failure.has_value());
  EXPECT_EQ(made.failure->melt_temperature, steel.strength.value("melt_temperature"));
  EXPECT_EQ(made.failure->D5, 0.5);
  ASSERT_TRUE(made.pair_damage.has_value());
  EXPECT_EQ(made.pair_damage->strength, 1e9);
  MaterialPreset water = find_material_preset("water");
  EXPECT_FALSE(std::isfinite(std::get<double>(
      fracture_choice_for(water, *find_failure_model("johnson-cook")).value("melt_temperature"))));
  water.failure =
      FailureChoice(*find_failure_model("grady-kipp"), {{"weibull_k", 4e35}, {"weibull_m", 9.0}});
  EXPECT_THROW(make_material(water, "water"), std::invalid_argument);
  water.failure.reset();
  water.damage = DamageChoice(*find_damage_model("pair"), {{"strength", 1e6}});
  EXPECT_TRUE(make_material(water, "water").pair_damage.has_value());
}

}  // namespace
}  // namespace shard
