#pragma once
// Shared by the case-reader tests: the documented example case and helpers that expect a refusal
// with its file, line, column, key and problem.

#include "shard/case/case_reader.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace shard::case_testing {

/// The example of docs/case-file.md: a 1D Sod shock tube's left state, every key given.
constexpr std::string_view sod_case = R"(title = "Sod shock tube"
[run]
dimension = 1
end_time = 0.2
formulation = "standard"
kernel = "cubic-spline"
smoothing_length_factor = 1.3
variable_smoothing_length = true
cfl = 0.3
force_factor = 0.25
max_time_step = 0.0
max_steps = 0
neighbour_skin = 0.1
[artificial_viscosity]
type = "monaghan"
alpha = 1.0
beta = 2.0
quadratic = 2.0
linear = 0.2
[[materials]]
name = "air"
eos = "ideal-gas"
gamma = 1.4
[[bodies]]
name = "left"
material = "air"
continuum = "gas"
shape = { type = "box", min = [-0.5], max = [0.5] }
spacing = 0.0025
density = 1.0
velocity = [0.0]
pressure = 1.0
[output]
interval = 0.02
name = "result"
progress_interval = 1.0
)";

/// The fewest keys a case needs.
constexpr std::string_view minimal_case = R"([run]
dimension = 2
end_time = 1e-3

[[materials]]
name = "gas"

[[bodies]]
name = "block"
material = "gas"
shape = { min = [0, 0], max = [1, 2] }
spacing = 0.1
density = 3
specific_internal_energy = 2.5
)";

/// text with its only occurrence of from replaced by to; throws (failing the test) otherwise.
inline std::string replace(std::string_view text, std::string_view from, std::string_view to) {
  const std::size_t at = text.find(from);
  if (at == std::string_view::npos || text.find(from, at + 1) != std::string_view::npos) {
    throw std::logic_error("test setup: '" + std::string(from) + "' is not in the text once");
  }
  std::string result(text);
  result.replace(at, from.size(), to);
  return result;
}

/// The 1-based line of the first occurrence of fragment in text.
inline int line_of(std::string_view text, std::string_view fragment) {
  const std::size_t at = text.find(fragment);
  if (at == std::string_view::npos) throw std::logic_error("test setup: fragment not in text");
  int line = 1;
  for (std::size_t i = 0; i < at; ++i)
    line += text[i] == '\n' ? 1 : 0;
  return line;
}

/// Reads text as "case.toml", expecting a CaseError: checks its line, key, that what() carries
/// "case.toml:LINE:" and the key, and that the problem mentions problem_part.
inline void expect_refused(std::string_view text, int line, const std::string& key,
                           const std::string& problem_part) {
  try {
    read_case_string(text, "case.toml");
    ADD_FAILURE() << "accepted a case that should be refused for " << key << ": " << problem_part;
  } catch (const CaseError& error) {
    const std::string message = error.what();
    EXPECT_EQ(error.file(), std::filesystem::path("case.toml")) << message;
    EXPECT_EQ(error.line(), line) << message;
    EXPECT_GT(error.column(), 0) << message;
    EXPECT_EQ(error.key(), key) << message;
    EXPECT_NE(message.find("case.toml:" + std::to_string(line) + ":"), std::string::npos)
        << message;
    EXPECT_NE(message.find(key + ": "), std::string::npos) << message;
    EXPECT_NE(error.problem().find(problem_part), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
  }
}

/// As expect_refused, with the line found as that of the fragment the error is about.
inline void expect_refused_at(std::string_view text, std::string_view fragment,
                              const std::string& key, const std::string& problem_part) {
  expect_refused(text, line_of(text, fragment), key, problem_part);
}

/// A second body (and material) appended to the Sod case.
inline std::string with_right_state(std::string_view body_extra = "",
                                    std::string_view material_name = "air") {
  std::string text(sod_case);
  text += "[[bodies]]\nname = \"right\"\nmaterial = \"" + std::string(material_name) +
          "\"\nshape = { min = [0.5], max = [1.0] }\nspacing = 0.02\ndensity = 0.125\n"
          "pressure = 0.1\n" +
          std::string(body_extra);
  return text;
}

/// A fresh path under the test's temporary directory.
inline std::filesystem::path temporary_path(const std::string& name) {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  return std::filesystem::path(::testing::TempDir()) /
         (std::string("shard_") + test->name() + "_" + name);
}

}  // namespace shard::case_testing
