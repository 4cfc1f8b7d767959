#pragma once
// The registry of material models: every equation of state, strength model, failure model
// ([materials.failure]) and damage model ([materials.damage]) the solver knows, each described by
// its own source (model_descriptor.hpp, fracture_model_descriptor.hpp: name.cpp defines
// name_model()) and listed by one line shard_add_material_model(EOS|STRENGTH|FAILURE|DAMAGE name)
// in materials/CMakeLists.txt, which generates the lists below in the order of those lines (the
// order of the reader's lists and messages). The case reader, the material library, `shard
// materials`, the docs' tests and the GUI's forms read it.
//
//   for (const StrengthDescriptor* model : strength_models())
//     for (const ModelParameter& p : model->parameters)
//       form.add(std::string(model->prefix) + "." + std::string(p.key), p.unit, p.default_value,
//                p.bounds, p.doc);

#include <span>
#include <string_view>
#include <vector>

#include "shard/materials/fracture_model_descriptor.hpp"
#include "shard/materials/model_descriptor.hpp"

namespace shard {

/// Every equation of state, in the order of materials/CMakeLists.txt.
std::span<const EosDescriptor* const> eos_models();
/// Every strength model, in the order of materials/CMakeLists.txt.
std::span<const StrengthDescriptor* const> strength_models();

/// Every failure model (Johnson-Cook failure, Grady-Kipp), in the order of
/// materials/CMakeLists.txt.
std::span<const FailureDescriptor* const> failure_models();
/// Every damage model (pair damage), in the order of materials/CMakeLists.txt.
std::span<const DamageDescriptor* const> damage_models();

/// The model called name (its case spelling, "mie-gruneisen"); nullptr when none is.
const EosDescriptor* find_eos_model(std::string_view name);
const StrengthDescriptor* find_strength_model(std::string_view name);
const FailureDescriptor* find_failure_model(std::string_view name);
const DamageDescriptor* find_damage_model(std::string_view name);

/// The names, in the registry's order (the reader's choices and its "did you mean").
std::vector<std::string_view> eos_model_names();
std::vector<std::string_view> strength_model_names();
std::vector<std::string_view> failure_model_names();
std::vector<std::string_view> damage_model_names();

}  // namespace shard
