#pragma once
// Internal to the case reader: reads one TOML table by the keys it knows, each value checked for
// type and range, every complaint located (file:line:column: key: problem), and the wording the
// messages share. The section readers (case_reader.cpp, shape_reader.cpp, material_reader.cpp)
// build on it; nothing outside src/shard/case includes it.

#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "shard/case/case_error.hpp"
#include "shard/case/case_spec.hpp"
#include "shard/core/name_table.hpp"

namespace shard::case_reading {

using Names = std::span<const std::string_view>;

/// The shortest decimal text that reads back as x ("0.0025", "-1", "1e-20").
std::string format_number(double x);
/// 'name', as names appear in messages.
std::string in_quotes(std::string_view name);
/// "'a'", "'a' or 'b'", "'a', 'b' or 'c'".
std::string list_of(Names names);
/// The names of values in table, as list_of writes them ("'lattice' or 'hcp'").
template <class Enum, std::size_t N>
std::string list_of(std::span<const Enum> values, const NameTable<Enum, N>& table) {
  std::vector<std::string_view> names;
  for (const Enum value : values)
    names.push_back(table.name(value));
  return list_of(Names(names));
}
/// "; did you mean 'x'?" when a name is close to name, else "; known: ..." listing them all.
std::string suggestion(std::string_view name, Names known, std::string_view list_label);
/// What a TOML value is, for "expected X, got Y".
std::string type_name(const toml::node& node);
/// "name[index]", the path of an entry of an array of tables.
std::string indexed(std::string_view name, std::size_t index);

/// The interval a number must lie in, and how a message says so.
struct Allowed {
  double lower = -std::numeric_limits<double>::infinity();
  bool lower_open = false;
  double upper = std::numeric_limits<double>::infinity();
  bool upper_open = false;

  bool contains(double x) const {
    return (lower_open ? x > lower : x >= lower) && (upper_open ? x < upper : x <= upper);
  }
  /// "> 0", ">= 0" or "in (0, 1]".
  std::string describe() const {
    if (upper == std::numeric_limits<double>::infinity()) {
      return (lower_open ? "> " : ">= ") + format_number(lower);
    }
    return std::string("in ") + (lower_open ? "(" : "[") + format_number(lower) + ", " +
           format_number(upper) + (upper_open ? ")" : "]");
  }
};

inline constexpr Allowed any_number{};
inline constexpr Allowed positive{0.0, true};
inline constexpr Allowed non_negative{0.0, false};
inline constexpr Allowed above_one{1.0, true};
inline constexpr Allowed courant_number{0.0, true, 1.0, false};

/// Whether a string value may be empty.
enum class Text { any, non_empty };

/// Reads one TOML table by the keys it knows, each value checked for type and range, and locates
/// every complaint. Construction refuses any key the table does not know, so that a misspelt key is
/// reported as such rather than as the missing value it was meant to give.
class TableReader {
 public:
  /// path: the table's dotted path for messages ("" for the document, "bodies[1]", ...).
  TableReader(const toml::table& table, std::string path, Names known,
              const std::filesystem::path& file)
      : table_(table), path_(std::move(path)), file_(file) {
    refuse_unknown_keys(known);
  }

  const std::filesystem::path& file() const { return file_; }
  /// Where the table starts: its [header], its '{', or its first dotted key.
  SourcePosition position() const {
    return {file_, static_cast<int>(table_.source().begin.line),
            static_cast<int>(table_.source().begin.column)};
  }
  /// The dotted path of key in this table ("bodies[1].density").
  std::string path_of(std::string_view key) const {
    return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  }
  const toml::node* find(std::string_view key) const { return table_.get(key); }

  // Each read sets out and returns true when key is present, leaves out (the default) alone and
  // returns false when it is not, and throws when the value has the wrong type or range.

