#include "shard/case/case_error.hpp"

#include <sstream>
#include <utility>

namespace shard {
namespace {

std::string format_message(const std::filesystem::path& file, int line, int column,
                           const std::string& key, const std::string& problem) {
  std::ostringstream message;
  message << file.string();
  if (line > 0) message << ':' << line << ':' << column;
  message << ": ";
  if (!key.empty()) message << key << ": ";
  message << problem;
  return message.str();
}

}  // namespace

CaseError::CaseError(std::filesystem::path file, int line, int column, std::string key,
                     std::string problem)
    : std::runtime_error(format_message(file, line, column, key, problem)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      key_(std::move(key)),
      problem_(std::move(problem)) {}

}  // namespace shard
