#pragma once
// The description of a material model that the case reader, `shard materials`, the tests of
// docs/materials.md and the GUI's forms read: its name, its parameters (key, SI unit, default,
// allowed interval, meaning), its source and its factory. Each model's own file defines its
// descriptor (johnson_cook_strength.cpp: johnson_cook_strength_model()); the registry lists them
// (materials/model_registry.hpp, one shard_add_material_model line each in
// materials/CMakeLists.txt). The failure and damage models, whose parameters include integers and
// choices, are described by fracture_model_descriptor.hpp with the same ModelParameter rows.
//
//   // johnson_cook_strength.cpp
//   constexpr ParameterRow<JohnsonCookParameters> kParameters[] = {
//       {"A", "Pa", &JohnsonCookParameters::A, kNonNegative, "yield stress at eps_p = 0"}, ...};
//   const StrengthDescriptor& johnson_cook_strength_model() {
//     static const StrengthDescriptor model{"johnson-cook", "johnson_cook", "Johnson & Cook 1983",
//         parameter_table(kParameters), /*temperature_dependent=*/true,
//         [](std::span<const double> values) -> std::shared_ptr<const StrengthModel> {
//           return std::make_shared<JohnsonCookStrength>(parameters_from(kParameters, values));
//         }};
//     return model;
//   }

#include <charconv>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "shard/materials/equation_of_state.hpp"
#include "shard/materials/strength_model.hpp"

namespace shard {

/// The interval a parameter's value must lie in. The model's constructor checks it and says which
/// parameter is out of range; the bounds tell a form or a table where it lies (a constraint
/// between two parameters, as T_m > T_r, is in the parameter's doc).
struct ParameterBounds {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool lower_open = false;
  bool upper_open = false;

  constexpr bool contains(double x) const {
    return (lower_open ? x > lower : x >= lower) && (upper_open ? x < upper : x <= upper);
  }
};

/// The bounds as messages, `shard materials` and the docs write them: "> 0", ">= 1", "in (0, 1]";
/// "any" when there are none.
inline std::string describe(const ParameterBounds& bounds) {
  const auto number = [](double x) {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, x).ptr;
    return std::string(text, end);
  };
  const bool lower = std::isfinite(bounds.lower), upper = std::isfinite(bounds.upper);
  if (lower && upper)
    return std::string("in ") + (bounds.lower_open ? "(" : "[") + number(bounds.lower) + ", " +
           number(bounds.upper) + (bounds.upper_open ? ")" : "]");
  if (lower) return (bounds.lower_open ? "> " : ">= ") + number(bounds.lower);
  if (upper) return (bounds.upper_open ? "< " : "<= ") + number(bounds.upper);
  return "any";
}

inline constexpr ParameterBounds kAnyValue{};
inline constexpr ParameterBounds kPositive{0.0, std::numeric_limits<double>::infinity(), true};
inline constexpr ParameterBounds kNonNegative{0.0, std::numeric_limits<double>::infinity()};

/// The default of a parameter that a case must give (NaN lies outside every bound: required()).
inline constexpr double kNoDefault = std::numeric_limits<double>::quiet_NaN();

/// What a parameter's value is: a real number (every EOS and strength parameter), an integer (a
/// seed: never a real, so 2.5 is refused rather than rounded), or one of a list of names (pair
/// damage's criterion).
enum class ParameterKind { real, integer, choice };

/// "Only when <key> = <value>": the parameter applies while the model's choice parameter key has
/// the name value (pair damage's failure_time only with evolution = "linear-time"); an empty key:
/// always.
struct ParameterCondition {
  std::string_view key;
  std::string_view value;

  constexpr bool always() const { return key.empty(); }
};

