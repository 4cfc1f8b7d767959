#pragma once
// `shard materials [NAME]`: lists the material library's presets (name, EOS, strength model,
// density, description) and the failure and damage models a case gives in [materials.failure] and
// [materials.damage] (each parameter with its default, SI unit, allowed values and the choice it
// applies with), or, given a name, every parameter of that preset with its value, SI unit and the
// sources of its numbers, in the form a case's [materials.parameters] table overrides.

#include <optional>
#include <ostream>
#include <string>

namespace shard::cli {

/// Prints the list, or the preset called *name; throws std::invalid_argument for an unknown name
/// (naming the nearest preset).
void print_materials(const std::optional<std::string>& name, std::ostream& out);

}  // namespace shard::cli
