#pragma once
// The fixture of the fuzzers' findings as unit tests (test_fuzz_findings.cpp for the HDF5
// readers, test_mesh_findings.cpp for the triangle-mesh readers): a scratch folder per test, the
// findings' inputs under tests/fuzz/findings/, and the refusal a reader gives.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "shard/preprocessor/particle_set_file.hpp"

namespace shard {

/// A finding's input under tests/fuzz/findings/, in the source tree of SHARD_SOURCE_DIR.
inline std::filesystem::path finding(const std::string& relative) {
  const char* root = std::getenv("SHARD_SOURCE_DIR");
  if (root == nullptr) root = SHARD_DEFAULT_SOURCE_DIR;
  return std::filesystem::path(root) / "tests" / "fuzz" / "findings" / relative;
}

/// A scratch folder of its own per test.
class FuzzFindings : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_ = std::filesystem::temp_directory_path() /
              (std::string("shard-fuzz-findings-") + info->name());
    std::filesystem::remove_all(folder_);
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override {
    std::error_code ignored;
    std::filesystem::remove_all(folder_, ignored);
  }

  /// A small particle set written by write_particle_set, for the tests to damage.
  std::filesystem::path particle_set() const {
    ShapeFill fill;
    fill.x = {Vec<3>(0.0, 0.0, 0.0), Vec<3>(1.0, 0.0, 0.0)};
    fill.volume = {0.5, 0.5};
    fill.shape_volume = 1.0;
    fill.raw_volume = 1.0;
    fill.spacing = 1.0;
    const auto path = folder_ / "set.h5";
    write_particle_set(path, fill, {"cube.stl", "lattice", 1.0, "closed surface"}, true);
    return path;
  }

  std::filesystem::path folder_;
};

/// The message of what `read` throws as std::runtime_error ("" if it throws nothing).
template <class Read>
std::string refusal(Read read) {
  try {
    read();
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

}  // namespace shard