/// One parameter of a model.
struct ModelParameter {
  std::string_view key;   ///< under the model's prefix: "A" is "johnson_cook.A" in a case
  std::string_view unit;  ///< SI: "Pa", "1", "J/(kg K)"; "-" for a choice (a name)
  /// The value a material defined in a case starts from; an integer's as a double (exact for the
  /// small defaults), a choice's the index of its default name in choices.
  double default_value;
  ParameterBounds bounds;
  std::string_view doc;  ///< one line: what it is, and any constraint with another parameter
  ParameterKind kind = ParameterKind::real;
  /// A choice's names, in the order lists and docs show them (a NameTable's: core/name_table.hpp).
  std::span<const std::string_view> choices = {};
  ParameterCondition only_when = {};
  /// The material parameter ("johnson_cook.melt_temperature") whose value is the default where
  /// the material has it (Johnson-Cook failure takes its temperatures from a Johnson-Cook
  /// strength); empty: none.
  std::string_view default_from = {};

  /// A default outside the bounds (a shear modulus of 0, kNoDefault) means that a case must give
  /// the value (unless default_from supplies it).
  constexpr bool required() const { return !bounds.contains(default_value); }
};

/// A parameter of a model whose parameters are the double members of the struct P: the
/// descriptor's row and where the value goes.
template <class P>
struct ParameterRow {
  std::string_view key;
  std::string_view unit;
  double P::*member;
  ParameterBounds bounds;
  std::string_view doc;
};

/// The descriptor's parameter table of the rows, with the defaults of a default P.
template <class P, std::size_t N>
std::vector<ModelParameter> parameter_table(const ParameterRow<P> (&rows)[N]) {
  const P defaults{};
  std::vector<ModelParameter> table;
  for (const ParameterRow<P>& row : rows)
    table.push_back({row.key, row.unit, defaults.*row.member, row.bounds, row.doc});
  return table;
}

/// A P with values[k] in the member of rows[k] (values has one value per row), the others default.
template <class P, std::size_t N>
P parameters_from(const ParameterRow<P> (&rows)[N], std::span<const double> values) {
  P parameters{};
  for (std::size_t k = 0; k < N; ++k)
    parameters.*rows[k].member = values[k];
  return parameters;
}

/// A model of one family (an equation of state, a strength model): what the registry holds for it.
/// Context is what the factory takes besides the parameters (an EOS: the reference density).
template <class Model, class... Context>
struct ModelDescriptor {
  /// A parameter's value (every EOS and strength parameter is a real number).
  using Value = double;
  using Factory = std::shared_ptr<const Model> (*)(std::span<const double> values,
                                                   Context... context);

  ModelDescriptor(std::string_view name_, std::string_view prefix_, std::string_view source_,
                  std::vector<ModelParameter> parameters_, bool temperature_dependent_,
                  Factory make_)
      : name(name_),
        prefix(prefix_),
        source(source_),
        parameters(std::move(parameters_)),
        temperature_dependent(temperature_dependent_),
        make(make_) {
    for (const ModelParameter& parameter : parameters)
      qualified_names.push_back(std::string(prefix) + "." + std::string(parameter.key));
  }

  std::string_view name;    ///< the case's and the model's name(): "johnson-cook"
  std::string_view prefix;  ///< of its parameters in a case and a preset: "johnson_cook"
  std::string_view source;  ///< the model's reference
  std::vector<ModelParameter> parameters;
  /// Whether the model softens with the temperature from plastic work, which then needs a specific
  /// heat > 0 (strength models).
  bool temperature_dependent;
  /// The model of values (one per parameter, in their order); throws std::invalid_argument for a
  /// value its constructor refuses.
  Factory make;
  /// "prefix.key" of each parameter, as a case, a preset and `shard materials` name it.
  std::vector<std::string> qualified_names;

  /// The index of the parameter called key (without the prefix); nullopt when the model has none.
  std::optional<std::size_t> find(std::string_view key) const {
    for (std::size_t k = 0; k < parameters.size(); ++k)
      if (parameters[k].key == key) return k;
    return std::nullopt;
  }
  /// The default value of each parameter.
  std::vector<double> defaults() const {
    std::vector<double> values;
    for (const ModelParameter& parameter : parameters)
      values.push_back(parameter.default_value);
    return values;
  }
};

/// An equation of state; the factory takes the reference density rho0 (kg/m^3).
using EosDescriptor = ModelDescriptor<EquationOfState, double>;
/// A strength model.
using StrengthDescriptor = ModelDescriptor<StrengthModel>;

}  // namespace shard
