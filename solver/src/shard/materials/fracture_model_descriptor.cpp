#include "shard/materials/fracture_model_descriptor.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace shard {
namespace {

std::string text_of(const ParameterValue& value) {
  if (const auto* real = std::get_if<double>(&value)) {
    char text[32];
    return std::string(text, std::to_chars(text, text + sizeof text, *real).ptr);
  }
  if (const auto* integer = std::get_if<std::int64_t>(&value)) return std::to_string(*integer);
  // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "'" + string&&.
  std::string text(1, '\'');
  text.append(std::get<std::string_view>(value)).push_back('\'');
  return text;
}

std::string_view kind_name(ParameterKind kind) {
  switch (kind) {
    case ParameterKind::real:
      return "a real number";
    case ParameterKind::integer:
      return "an integer";
    case ParameterKind::choice:
      return "a name";
  }
  return "?";
}

}  // namespace

FractureModelDescriptor::FractureModelDescriptor(std::string_view name_, std::string_view prefix_,
                                                 std::string_view source_,
                                                 std::vector<ModelParameter> parameters_,
                                                 std::string_view needs_strength_, Factory factory)
    : name(name_),
      prefix(prefix_),
      source(source_),
      parameters(std::move(parameters_)),
      needs_strength(needs_strength_),
      factory_(factory) {
  const auto defect = [&](const ModelParameter& row, const std::string& problem) {
    throw std::logic_error("the descriptor of '" + std::string(name) + "', row '" +
                           std::string(row.key) + "': " + problem);
  };
  for (const ModelParameter& row : parameters) {
    qualified_names.push_back(std::string(prefix) + "." + std::string(row.key));
    if (row.kind == ParameterKind::choice) {
      if (row.choices.empty()) defect(row, "a choice without names");
      if (!(row.default_value >= 0.0 &&
            row.default_value < static_cast<double>(row.choices.size())) ||
          row.default_value != static_cast<double>(static_cast<std::size_t>(row.default_value)))
        defect(row, "the default is not the index of one of its names");
    }
    if (row.only_when.always()) continue;
    const auto condition = find(row.only_when.key);
    if (!condition || parameters[*condition].kind != ParameterKind::choice ||
        !parameters[*condition].only_when.always())
      defect(row, "its condition's key is not an unconditional choice of the model");
    const auto& names = parameters[*condition].choices;
    if (std::find(names.begin(), names.end(), row.only_when.value) == names.end())
      defect(row, "its condition's name is not one of the choice's");
  }
  for (std::size_t a = 0; a < parameters.size(); ++a) {
    for (std::size_t b = a + 1; b < parameters.size(); ++b) {
      const ModelParameter &first = parameters[a], &second = parameters[b];
      if (first.key != second.key) continue;
      const bool exclusive = !first.only_when.always() &&
                             first.only_when.key == second.only_when.key &&
                             first.only_when.value != second.only_when.value;
      if (!exclusive || first.kind != second.kind || first.unit != second.unit)
        defect(second,
               "two rows of one key must apply to different names of one choice, with one "
               "kind and unit");
    }
  }
}

std::vector<std::string_view> FractureModelDescriptor::keys() const {
  std::vector<std::string_view> out;
  for (const ModelParameter& row : parameters)
    if (std::find(out.begin(), out.end(), row.key) == out.end()) out.push_back(row.key);
  return out;
}

std::optional<std::size_t> FractureModelDescriptor::find(std::string_view key) const {
  for (std::size_t k = 0; k < parameters.size(); ++k)
    if (parameters[k].key == key) return k;
  return std::nullopt;
}

std::optional<std::size_t> FractureModelDescriptor::find(
    std::string_view key, std::span<const ParameterValue> values) const {
  for (std::size_t k = 0; k < parameters.size(); ++k)
    if (parameters[k].key == key && applies(k, values)) return k;
  return std::nullopt;
}

bool FractureModelDescriptor::applies(std::size_t k, std::span<const ParameterValue> values) const {
  const ParameterCondition& condition = parameters[k].only_when;
  if (condition.always()) return true;
  const std::size_t choice = *find(condition.key);  // the constructor checked it is a choice
  const auto* name = std::get_if<std::string_view>(&values[choice]);
  return name && *name == condition.value;
}

