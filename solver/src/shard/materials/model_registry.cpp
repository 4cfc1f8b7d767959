#include "shard/materials/model_registry.hpp"

namespace shard {
namespace {

template <class Descriptor>
const Descriptor* find_model(std::span<const Descriptor* const> models, std::string_view name) {
  for (const Descriptor* model : models)
    if (model->name == name) return model;
  return nullptr;
}

template <class Descriptor>
std::vector<std::string_view> names_of(std::span<const Descriptor* const> models) {
  std::vector<std::string_view> names;
  for (const Descriptor* model : models)
    names.push_back(model->name);
  return names;
}

}  // namespace

const EosDescriptor* find_eos_model(std::string_view name) {
  return find_model(eos_models(), name);
}

const StrengthDescriptor* find_strength_model(std::string_view name) {
  return find_model(strength_models(), name);
}

const FailureDescriptor* find_failure_model(std::string_view name) {
  return find_model(failure_models(), name);
}

const DamageDescriptor* find_damage_model(std::string_view name) {
  return find_model(damage_models(), name);
}

std::vector<std::string_view> eos_model_names() {
  return names_of(eos_models());
}

std::vector<std::string_view> strength_model_names() {
  return names_of(strength_models());
}

std::vector<std::string_view> failure_model_names() {
  return names_of(failure_models());
}

std::vector<std::string_view> damage_model_names() {
  return names_of(damage_models());
}

}  // namespace shard
