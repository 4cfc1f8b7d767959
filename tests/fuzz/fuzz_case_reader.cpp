// libFuzzer harness: the case reader (solver/src/shard/case, docs/case-file.md) on arbitrary
// TOML text. The reader promises a CaseError "FILE:LINE:COLUMN: KEY: problem" for whatever is
// wrong; any other exception, a crash, a sanitizer report or an unbounded allocation is a finding.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string_view>

#include "shard/case/case_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  // Relative paths in the case (geometry files, particle sets) resolve against a folder that
  // does not exist, so that the input alone decides what is read.
  const std::filesystem::path name = "/nonexistent/shard-fuzz/case.toml";
  try {
    (void)shard::read_case_string(text, name);
  } catch (const shard::CaseError& refusal) {
    if (refusal.file() != name ||
        std::string_view(refusal.what()).find(name.string()) == std::string_view::npos) {
      std::fprintf(stderr, "shard fuzz: CaseError without the file name: %s\n", refusal.what());
      std::abort();
    }
  } catch (const std::exception& other) {
    std::fprintf(stderr, "shard fuzz: not a CaseError: %s\n", other.what());
    std::abort();
  }
  return 0;
}
