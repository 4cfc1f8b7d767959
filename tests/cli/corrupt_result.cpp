// Damages a copy of a result file in one way, for the command-line and plugin tests of the
// readers' checks (tests/solver/io/result_corruption.hpp says how each fault is made).
//   corrupt_result IN OUT flip OBJECT        bit 4 of 4 bytes inside OBJECT's stored values
//   corrupt_result IN OUT header OBJECT      bit 4 of a byte of OBJECT's object header
//   corrupt_result IN OUT truncate FRACTION  the file cut to FRACTION of its size
//   corrupt_result IN OUT shorten OBJECT K   OBJECT rewritten with K rows fewer
//   corrupt_result IN OUT set OBJECT I VALUE element I of OBJECT set to VALUE (nan, inf too)
//   corrupt_result IN OUT remove OBJECT      the link OBJECT removed
//   corrupt_result IN OUT unwritten OBJECT   OBJECT recreated with its chunks never written
//   corrupt_result IN OUT legacy             a copy without checksums (the older layout)

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include "result_corruption.hpp"

int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: corrupt_result IN OUT FAULT [ARGUMENTS]\n";
    return 2;
  }
  const std::filesystem::path in = argv[1], out = argv[2];
  const std::string fault = argv[3];
  const auto argument = [&](int k) -> std::string {
    if (argc <= 3 + k) throw std::runtime_error(fault + ": too few arguments");
    return argv[3 + k];
  };
  try {
    namespace t = shard::testing;
    if (fault == "legacy") {
      t::write_legacy_copy(in, out);
      return 0;
    }
    std::filesystem::copy_file(in, out, std::filesystem::copy_options::overwrite_existing);
    if (fault == "flip")
      t::flip_dataset_bytes(out, argument(1));
    else if (fault == "header")
      t::flip_header_byte(out, argument(1));
    else if (fault == "truncate")
      t::truncate_file(out, std::stod(argument(1)));
    else if (fault == "shorten")
      t::shorten_dataset(out, argument(1), std::stoul(argument(2)));
    else if (fault == "set")
      t::set_value(out, argument(1), std::stoul(argument(2)),
                   std::strtod(argument(3).c_str(), nullptr));
    else if (fault == "remove")
      t::remove_link(out, argument(1));
    else if (fault == "unwritten")
      t::drop_chunks(out, argument(1));
    else
      throw std::runtime_error("unknown fault " + fault);
  } catch (const std::exception& error) {
    std::cerr << "corrupt_result: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
