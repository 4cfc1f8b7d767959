#pragma once
// The fuzzer's input as a file on disk, for the readers that take a path (mesh, particle set and
// result readers): written to a temporary folder of its own per process, under a name with the
// extension the reader dispatches on, and rewritten for every input.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <new>
#include <stdexcept>
#include <string>
#include <string_view>

namespace shard::fuzz {

/// The folder the inputs are written to: $TMPDIR (or /tmp)/shard-fuzz-PID, made once.
inline const std::filesystem::path& scratch_folder() {
  static const std::filesystem::path folder = [] {
    std::filesystem::path base = std::filesystem::temp_directory_path();
    if (std::filesystem::is_directory("/dev/shm")) base = "/dev/shm";  // no disk writes
    std::filesystem::path own = base / ("shard-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(own);
    return own;
  }();
  return folder;
}

/// Writes the input to scratch_folder()/name and returns its path.
inline std::filesystem::path write_input(const std::uint8_t* data, std::size_t size,
                                         std::string_view name) {
  const std::filesystem::path path = scratch_folder() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) std::abort();  // the harness itself failed: not a finding of the reader
  return path;
}

/// What a reader's refusal must look like: a message that names the file. Anything else (a
/// refusal that does not say which file, an exception of the standard library's own wording such
/// as std::bad_alloc or std::length_error from an allocation sized by the input) is a finding,
/// reported by aborting so that libFuzzer saves the input.
inline void check_refusal(const std::exception& refusal, std::string_view file_name) {
  const std::string_view message = refusal.what();
  if (dynamic_cast<const std::bad_alloc*>(&refusal) ||
      dynamic_cast<const std::length_error*>(&refusal) ||
      message.find(file_name) == std::string_view::npos) {
    std::fprintf(stderr, "shard fuzz: refusal that does not name %.*s: %s\n",
                 static_cast<int>(file_name.size()), file_name.data(), refusal.what());
    std::abort();
  }
}

}  // namespace shard::fuzz
