// libFuzzer harness: the result reader and its users (io/result_file.hpp, result_checks.hpp,
// fragment_report.hpp, csv_export.hpp) on an arbitrary file, as `shard info`, `shard export`,
// `shard fragments` and the ParaView plugin open results (HDF5). Everything the reader offers is
// read: the root, every step's fields and datasets, the tables, verify(), the fragment report and
// the CSV export. A refusal that names the file is expected (ResultFileError, or
// std::out_of_range for a step the file lacks); a crash, a sanitizer report, an unbounded
// allocation, a refusal that does not say which file, or an HDF5 object left open is a finding.

#include <hdf5.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>

#include "fuzz_input_file.hpp"
#include "shard/io/csv_export.hpp"
#include "shard/io/fragment_report.hpp"
#include "shard/io/result_file.hpp"

namespace {

/// Runs one use of the file; a refusal ends that use only, so that the others are tried too.
template <class Use>
void use_or_refuse(Use use, const std::filesystem::path& file) {
  try {
    use();
  } catch (const std::exception& refusal) {
    shard::fuzz::check_refusal(refusal, file.string());
  }
}

void read_everything(const std::filesystem::path& file) {
  const shard::ResultFile result(file);
  (void)shard::ResultFile::is_result_file(file);
  (void)result.case_text();
  use_or_refuse([&] { (void)result.read_diagnostics(); }, file);
  use_or_refuse([&] { (void)result.read_interface_forces(); }, file);
  for (std::size_t step = 0; step < result.step_count(); ++step) {
    use_or_refuse(
        [&] {
          (void)result.time(step);
          (void)result.solver_step(step);
          (void)result.particle_count(step);
          for (const shard::ResultField& field : result.fields(step))
            (void)result.read_field(step, field.name);
        },
        file);
    use_or_refuse([&] { (void)result.read_fragments(step); }, file);
    use_or_refuse([&] { (void)result.read_broken_bonds(step); }, file);
    use_or_refuse([&] { (void)result.verify(step); }, file);
  }
  (void)result.verify();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path file = shard::fuzz::write_input(data, size, "result.h5");
  use_or_refuse([&] { read_everything(file); }, file);
  use_or_refuse(
      [&] {
        std::ostringstream report;
        shard::print_fragment_report(file, {}, report);
      },
      file);
  use_or_refuse(
      [&] {
        shard::export_csv(file, std::nullopt, shard::fuzz::scratch_folder() / "result.csv",
                          /*overwrite=*/true);
      },
      file);
  // Every HDF5 object the readers opened is closed again, refusal or not: the ParaView plugin
  // reads many files in one process, and a leaked file identifier keeps its file open.
  if (const ssize_t open = H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL); open != 0) {
    std::fprintf(stderr, "shard fuzz: %zd HDF5 objects left open\n", open);
    std::abort();
  }
  return 0;
}
