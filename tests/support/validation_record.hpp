#pragma once
// One acceptance figure of docs/validation.md as a machine-readable line on stdout, which
// scripts/validate collects into the validation report. A test prints the figure it has measured
// (the test still asserts it: the line only reports), e.g.
//   VALIDATION {"case": "B1", "figure": "p_star", "formulation": "standard", "value": 0.3032,
//               "reference": 0.30313, "tolerance": 0.02, "kind": "relative", ...}
// The kinds say how the report judges a figure (docs/validation.md gives each tolerance):
//   relative  |value / reference - 1| <= tolerance (tolerance a fraction: 0.02 is 2 %);
//   maximum   value <= reference (a bound, e.g. a shock position error in smoothing lengths);
//   minimum   value >= reference (e.g. an observed order of convergence).

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace shard::testing {

/// How the report compares a figure with its reference (see the file comment).
enum class ValidationKind { relative, maximum, minimum };

/// One measured figure of an acceptance case.
struct ValidationFigure {
  std::string case_id;      ///< docs/validation.md anchor, upper case: "B1", "D3"
  std::string figure;       ///< short name: "p_star", "shock_position_error"
  std::string formulation;  ///< the formulation (and variant) that produced it
  double value = 0;         ///< the measured figure
  double reference = 0;     ///< the exact or published value, or the bound
  double tolerance = 0;     ///< relative kind only: the accepted |value / reference - 1|
  ValidationKind kind = ValidationKind::relative;
  std::string unit;    ///< of value and reference ("1" for a ratio)
  double spacing = 0;  ///< particle spacing of the run (m), 0 when not one run
  long particles = 0;  ///< particle count of the run, 0 when not one run
  long steps = 0;      ///< time steps of the run, 0 when not one run
  /// A convergence series (spacing, error) when the figure is an observed order; empty otherwise.
  std::vector<double> series_spacing{}, series_error{};
};

namespace detail {
inline const char* validation_kind_name(ValidationKind kind) {
  switch (kind) {
    case ValidationKind::relative:
      return "relative";
    case ValidationKind::maximum:
      return "maximum";
    case ValidationKind::minimum:
      return "minimum";
  }
  return "relative";
}
/// A JSON string literal of s (the names here are plain ASCII; quotes and backslashes escaped).
inline std::string validation_json_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}
inline std::string validation_json_array(const std::vector<double>& values) {
  std::string out = "[";
  char number[32];
  for (std::size_t k = 0; k < values.size(); ++k) {
    std::snprintf(number, sizeof number, "%.10g", values[k]);
    out += (k ? ", " : "") + std::string(number);
  }
  return out + "]";
}
}  // namespace detail

/// Prints `VALIDATION {...}` with the figure, one line, flushed (a test binary's output is read
/// by scripts/validate while other tests of the binary may still run).
inline void print_validation(const ValidationFigure& f) {
  std::printf(
      "VALIDATION {\"case\": %s, \"figure\": %s, \"formulation\": %s, \"value\": %.10g, "
      "\"reference\": %.10g, \"tolerance\": %.10g, \"kind\": \"%s\", \"unit\": %s, "
      "\"spacing\": %.10g, \"particles\": %ld, \"steps\": %ld",
      detail::validation_json_string(f.case_id).c_str(),
      detail::validation_json_string(f.figure).c_str(),
      detail::validation_json_string(f.formulation).c_str(), f.value, f.reference, f.tolerance,
      detail::validation_kind_name(f.kind), detail::validation_json_string(f.unit).c_str(),
      f.spacing, f.particles, f.steps);
  if (!f.series_spacing.empty())
    std::printf(", \"series\": {\"spacing\": %s, \"error\": %s}",
                detail::validation_json_array(f.series_spacing).c_str(),
                detail::validation_json_array(f.series_error).c_str());
  std::printf("}\n");
  std::fflush(stdout);
}

/// One column of a profile: the run's values at the particles and the exact solution there.
struct ProfileColumn {
  std::string name;  ///< "sigma_xx", "v_x": the CSV has `name` and `name_exact`
  const std::vector<double>& values;
  const std::vector<double>& exact;
};

/// Writes a 1D profile against its exact solution as $SHARD_PROFILE_DIR/NAME.csv (columns x, then
/// each column and its exact value), when SHARD_PROFILE_DIR is set; scripts/validate plots it.
inline void write_validation_profile(const std::string& name, const std::vector<double>& x,
                                     const std::vector<ProfileColumn>& columns) {
  const char* directory = std::getenv("SHARD_PROFILE_DIR");
  if (directory == nullptr) return;
  std::ofstream out(std::filesystem::path(directory) / (name + ".csv"));
  out << "x";
  for (const auto& c : columns)
    out << ',' << c.name << ',' << c.name << "_exact";
  out << '\n';
  out.precision(10);
  for (std::size_t i = 0; i < x.size(); ++i) {
    out << x[i];
    for (const auto& c : columns)
      out << ',' << c.values[i] << ',' << c.exact[i];
    out << '\n';
  }
}

}  // namespace shard::testing
