#pragma once
// The one spelling of each value of an enum: a NameTable pairs every enumerator with the name a
// case file, a message, `shard materials`, the docs and the GUI use for it, so that parsing,
// to_string, the reader's "did you mean" list and the docs' lists are read off one table instead
// of being written three times.
//
//   enum class KernelType { cubic_spline, wendland_c2 };
//   inline constexpr NameTable<KernelType, 2> kKernelNames{{{
//       {KernelType::cubic_spline, "cubic-spline"}, {KernelType::wendland_c2, "wendland-c2"}}}};
//   kKernelNames.name(KernelType::wendland_c2)  // "wendland-c2"
//   kKernelNames.find("cubic-spline")            // KernelType::cubic_spline
//   kKernelNames.parse("cubic-splin", "kernel")  // throws: ... did you mean 'cubic-spline'?

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "shard/core/nearest_key.hpp"

namespace shard {

template <class Enum, std::size_t N>
struct NameTable {
  std::array<std::pair<Enum, std::string_view>, N> entries;
  /// The names in table order (the order lists and docs show them in).
  std::array<std::string_view, N> names_;

  constexpr NameTable(std::array<std::pair<Enum, std::string_view>, N> table)
      : entries(table), names_(make_names(table)) {}

  /// The name of value; "?" for a value the table lacks (a table is complete by construction:
  /// test it with is_complete where the enum has a count).
  constexpr std::string_view name(Enum value) const {
    for (const auto& [e, n] : entries)
      if (e == value) return n;
    return "?";
  }
  /// The value called name, exactly (case-sensitive); nullopt when none is.
  constexpr std::optional<Enum> find(std::string_view name) const {
    for (const auto& [e, n] : entries)
      if (n == name) return e;
    return std::nullopt;
  }
  /// The value called name; throws std::invalid_argument "unknown WHAT 'name'; did you mean
  /// 'x'?" (or "; known: 'a', 'b' or 'c'") otherwise.
  Enum parse(std::string_view name, std::string_view what) const {
    if (const auto value = find(name)) return *value;
    std::string message = "unknown " + std::string(what) + " '" + std::string(name) + "'";
    if (const auto nearest = nearest_key(name, names()))
      message += "; did you mean '" + *nearest + "'?";
    else
      message += "; known: " + list();
    throw std::invalid_argument(message);
  }
  std::span<const std::string_view> names() const { return names_; }
  /// "'a', 'b' or 'c'", as messages and the docs list the names.
  std::string list() const {
    std::string text;
    for (std::size_t k = 0; k < N; ++k) {
      if (k > 0) text += (k + 1 == N) ? " or " : ", ";
      // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "'" + string&&.
      text += '\'';
      text += names_[k];
      text += '\'';
    }
    return text;
  }
  static constexpr std::size_t size() { return N; }

 private:
  static constexpr std::array<std::string_view, N> make_names(
      const std::array<std::pair<Enum, std::string_view>, N>& table) {
    std::array<std::string_view, N> out{};
    for (std::size_t k = 0; k < N; ++k)
      out[k] = table[k].second;
    return out;
  }
};

/// Whether table names every value of an enum whose values are 0 .. count - 1, each once, and no
/// name twice (for a static_assert or a unit test next to the enum).
template <class Enum, std::size_t N>
constexpr bool is_complete(const NameTable<Enum, N>& table, std::size_t count) {
  if (N != count) return false;
  for (std::size_t v = 0; v < count; ++v) {
    std::size_t seen = 0;
    for (const auto& entry : table.entries)
      if (static_cast<std::size_t>(entry.first) == v) ++seen;
    if (seen != 1) return false;
  }
  for (std::size_t a = 0; a < N; ++a)
    for (std::size_t b = a + 1; b < N; ++b)
      if (table.entries[a].second == table.entries[b].second) return false;
  return true;
}

}  // namespace shard
