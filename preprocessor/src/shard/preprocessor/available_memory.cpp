#include "shard/preprocessor/available_memory.hpp"

#include <charconv>
#include <fstream>
#include <sstream>
#include <string>

namespace shard {

std::optional<double> parse_mem_available(std::string_view meminfo) {
  constexpr std::string_view key = "MemAvailable:";
  std::size_t at = 0;
  while (at < meminfo.size()) {
    const std::size_t end = std::min(meminfo.find('\n', at), meminfo.size());
    std::string_view line = meminfo.substr(at, end - at);
    at = end + 1;
    if (!line.starts_with(key)) continue;
    line.remove_prefix(key.size());
    while (!line.empty() && (line.front() == ' ' || line.front() == '\t'))
      line.remove_prefix(1);
    unsigned long long value = 0;
    const auto [rest, error] = std::from_chars(line.data(), line.data() + line.size(), value);
    if (error != std::errc() || rest == line.data()) return std::nullopt;
    const std::string_view unit(rest, static_cast<std::size_t>(line.data() + line.size() - rest));
    // The kernel writes kB (KiB); a value without a unit would be bytes.
    const bool kib = unit.find("kB") != std::string_view::npos;
    return static_cast<double>(value) * (kib ? 1024.0 : 1.0);
  }
  return std::nullopt;
}

std::optional<double> available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return parse_mem_available(text.str());
}

}  // namespace shard
