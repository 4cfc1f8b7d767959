#include "materials_command.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <string_view>
#include <variant>

#include "shard/materials/fracture_model_descriptor.hpp"
#include "shard/materials/material_library.hpp"
#include "shard/materials/model_registry.hpp"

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

/// A parameter's value as the listings write it: a number as %.6g, an integer, a choice's name.
std::string format_value(const ParameterValue& value) {
  if (const auto* real = std::get_if<double>(&value)) return format_value(*real);
  if (const auto* integer = std::get_if<std::int64_t>(&value)) return std::to_string(*integer);
  return std::string(std::get<std::string_view>(value));
}

/// What row k of the model starts from: its default, the material parameter it takes it from
/// (Johnson-Cook failure's temperatures), or "required".
std::string default_text(const FractureModelDescriptor& model, std::size_t k) {
  const ModelParameter& row = model.parameters[k];
  if (!row.default_from.empty()) return std::string(row.default_from);
  if (row.required()) return "required";
  return format_value(model.defaults()[k]);
}

/// The values row takes: its bounds, "integer >= 0", or its names.
std::string allowed_text(const ModelParameter& row) {
  switch (row.kind) {
    case ParameterKind::real:
      return describe(row.bounds);
    case ParameterKind::integer:
      return "integer " + describe(row.bounds);
    case ParameterKind::choice: {
      std::string names;
      for (const std::string_view name : row.choices)
        names.append(names.empty() ? "" : ", ").append(name);
      return names;
    }
  }
  return "";
}

/// Each model of a family with its parameters, as a case writes them in the family's table: key,
/// default, [unit], the values it takes and the choice it applies with.
template <class Descriptor>
void print_fracture_models(std::string_view title, std::span<const Descriptor* const> models,
                           std::ostream& out) {
  out << "\n" << title << ":\n";
  for (const Descriptor* model : models) {
    out << "  " << model->name << ": " << model->source << "\n";
    std::size_t key_width = 0, default_width = 0, unit_width = 0, allowed_width = 0;
    for (std::size_t k = 0; k < model->parameters.size(); ++k) {
      const ModelParameter& row = model->parameters[k];
      key_width = std::max(key_width, row.key.size());
      default_width = std::max(default_width, default_text(*model, k).size());
      unit_width = std::max(unit_width, row.unit.size() + 2);
      allowed_width = std::max(allowed_width, allowed_text(row).size());
    }
    for (std::size_t k = 0; k < model->parameters.size(); ++k) {
      const ModelParameter& row = model->parameters[k];
      // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "[" + string&&.
      std::string unit(1, '[');
      unit.append(row.unit).push_back(']');
      std::string line("    ");
      line.append(padded(row.key, key_width))
          .append(" = ")
          .append(padded(default_text(*model, k), default_width))
          .append("  ")
          .append(padded(unit, unit_width))
          .append("  ")
          .append(padded(allowed_text(row), allowed_width));
      if (!row.only_when.always()) {
        line +=
            "  with " + std::string(row.only_when.key) + " = " + std::string(row.only_when.value);
      }
      if (!row.default_from.empty() && row.required()) line += "  required without it";
      line.erase(line.find_last_not_of(' ') + 1);
      out << line << "\n";
    }
  }
}

/// The preset's failure or damage model, if it has one, with the values of the rows that apply.
template <class Choice>
void print_fracture_choice(std::string_view family, const std::optional<Choice>& choice,
                           std::ostream& out) {
  if (!choice) return;
  out << "\n" << family << ": " << choice->model->name << "\n";
  for (std::size_t k = 0; k < choice->values.size(); ++k) {
    if (!choice->model->applies(k, choice->values)) continue;
    const ModelParameter& row = choice->model->parameters[k];
    out << "  " << choice->model->qualified_names[k] << " = " << format_value(choice->values[k])
        << " [" << row.unit << "]\n";
  }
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
  print_fracture_models("failure models, [materials.failure] with model = NAME", failure_models(),
                        out);
  print_fracture_models("damage models, [materials.damage]", damage_models(), out);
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
  print_fracture_choice("failure", preset.failure, out);
  print_fracture_choice("damage", preset.damage, out);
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
