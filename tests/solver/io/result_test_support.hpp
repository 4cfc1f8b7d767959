#pragma once
// Shared pieces of the result-file tests: a scratch directory per test and particle sets whose
// every field value is distinct and predictable.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <type_traits>

#include "shard/particles/particles.hpp"
#include "tiny_gas_model.hpp"

namespace shard::testing {

/// A fresh directory under the system temp directory, removed again at the end of the test.
class ScratchDirectory {
 public:
  ScratchDirectory() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = "shard_io_" + std::to_string(::getpid());
    if (info != nullptr) name += std::string("_") + info->test_suite_name() + "_" + info->name();
    for (char& ch : name)
      if (ch == '/') ch = '_';
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// The value stored for particle i, component (r, c), of the f-th field (declaration order):
/// distinct across fields, particles and components, exact in double and in int32.
inline double sample_value(int f, std::size_t i, int r = 0, int c = 0) {
  return 1000.0 * f + 10.0 * static_cast<double>(i) + r + 0.125 * c + 0.5 * (f % 2);
}
inline std::int64_t sample_integer(int f, std::size_t i) {
  return 1000 * f + 7 * static_cast<std::int64_t>(i) + 1;
}

/// n particles with every field set from sample_value / sample_integer (step offset `shift`
/// added to the doubles so that steps differ).
template <int Dim>
Particles<Dim> sample_particles(std::size_t n, double shift = 0.0) {
  Particles<Dim> p;
  p.resize(n);
  int f = 0;
  p.for_each_field([&]([[maybe_unused]] const FieldInfo& info, auto& array) {
    using T = typename std::decay_t<decltype(array)>::value_type;
    for (std::size_t i = 0; i < n; ++i) {
      if constexpr (std::is_integral_v<T>) {
        array[i] = static_cast<T>(sample_integer(f, i));
      } else if constexpr (std::is_floating_point_v<T>) {
        array[i] = sample_value(f, i) + shift;
      } else if constexpr (T::ColsAtCompileTime == 1) {
        for (int d = 0; d < Dim; ++d)
          array[i][d] = sample_value(f, i, d) + shift;
      } else {
        for (int r = 0; r < Dim; ++r)
          for (int c = 0; c < Dim; ++c)
            array[i](r, c) = sample_value(f, i, r, c) + shift;
      }
    }
    ++f;
  });
  return p;
}

}  // namespace shard::testing