  bool read(std::string_view key, double& out, Allowed allowed = any_number) const {
    const toml::node* node = find(key);
    if (!node) return false;
    out = number(*node, key, allowed);
    return true;
  }
  bool read(std::string_view key, std::optional<double>& out, Allowed allowed = any_number) const {
    const toml::node* node = find(key);
    if (!node) return false;
    out = number(*node, key, allowed);
    return true;
  }
  bool read(std::string_view key, long& out, long lower = std::numeric_limits<long>::min()) const {
    const toml::node* node = find(key);
    if (!node) return false;
    const auto* integer = node->as_integer();
    if (!integer) fail_at(*node, key, "expected an integer, got " + type_name(*node));
    if (integer->get() < lower) {
      fail_at(
          *node, key,
          "must be >= " + std::to_string(lower) + " (got " + std::to_string(integer->get()) + ")");
    }
    out = static_cast<long>(integer->get());
    return true;
  }
  bool read(std::string_view key, bool& out) const {
    const toml::node* node = find(key);
    if (!node) return false;
    const auto* boolean = node->as_boolean();
    if (!boolean) {
      fail_at(*node, key, "expected a boolean (true or false), got " + type_name(*node));
    }
    out = boolean->get();
    return true;
  }
  bool read(std::string_view key, std::string& out, Text rule = Text::non_empty) const {
    const toml::node* node = find(key);
    if (!node) return false;
    const auto* string = node->as_string();
    if (!string) fail_at(*node, key, "expected a string, got " + type_name(*node));
    if (rule == Text::non_empty && string->get().empty()) fail_at(*node, key, "must not be empty");
    out = string->get();
    return true;
  }
  /// A string that must be one of choices; what names the choice for the message ("kernel").
  bool read(std::string_view key, std::string& out, Names choices, std::string_view what) const {
    std::string name;
    if (!read(key, name)) return false;
    if (std::find(choices.begin(), choices.end(), name) == choices.end()) {
      fail_at(*find(key), key,
              "unknown " + std::string(what) + " " + in_quotes(name) +
                  suggestion(name, choices, "known"));
    }
    out = name;
    return true;
  }
  /// A string that must name a value of table, and (when allowed is given) one of the names in
  /// allowed; what names the choice for the message ("kernel"), which offers the nearest name.
  template <class Enum, std::size_t N>
  bool read(std::string_view key, Enum& out, const NameTable<Enum, N>& table, std::string_view what,
            std::optional<Names> allowed = std::nullopt) const {
    std::string name;
    if (!read(key, name, allowed.value_or(table.names()), what)) return false;
    out = *table.find(name);
    return true;
  }
  /// A vector of exactly dimension numbers; the unused trailing entries of out are set to 0.
  bool read(std::string_view key, std::array<double, 3>& out, int dimension) const {
    const toml::node* node = find(key);
    if (!node) return false;
    const auto* array = node->as_array();
    const std::string numbers =
        std::to_string(dimension) + (dimension == 1 ? " number" : " numbers");
    if (!array) {
      fail_at(*node, key, "expected an array of " + numbers + ", got " + type_name(*node));
    }
    if (array->size() != static_cast<std::size_t>(dimension)) {
      fail_at(*node, key,
              "expected " + numbers + ", one per dimension (run.dimension = " +
                  std::to_string(dimension) + "), got " + std::to_string(array->size()));
    }
    std::array<double, 3> vector{0.0, 0.0, 0.0};
    for (int d = 0; d < dimension; ++d) {
      vector[d] =
          number(*array->get(d), std::string(key) + "[" + std::to_string(d) + "]", any_number);
    }
    out = vector;
    return true;
  }
  /// A sub-table (a [header] table, an inline table or dotted keys); nullptr when absent.
  const toml::table* read_table(std::string_view key) const {
    const toml::node* node = find(key);
    if (!node) return nullptr;
    const auto* table = node->as_table();
    if (!table) fail_at(*node, key, "expected a table, got " + type_name(*node));
    return table;
  }
  /// An array of tables ([[key]] entries or an inline array of inline tables); nullptr if absent.
  const toml::array* read_array_of_tables(std::string_view key) const {
    const toml::node* node = find(key);
    if (!node) return nullptr;
    const auto* array = node->as_array();
    const std::string expected = "expected an array of tables ([[" + std::string(key) + "]])";
    if (!array) fail_at(*node, key, expected + ", got " + type_name(*node));
    for (std::size_t i = 0; i < array->size(); ++i) {
      const toml::node& entry = *array->get(i);
      if (!entry.is_table()) {
        fail_at(entry, std::string(key) + "[" + std::to_string(i) + "]",
                expected + ", got " + type_name(entry) + " in it");
      }
    }
    return array;
  }
  /// Reads a value that must be present: as read, but a missing key throws.
  template <class... Args>
  void read_required(std::string_view key, Args&&... args) const {
    if (!read(key, std::forward<Args>(args)...)) fail_missing(key);
  }

