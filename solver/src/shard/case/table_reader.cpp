#include "shard/case/table_reader.hpp"

#include <charconv>

#include "shard/core/nearest_key.hpp"

namespace shard::case_reading {

std::string format_number(double x) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), x);
  return std::string(buffer.data(), result.ptr);
}

std::string in_quotes(std::string_view name) {
  std::string text(1, '\'');  // appended, not "'" + ...: GCC 12 warns falsely (-Wrestrict) on that
  text.append(name).push_back('\'');
  return text;
}

std::string list_of(Names names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += i + 1 == names.size() ? " or " : ", ";
    text += in_quotes(names[i]);
  }
  return text;
}

std::string suggestion(std::string_view name, Names known, std::string_view list_label) {
  if (const auto nearest = nearest_key(name, known)) {
    return "; did you mean " + in_quotes(*nearest) + "?";
  }
  return "; " + std::string(list_label) + ": " + list_of(known);
}

std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a floating-point number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

std::string indexed(std::string_view name, std::size_t index) {
  return std::string(name) + "[" + std::to_string(index) + "]";
}

/// An array of strings, each one of choices (what names them for messages).
std::vector<std::string> read_names(const TableReader& reader, std::string_view key, Names choices,
                                    std::string_view what) {
  const toml::node* node = reader.find(key);
  const auto* array = node->as_array();
  if (!array || array->empty()) {
    reader.fail_at(*node, key, "expected a non-empty array of " + std::string(what) + " names");
  }
  std::vector<std::string> names;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& entry = *array->get(i);
    const std::string entry_key = indexed(key, i);
    const auto* name = entry.as_string();
    if (!name) reader.fail_at(entry, entry_key, "expected a string, got " + type_name(entry));
    if (std::find(choices.begin(), choices.end(), name->get()) == choices.end()) {
      reader.fail_at(entry, entry_key,
                     "unknown " + std::string(what) + " " + in_quotes(name->get()) +
                         suggestion(name->get(), choices, "known"));
    }
    if (std::find(names.begin(), names.end(), name->get()) != names.end())
      reader.fail_at(entry, entry_key, "given twice");
    names.push_back(name->get());
  }
  return names;
}

}  // namespace shard::case_reading
