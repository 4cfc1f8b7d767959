// docs/materials.md against the registry and the library: each preset's table lists its
// parameters in the order, with the values (%.6g, as `shard materials` prints them) and the units
// of material_library.hpp, and the models' parameter tables (EOS, strength, failure and damage)
// name registered parameters with their units, every registered parameter once. A preset or a model
// changed without its table fails here.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "shard/materials/material_library.hpp"
#include "shard/materials/model_registry.hpp"

namespace shard {
namespace {

std::vector<std::string> doc_lines() {
  const char* root = std::getenv("SHARD_SOURCE_DIR");
  if (root == nullptr) root = SHARD_DEFAULT_SOURCE_DIR;  // set by shard_add_test
  std::ifstream in(std::filesystem::path(root) / "docs" / "materials.md");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  return lines;
}

// The cells of a table row "| a | b | c |", trimmed.
std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::size_t start = 1;
  for (std::size_t bar = row.find('|', start); bar != std::string::npos;
       start = bar + 1, bar = row.find('|', start)) {
    std::string cell = row.substr(start, bar - start);
    cell.erase(0, cell.find_first_not_of(' '));
    cell.erase(cell.find_last_not_of(' ') + 1);
    out.push_back(cell);
  }
  return out;
}

// The names in backquotes of a cell: "`jwl.A`, `jwl.B`" -> jwl.A, jwl.B.
std::vector<std::string> quoted(const std::string& cell) {
  std::vector<std::string> out;
  for (std::size_t open = cell.find('`'); open != std::string::npos; open = cell.find('`', open)) {
    const std::size_t close = cell.find('`', open + 1);
    out.push_back(cell.substr(open + 1, close - open - 1));
    open = close + 1;
  }
  return out;
}

std::string format_value(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

// The parameter rows of the preset tables: preset name -> rows (parameter, value, unit).
std::map<std::string, std::vector<std::vector<std::string>>> preset_tables() {
  std::map<std::string, std::vector<std::vector<std::string>>> tables;
  std::string preset;
  bool in_table = false;
  for (const std::string& line : doc_lines()) {
    if (line.starts_with("### `")) {
      preset = quoted(line).at(0);
      in_table = false;
    } else if (!preset.empty() && line.starts_with("| parameter | value | unit |")) {
      in_table = true;
    } else if (in_table && line.starts_with("| `")) {
      tables[preset].push_back(cells(line));
    } else if (in_table && !line.starts_with("|")) {
      in_table = false;
    }
  }
  return tables;
}

TEST(MaterialsDoc, EachPresetsTableIsTheLibrarys) {
  const auto tables = preset_tables();
  for (const MaterialPreset& preset : material_presets()) {
    SCOPED_TRACE(preset.name);
    const auto table = tables.find(preset.name);
    ASSERT_NE(table, tables.end()) << "docs/materials.md has no table of the preset";
    const auto names = material_parameter_names(preset);
    ASSERT_EQ(table->second.size(), names.size());
    for (std::size_t k = 0; k < names.size(); ++k) {
      const auto& row = table->second[k];
      ASSERT_GE(row.size(), 3u);
      EXPECT_EQ(quoted(row[0]).at(0), names[k]);
      EXPECT_EQ(row[1], format_value(material_parameter(preset, names[k]))) << names[k];
      EXPECT_EQ(row[2], material_parameter_unit(preset, names[k])) << names[k];
    }
  }
}

TEST(MaterialsDoc, ModelParameterTablesNameRegisteredParameters) {
  std::map<std::string, std::string_view> units;
  const auto add = [&](const auto& model) {
    for (std::size_t k = 0; k < model.parameters.size(); ++k)
      units[model.qualified_names[k]] = model.parameters[k].unit;
  };
  for (const EosDescriptor* model : eos_models())
    add(*model);
  for (const StrengthDescriptor* model : strength_models())
    add(*model);
  for (const FailureDescriptor* model : failure_models())
    add(*model);
  for (const DamageDescriptor* model : damage_models())
    add(*model);
  bool in_table = false;
  int rows = 0;
  std::map<std::string, int> documented;
  for (const std::string& line : doc_lines()) {
    if (line.starts_with("| parameter | unit | meaning |")) {
      in_table = true;
    } else if (in_table && line.starts_with("| `")) {
      const auto row = cells(line);
      for (const std::string& name : quoted(row.at(0))) {
        ++rows;
        ++documented[name];
        const auto unit = units.find(name);
        ASSERT_NE(unit, units.end()) << name << " is not a registered parameter";
        EXPECT_EQ(row.at(1), unit->second) << name;
      }
    } else if (in_table && !line.starts_with("|")) {
      in_table = false;
    }
  }
  EXPECT_GT(rows, 0) << "no model parameter table found";
  // Every registered parameter has its row, once: a model added without its docs fails here.
  for (const auto& [name, unit] : units)
    EXPECT_EQ(documented[name], 1) << name << " is not in one model parameter table";
}

}  // namespace
}  // namespace shard
