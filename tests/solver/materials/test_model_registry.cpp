// The registry of material models: the names in their order, lookups, the parameter tables, and
// bounds that agree with the checks of the models' constructors.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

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

}  // namespace
}  // namespace shard
