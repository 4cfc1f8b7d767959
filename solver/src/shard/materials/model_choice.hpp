#pragma once
// A material's choice of one model of a family with the values of its parameters: what a preset
// and a case's material hold for their EOS, their strength model and their failure and damage
// models, and nothing of the models they do not use.

#include <cstddef>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "shard/materials/fracture_model_descriptor.hpp"
#include "shard/materials/model_descriptor.hpp"

namespace shard {

template <class Descriptor>
struct ModelChoice {
  /// A parameter's value: a double (EOS, strength), a ParameterValue (failure, damage).
  using Value = typename Descriptor::Value;

  const Descriptor* model;    ///< a model of the registry (materials/model_registry.hpp)
  std::vector<Value> values;  ///< one per model->parameters entry, in their order

  /// The model with its default values.
  explicit ModelChoice(const Descriptor& descriptor)
      : model(&descriptor), values(descriptor.defaults()) {}
  /// The model with the given values by key (without the prefix), the others default. Throws
  /// std::invalid_argument for a key the model does not have.
  ModelChoice(const Descriptor& descriptor,
              std::initializer_list<std::pair<std::string_view, Value>> given)
      : ModelChoice(descriptor) {
    for (const auto& [key, value] : given)
      set(key, value);
  }

  /// The value of the parameter called key (of its row that applies, where a key has several);
  /// throws std::invalid_argument when the model has none.
  const Value& value(std::string_view key) const { return values[index(key)]; }
  /// Sets it; a failure or damage model refuses a value of another kind (a seed of 2.5) or a name
  /// its choice does not have (FractureModelDescriptor::stored), with std::invalid_argument.
  void set(std::string_view key, const Value& value) {
    const std::size_t k = index(key);
    if constexpr (std::is_base_of_v<FractureModelDescriptor, Descriptor>)
      values[k] = model->stored(k, value);
    else
      values[k] = value;
  }
  /// The model made of the values, with the context its family takes: an EOS's rho0; for a failure
  /// or damage model, the Material it is set on.
  template <class... Context>
  auto make(Context&&... context) const {
    return model->make(values, std::forward<Context>(context)...);
  }

 private:
  std::size_t index(std::string_view key) const {
    std::optional<std::size_t> k;
    if constexpr (std::is_base_of_v<FractureModelDescriptor, Descriptor>)
      k = model->find(key, values);
    else
      k = model->find(key);
    if (k) return *k;
    throw std::invalid_argument("model '" + std::string(model->name) + "' has no parameter '" +
                                std::string(key) + "'" +
                                (model->find(key) ? " with these choices" : ""));
  }
};

using EosChoice = ModelChoice<EosDescriptor>;
using StrengthChoice = ModelChoice<StrengthDescriptor>;
using FailureChoice = ModelChoice<FailureDescriptor>;
using DamageChoice = ModelChoice<DamageDescriptor>;

}  // namespace shard
