#pragma once
// The one error a case file can raise: a bad value, key or file, located so that an editor can jump
// to it. what() is a single line "FILE:LINE:COLUMN: KEY: problem".

#include <filesystem>
#include <stdexcept>
#include <string>

namespace shard {

/// A case file that cannot be read, parsed or accepted.
///
/// what() is "FILE:LINE:COLUMN: KEY: problem". Where there is no position (the file itself cannot
/// be read) line and column are 0 and ":LINE:COLUMN" is left out; where the problem is not about
/// one key (a TOML syntax error) key is empty and "KEY: " is left out.
class CaseError : public std::runtime_error {
 public:
  CaseError(std::filesystem::path file, int line, int column, std::string key, std::string problem);

  /// The case file, as it was named to the reader.
  const std::filesystem::path& file() const { return file_; }
  /// 1-based line and column of the offending key or value; 0 when there is none.
  int line() const { return line_; }
  int column() const { return column_; }
  /// Dotted path of the key, arrays indexed from 0 ("bodies[1].shape.min"); may be empty.
  const std::string& key() const { return key_; }
  /// The problem alone, without the location.
  const std::string& problem() const { return problem_; }

 private:
  std::filesystem::path file_;
  int line_;
  int column_;
  std::string key_;
  std::string problem_;
};

}  // namespace shard
