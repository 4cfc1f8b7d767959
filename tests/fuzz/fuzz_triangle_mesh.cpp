// libFuzzer harness: the triangle-mesh readers of the preprocessor (triangle_mesh_reader.hpp:
// STL ascii and binary, OBJ and PLY through CGAL, OFF through off_file.hpp; polygons cut by
// polygon_triangulation.hpp) on an arbitrary file. Built once per format
// (SHARD_FUZZ_MESH_EXTENSION ".stl", ".obj", ".off" or ".ply": the reader dispatches on the
// extension); each input is read both as a closed body (with the mesh checks, without repair) and
// as an open rigid surface. A GeometryError that names the file is the expected refusal; a crash, a
// sanitizer report, an unbounded allocation or any other exception is a finding. Built a second
// time with SHARD_FUZZ_MESH_REPAIR (fuzz_mesh_obj_repair, ..._stl_repair): the closed read then
// runs the repair (shard fill --repair: reorientation, removal of flat faces, autorefinement),
// whose CGAL code checks its preconditions only by assertions (on in this Debug build, an
// exception).

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_input_file.hpp"
#include "shard/preprocessor/geometry_error.hpp"
#include "shard/preprocessor/triangle_mesh_reader.hpp"

namespace {

template <class Read>
void read_or_refuse(const char* mode, Read read, const std::filesystem::path& file) {
  try {
    (void)read(file);
  } catch (const shard::GeometryError& refusal) {
    shard::fuzz::check_refusal(refusal, file.string());
  } catch (const std::exception& other) {
    std::fprintf(stderr, "shard fuzz: %s: not a GeometryError: %s\n", mode, other.what());
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path file =
      shard::fuzz::write_input(data, size, std::string("mesh") + SHARD_FUZZ_MESH_EXTENSION);
#ifdef SHARD_FUZZ_MESH_REPAIR
  read_or_refuse(
      "repair", [](const auto& path) { return shard::read_triangle_mesh_file(path, true); }, file);
#else
  read_or_refuse(
      "closed", [](const auto& path) { return shard::read_triangle_mesh_file(path); }, file);
  read_or_refuse(
      "open", [](const auto& path) { return shard::read_open_triangle_mesh_file(path); }, file);
#endif
  return 0;
}
