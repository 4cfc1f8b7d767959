#include "materials_command.hpp"

#include <algorithm>
#include <cstdio>
#include <string_view>

#include "shard/materials/material_library.hpp"

namespace shard::cli {
namespace {

/// A number as %.6g: the precision the sources give.
std::string format_value(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

std::string padded(std::string_view text, std::size_t width) {
  std::string out(text);
  if (out.size() < width) out.append(width - out.size(), ' ');
  return out;
}

void print_list(std::ostream& out) {
  std::size_t width = 0;
  for (const MaterialPreset& preset : material_presets())
    width = std::max(width, preset.name.size());
  out << padded("preset", width) << "  " << padded("eos", 13) << "  " << padded("strength", 16)
      << "  " << padded("rho0 [kg/m^3]", 13) << "  description\n";
  for (const MaterialPreset& preset : material_presets()) {
    out << padded(preset.name, width) << "  " << padded(preset.eos.model->name, 13) << "  "
        << padded(preset.strength.model->name, 16) << "  "
        << padded(format_value(preset.density), 13) << "  " << preset.description << "\n";
  }
  out << "\n'shard materials NAME' lists a preset's parameters; a case names one with\n"
         "preset = \"NAME\" and overrides single values in [materials.parameters].\n";
}

void print_preset(const MaterialPreset& preset, std::ostream& out) {
  out << preset.name << ": " << preset.description << "\n"
      << "eos: " << preset.eos.model->name << ", strength: " << preset.strength.model->name
      << "\n\n";
  const auto names = material_parameter_names(preset);
  std::size_t width = 0;
  for (const std::string_view name : names)
    width = std::max(width, name.size());
  for (const std::string_view name : names) {
    out << "  " << padded(name, width) << " = "
        << padded(format_value(material_parameter(preset, name)), 12) << " ["
        << material_parameter_unit(preset, name) << "]\n";
  }
  out << "\nsources:\n"
      << "  density, temperature, heat: " << preset.sources.density << "\n"
      << "  equation of state: " << preset.sources.eos << "\n"
      << "  strength: " << preset.sources.strength << "\n";
}

}  // namespace

void print_materials(const std::optional<std::string>& name, std::ostream& out) {
  if (!name) {
    print_list(out);
    return;
  }
  print_preset(find_material_preset(*name), out);
}

}  // namespace shard::cli
