#pragma once
// The error a geometry file is refused with: it names the file and says what is wrong with it
// ("part.stl: STL has 12 boundary edges: not a closed surface"), so that a user can fix the file
// rather than guess (issue 6).

#include <filesystem>
#include <stdexcept>
#include <string>

namespace shard {

/// A geometry file that cannot be used: missing, unreadable, not closed, not a volume, ...
/// what() is "FILE: problem".
class GeometryError : public std::runtime_error {
 public:
  GeometryError(const std::filesystem::path& file, const std::string& problem)
      : std::runtime_error(file.string() + ": " + problem), file_(file), problem_(problem) {}

  const std::filesystem::path& file() const { return file_; }
  const std::string& problem() const { return problem_; }

 private:
  std::filesystem::path file_;
  std::string problem_;
};

}  // namespace shard