std::vector<ParameterValue> FractureModelDescriptor::defaults() const {
  std::vector<ParameterValue> values;
  for (const ModelParameter& row : parameters) {
    switch (row.kind) {
      case ParameterKind::real:
        values.emplace_back(row.default_value);
        break;
      case ParameterKind::integer:
        values.emplace_back(static_cast<std::int64_t>(row.default_value));
        break;
      case ParameterKind::choice:
        values.emplace_back(row.choices[static_cast<std::size_t>(row.default_value)]);
        break;
    }
  }
  return values;
}

std::vector<std::string_view> FractureModelDescriptor::condition_keys() const {
  std::vector<std::string_view> out;
  for (const ModelParameter& row : parameters) {
    if (row.only_when.always()) continue;
    if (std::find(out.begin(), out.end(), row.only_when.key) == out.end())
      out.push_back(row.only_when.key);
  }
  std::stable_sort(out.begin(), out.end(),
                   [&](std::string_view a, std::string_view b) { return *find(a) < *find(b); });
  return out;
}

ParameterValue FractureModelDescriptor::stored(std::size_t k, const ParameterValue& value) const {
  const ModelParameter& row = parameters[k];
  const auto refuse = [&](const std::string& problem) {
    throw std::invalid_argument(std::string(name) + ": " + std::string(row.key) + " " + problem);
  };
  switch (row.kind) {
    case ParameterKind::real:
      if (const auto* integer = std::get_if<std::int64_t>(&value))
        return static_cast<double>(*integer);
      if (!std::holds_alternative<double>(value))
        refuse("must be a real number (got " + text_of(value) + ")");
      return value;
    case ParameterKind::integer:
      if (!std::holds_alternative<std::int64_t>(value))
        refuse("must be an integer (got " + text_of(value) + ")");
      return value;
    case ParameterKind::choice: {
      const auto* given = std::get_if<std::string_view>(&value);
      if (given) {
        for (const std::string_view choice : row.choices)
          if (choice == *given) return choice;
      }
      std::string names;
      for (const std::string_view choice : row.choices)
        names.append(names.empty() ? "" : ", ").append(text_of(choice));
      refuse("must be one of " + names + " (got " + text_of(value) + ")");
    }
  }
  return value;
}

void FractureModelDescriptor::make(std::span<const ParameterValue> values,
                                   Material& material) const {
  if (values.size() != parameters.size())
    throw std::invalid_argument(std::string(name) + ": " + std::to_string(values.size()) +
                                " values for " + std::to_string(parameters.size()) + " parameters");
  std::vector<ParameterValue> checked(values.begin(), values.end());
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    if (!applies(k, checked)) continue;
    const ModelParameter& row = parameters[k];
    checked[k] = stored(k, values[k]);
    if (row.kind == ParameterKind::choice) continue;
    const double x = row.kind == ParameterKind::real
                         ? std::get<double>(checked[k])
                         : static_cast<double>(std::get<std::int64_t>(checked[k]));
    const auto refuse = [&](const std::string& problem) {
      throw std::invalid_argument(std::string(name) + ": " + std::string(row.key) + " " + problem);
    };
    if (std::isnan(x)) refuse("has no value (a case must give it)");
    if (!std::isfinite(x)) refuse("must be a finite number");
    if (!row.bounds.contains(x))
      refuse("must be " + describe(row.bounds) + " (got " + text_of(checked[k]) + ")");
  }
  factory_(ModelValues(*this, checked), material);
}

const ParameterValue& ModelValues::value(std::string_view key, ParameterKind kind) const {
  const auto k = model_.find(key, values_);
  if (!k || model_.parameters[*k].kind != kind)
    throw std::logic_error("the factory of '" + std::string(model_.name) + "' reads '" +
                           std::string(key) + "' as " + std::string(kind_name(kind)) +
                           ", which no row that applies is");
  return values_[*k];
}

double ModelValues::real(std::string_view key) const {
  return std::get<double>(value(key, ParameterKind::real));
}

std::int64_t ModelValues::integer(std::string_view key) const {
  return std::get<std::int64_t>(value(key, ParameterKind::integer));
}

std::string_view ModelValues::choice(std::string_view key) const {
  return std::get<std::string_view>(value(key, ParameterKind::choice));
}

}  // namespace shard
