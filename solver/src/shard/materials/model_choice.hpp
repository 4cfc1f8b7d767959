#pragma once
// A material's choice of one model of a family with the values of its parameters: what a preset
// and a case's material hold for their EOS and their strength model, and nothing of the models
// they do not use.

#include <cstddef>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "shard/materials/model_descriptor.hpp"

namespace shard {

template <class Descriptor>
struct ModelChoice {
  const Descriptor* model;     ///< a model of the registry (materials/model_registry.hpp)
  std::vector<double> values;  ///< one per model->parameters entry, in their order

  /// The model with its default values.
  explicit ModelChoice(const Descriptor& descriptor)
      : model(&descriptor), values(descriptor.defaults()) {}
  /// The model with the given values by key (without the prefix), the others default. Throws
  /// std::invalid_argument for a key the model does not have.
  ModelChoice(const Descriptor& descriptor,
              std::initializer_list<std::pair<std::string_view, double>> given)
      : ModelChoice(descriptor) {
    for (const auto& [key, value] : given)
      set(key, value);
  }

  /// The value of the parameter called key; throws std::invalid_argument when the model has none.
  double value(std::string_view key) const { return values[index(key)]; }
  void set(std::string_view key, double value) { values[index(key)] = value; }
  /// The model made of the values (with the context its family takes: an EOS's rho0).
  template <class... Context>
  auto make(Context... context) const {
    return model->make(values, context...);
  }

 private:
  std::size_t index(std::string_view key) const {
    if (const auto k = model->find(key)) return *k;
    throw std::invalid_argument("model '" + std::string(model->name) + "' has no parameter '" +
                                std::string(key) + "'");
  }
};

using EosChoice = ModelChoice<EosDescriptor>;
using StrengthChoice = ModelChoice<StrengthDescriptor>;

}  // namespace shard
