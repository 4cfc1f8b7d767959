#pragma once
// The description of a failure or damage model (Johnson-Cook failure, Grady-Kipp damage, pair
// damage): the same name, prefix, source and parameter rows (model_descriptor.hpp) as an EOS or a
// strength model, but with the parameters these models have besides real numbers (a seed is an
// integer, pair damage's criterion a choice of names, its failure_time a parameter only of
// evolution = "linear-time"), and a factory that sets the model on a Material, which holds it by
// value for the physics packages that read it. Each model's own file defines its descriptor
// (johnson_cook_failure.cpp: johnson_cook_failure_model()); the registry lists them
// (materials/model_registry.hpp, one shard_add_material_model(FAILURE|DAMAGE name) line each).
//
//   // grady_kipp_damage.cpp
//   constexpr ModelParameter kParameters[] = {
//       {"weibull_k", "1/m^3", kNoDefault, kPositive, "k of the Weibull flaws n = k eps^m"}, ...,
//       {"seed", "1", 1.0, kNonNegative, "of the flaws' draw", ParameterKind::integer}};
//   const FailureDescriptor& grady_kipp_damage_model() {
//     static const FailureDescriptor model{"grady-kipp", "grady_kipp", "Benz & Asphaug 1994",
//         {std::begin(kParameters), std::end(kParameters)}, "needs a solid with strength",
//         [](const ModelValues& v, Material& material) {
//           GradyKippParameters p;
//           p.weibull_k = v.real("weibull_k"); ... p.seed = v.integer("seed");
//           material.tensile_damage = p;
//         }};
//     return model;
//   }

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "shard/core/name_table.hpp"
#include "shard/materials/model_descriptor.hpp"

namespace shard {

struct Material;
class ModelValues;

/// A parameter's value: a real (ParameterKind::real), an integer (integer) or a name of the row's
/// choices (choice; the view points into the row's names, which live as long as the program).
using ParameterValue = std::variant<double, std::int64_t, std::string_view>;

/// A failure or damage model: what the registry holds for it.
struct FractureModelDescriptor {
  using Value = ParameterValue;
  /// Sets the model of the values on the material (material.failure, .tensile_damage or
  /// .pair_damage); throws std::invalid_argument for values the model refuses together (a melt
  /// temperature below the room temperature).
  using Factory = void (*)(const ModelValues& values, Material& material);

  /// Throws std::logic_error for rows that do not describe a model: a condition on a key that is
  /// not a choice of the model, or on a name it does not have; two rows of one key that can apply
  /// together or differ in kind or unit; a choice without names or with a default outside them.
  FractureModelDescriptor(std::string_view name_, std::string_view prefix_,
                          std::string_view source_, std::vector<ModelParameter> parameters_,
                          std::string_view needs_strength_, Factory factory);

  std::string_view name;    ///< the case's name: "grady-kipp" ([materials.failure] model)
  std::string_view prefix;  ///< of its parameters in the docs and `shard materials`: "grady_kipp"
  std::string_view source;  ///< the model's reference
  /// Its rows; a key may have several, one per value of a choice (pair damage's strength: > 0 for
  /// criterion = "stress", >= 0 for "tuler-butcher"), of which one applies at a time.
  std::vector<ModelParameter> parameters;
  /// Why the model needs a material with strength (a solid); empty when it does not.
  std::string_view needs_strength;
  /// "prefix.key" of each row.
  std::vector<std::string> qualified_names;

  /// Its keys, each once, in the order of the rows.
  std::vector<std::string_view> keys() const;
  /// The first row of key; nullopt when the model has none.
  std::optional<std::size_t> find(std::string_view key) const;
  /// The row of key that applies with these values (one per row); nullopt when none does.
  std::optional<std::size_t> find(std::string_view key,
                                  std::span<const ParameterValue> values) const;
  /// Whether row k applies with these values: its condition's choice has the condition's name.
  bool applies(std::size_t k, std::span<const ParameterValue> values) const;
  /// The default of each row (kNoDefault where a case must give the value).
  std::vector<ParameterValue> defaults() const;
  /// The choice parameters that conditions name, in the order of the rows (pair damage: criterion,
  /// evolution): what says which rows apply.
  std::vector<std::string_view> condition_keys() const;

  /// value as row k stores it: an integer for a real is taken as the real; a real for an integer
  /// (a seed of 2.5) is refused, as is a name a choice does not have; a choice's name is returned
  /// as the row's own view. Throws std::invalid_argument naming the model and the key. The bounds
  /// are checked by make.
  ParameterValue stored(std::size_t k, const ParameterValue& value) const;
  /// Checks every row that applies (kind and bounds: a value outside them is refused here, so the
  /// bounds are the model's whatever its factory checks) and sets the model on the material.
  /// Throws std::invalid_argument naming the model and the parameter.
  void make(std::span<const ParameterValue> values, Material& material) const;

 private:
  Factory factory_;
};

/// A model of [materials.failure] (model = "johnson-cook" or "grady-kipp"): the damage of a
/// particle. Its own type, so that a choice of it cannot stand in the damage's place.
struct FailureDescriptor : FractureModelDescriptor {
  using FractureModelDescriptor::FractureModelDescriptor;
};

/// A model of [materials.damage] (pair damage): the damage of the bonds between particles.
struct DamageDescriptor : FractureModelDescriptor {
  using FractureModelDescriptor::FractureModelDescriptor;
};

/// A model's values as its factory reads them: by key, from the row that applies, of the kind the
/// row has. Asking for a key that does not apply, or for another kind, is a defect of the factory
/// (std::logic_error).
class ModelValues {
 public:
  ModelValues(const FractureModelDescriptor& model, std::span<const ParameterValue> values)
      : model_(model), values_(values) {}

  /// Whether a row of key applies (pair damage's strain only with criterion = "strain").
  bool applies(std::string_view key) const { return model_.find(key, values_).has_value(); }
  double real(std::string_view key) const;
  std::int64_t integer(std::string_view key) const;
  std::string_view choice(std::string_view key) const;
  /// The choice's value of table for the name.
  template <class Enum, std::size_t N>
  Enum choice(std::string_view key, const NameTable<Enum, N>& table) const {
    return table.parse(choice(key), key);
  }

 private:
  const ParameterValue& value(std::string_view key, ParameterKind kind) const;

  const FractureModelDescriptor& model_;
  std::span<const ParameterValue> values_;
};

}  // namespace shard
