#include "restart.hpp"

#include <toml++/toml.h>

#include <array>
#include <charconv>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "shard/io/checkpoint_writer.hpp"
#include "shard/io/hdf5_support.hpp"
#include "shard/io/result_format.hpp"

namespace shard::cli {

namespace {

/// A TOML value as the case file would write it, for messages; a float in its shortest decimal
/// form that reads back the same ("2e-05", not toml++'s 17 digits).
std::string text_of(const toml::node& node) {
  if (const auto* floating = node.as_floating_point()) {
    std::array<char, 32> buffer{};
    const auto result =
        std::to_chars(buffer.data(), buffer.data() + buffer.size(), floating->get());
    return std::string(buffer.data(), result.ptr);
  }
  std::ostringstream text;
  node.visit([&](const auto& value) { text << value; });
  return text.str();
}

/// " (line N)": where a value is in the case file.
std::string line_of(const toml::node& node) {
  return " (line " + std::to_string(node.source().begin.line) + ")";
}

/// Appends "path: then -> now" for every leaf where the two documents differ (a key present in
/// one only counts as added or removed); tables and arrays are compared entry by entry.
void differences(const toml::node* then, const toml::node* now, const std::string& path,
                 std::vector<std::string>& out) {
  if (!then) {
    out.push_back(path + line_of(*now) + ": added (" + text_of(*now) + ")");
    return;
  }
  if (!now) {
    out.push_back(path + ": removed (was " + text_of(*then) + ")");
    return;
  }
  if (then->is_table() && now->is_table()) {
    const toml::table& a = *then->as_table();
    const toml::table& b = *now->as_table();
    const auto key_path = [&](const toml::key& key) {
      return path.empty() ? std::string(key.str()) : path + "." + std::string(key.str());
    };
    for (const auto& [key, value] : a)
      differences(&value, b.get(key.str()), key_path(key), out);
    for (const auto& [key, value] : b)
      if (!a.contains(key.str())) differences(nullptr, &value, key_path(key), out);
    return;
  }
  if (then->is_array() && now->is_array()) {
    const toml::array& a = *then->as_array();
    const toml::array& b = *now->as_array();
    for (std::size_t k = 0; k < std::max(a.size(), b.size()); ++k)
      differences(a.get(k), b.get(k), path + "[" + std::to_string(k) + "]", out);
    return;
  }
  if (then->type() != now->type() || text_of(*then) != text_of(*now))
    out.push_back(path + line_of(*now) + ": " + text_of(*then) + " -> " + text_of(*now));
}

/// A number of the case, as the reader takes it (an integer as a float).
std::optional<double> number_at(const toml::table& document, std::string_view path) {
  const toml::node_view<const toml::node> node = document.at_path(path);
  if (const auto value = node.value<double>()) return *value;
  return std::nullopt;
}

}  // namespace

RestartPoint read_restart_point(const std::filesystem::path& result) {
  RestartPoint point;
  point.result = result;
  if (point.result.extension() != ".h5") point.result += ".h5";
  if (!std::filesystem::exists(point.result))
    throw std::runtime_error("--restart: no result file " + point.result.string());
  const std::filesystem::path checkpoint = checkpoint_path(point.result);
  if (!std::filesystem::exists(checkpoint))
    throw std::runtime_error("--restart: " + point.result.string() + " has no checkpoint (no " +
                             checkpoint.filename().string() +
                             "; the case needs output.checkpoint_interval)");
  point.checkpoint = read_checkpoint(checkpoint);
  const StateArchive& state = point.checkpoint.state;
  try {
    point.resume = load_resume_point(state);
    point.case_file = state.get_text("run/case_file");
    point.seed_offset = state.get_value<std::int64_t>("run/seed_offset");
    point.threads = static_cast<int>(state.get_value<std::int64_t>("run/threads"));
    point.time = state.get_value<double>("simulation/time");
    point.step = state.get_value<long>("simulation/step");
  } catch (const StateArchiveError& error) {
    throw std::runtime_error(checkpoint.string() +
                             " is not the checkpoint of a run of shard run (" + error.what() + ")");
  }
  hdf5::ErrorSilencer silence;
  hdf5::Handle file =
      hdf5::checked(H5Fopen(point.result.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose,
                    "cannot open the result file " + point.result.string());
  point.result_completed =
      hdf5::has_attribute(file.get(), result_format::kCompletedAttribute) &&
      hdf5::read_int_attribute(file.get(), result_format::kCompletedAttribute) == 1;
  return point;
}

void check_restart_case(const std::string& then, const std::string& now,
                        const std::filesystem::path& case_file) {
  toml::table a, b;
  try {
    a = toml::parse(std::string_view(then), std::string_view("checkpoint"));
    b = toml::parse(std::string_view(now), case_file.string());
  } catch (const toml::parse_error& error) {
    throw std::runtime_error("--restart: cannot compare the cases: " +
                             std::string(error.description()));
  }
  std::vector<std::string> found;
  differences(&a, &b, "", found);
  std::vector<std::string> refused;
  for (const std::string& difference : found) {
    const auto about = [&](std::string_view key) {
      return difference.starts_with(std::string(key) + " ") ||
             difference.starts_with(std::string(key) + ":");
    };
    const bool end_time = about("run.end_time");
    const bool max_steps = about("run.max_steps");
    if (end_time) {
      const auto old_end = number_at(a, "run.end_time"), new_end = number_at(b, "run.end_time");
      if (old_end && new_end && *new_end >= *old_end) continue;
    }
    if (max_steps) {
      const auto old_max = number_at(a, "run.max_steps"), new_max = number_at(b, "run.max_steps");
      if (old_max && (!new_max || *new_max >= *old_max)) continue;
    }
    refused.push_back(difference);
  }
  if (refused.empty()) return;
  std::string message = "--restart: " + case_file.string() +
                        " is not the case of the checkpoint (only a later run.end_time or a "
                        "larger run.max_steps may differ):";
  for (const std::string& difference : refused)
    message += "\n  " + difference;
  throw std::runtime_error(message);
}

StateArchive restart_record(const std::filesystem::path& case_file, std::int64_t seed_offset,
                            int threads) {
  StateArchive record;
  std::error_code error;
  const std::filesystem::path absolute = std::filesystem::absolute(case_file, error);
  record.put_text("case_file", (error ? case_file : absolute).lexically_normal().string());
  record.put_value("seed_offset", seed_offset);
  record.put_value("threads", std::int64_t{threads});
  return record;
}

std::string restart_line(const RestartPoint& point, const std::string& command_line, int threads) {
  std::ostringstream line;
  line << "from step " << point.step << " (t = " << point.time << " s, output step "
       << point.resume.steps << "), " << threads << " thread(s): " << command_line;
  return line.str();
}

}  // namespace shard::cli