  /// Throws for a key this table lacks, located at the table.
  [[noreturn]] void fail_missing(std::string_view key,
                                 const std::string& problem = "missing required value") const {
    fail(table_.source(), path_of(key), problem);
  }
  /// Throws for the table as a whole, located at it.
  [[noreturn]] void fail_here(const std::string& problem) const {
    fail(table_.source(), path_, problem);
  }
  /// Throws for the value node of key (key may carry an index, "min[1]").
  [[noreturn]] void fail_at(const toml::node& node, std::string_view key,
                            const std::string& problem) const {
    fail(node.source(), path_of(key), problem);
  }

  /// The number at node (an array entry, say), located at key: finite and in allowed; integers
  /// are taken as floats.
  double number(const toml::node& node, std::string_view key, Allowed allowed) const {
    double value = 0.0;
    if (const auto* floating = node.as_floating_point()) {
      value = floating->get();
    } else if (const auto* integer = node.as_integer()) {
      value = static_cast<double>(integer->get());
    } else {
      fail_at(node, key, "expected a number, got " + type_name(node));
    }
    if (!std::isfinite(value)) fail_at(node, key, "must be a finite number");
    if (!allowed.contains(value)) {
      fail_at(node, key, "must be " + allowed.describe() + " (got " + format_number(value) + ")");
    }
    return value;
  }

 private:
  [[noreturn]] void fail(const toml::source_region& where, std::string key,
                         const std::string& problem) const {
    throw CaseError(file_, static_cast<int>(where.begin.line), static_cast<int>(where.begin.column),
                    std::move(key), problem);
  }

  /// Refuses the first (in the file) key not in known, suggesting the nearest known key.
  void refuse_unknown_keys(Names known) const {
    const toml::key* first_unknown = nullptr;
    for (const auto& [key, value] : table_) {
      if (std::find(known.begin(), known.end(), key.str()) != known.end()) continue;
      const auto before = [](const toml::source_position& a, const toml::source_position& b) {
        return a.line < b.line || (a.line == b.line && a.column < b.column);
      };
      if (!first_unknown || before(key.source().begin, first_unknown->source().begin)) {
        first_unknown = &key;
      }
    }
    if (first_unknown) {
      fail(first_unknown->source(), path_of(first_unknown->str()),
           "unknown key" + suggestion(first_unknown->str(), known, "known keys here"));
    }
  }

  const toml::table& table_;
  std::string path_;
  const std::filesystem::path& file_;
};

/// Throws if the name just read duplicates an earlier entry's; what: "material" or "body".
template <class Spec>
void refuse_duplicate_name(const TableReader& reader, const std::string& name,
                           const std::vector<Spec>& earlier, std::string_view what) {
  for (const Spec& other : earlier) {
    if (other.name == name) {
      reader.fail_at(*reader.find("name"), "name",
                     "duplicate " + std::string(what) + " name " + in_quotes(name) +
                         " (first given at line " + std::to_string(other.where.line) + ")");
    }
  }
}

/// The array of strings at key, each one of choices and none twice (what names them for
/// messages: "body", "component").
std::vector<std::string> read_names(const TableReader& reader, std::string_view key, Names choices,
                                    std::string_view what);

}  // namespace shard::case_reading
