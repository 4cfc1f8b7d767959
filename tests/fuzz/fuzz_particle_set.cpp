// libFuzzer harness: the particle-set reader (preprocessor/particle_set_file.hpp and the header
// the case reader checks, case/particle_set_header.hpp) on an arbitrary file, as `shard fill`
// writes them (HDF5). A refusal that names the file is expected; a crash, a sanitizer report, an
// unbounded allocation, or a refusal that does not say which file is a finding.

#include <cstddef>
#include <cstdint>
#include <exception>

#include "fuzz_input_file.hpp"
#include "shard/preprocessor/particle_set_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path file = shard::fuzz::write_input(data, size, "particles.h5");
  try {
    shard::ParticleSetInfo info;
    (void)shard::read_particle_set(file, &info);
  } catch (const std::exception& refusal) {
    shard::fuzz::check_refusal(refusal, file.string());
  }
  return 0;
}
