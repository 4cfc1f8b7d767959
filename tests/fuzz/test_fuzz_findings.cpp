// What the fuzzers of tests/fuzz found, kept as unit tests of the normal build (docs/testing.md,
// "Fuzzing"): each input a harness saved (tests/fuzz/findings/<harness>/) or the defect it
// pointed to, rebuilt here, must now be refused with a message that names the file and says
// what is wrong, never a crash, a hang, an overflow or an allocation sized by the damage.

#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <map>
#include <numeric>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "shard/case/particle_set_header.hpp"
#include "shard/io/hdf5_superblock.hpp"
#include "shard/io/hdf5_support.hpp"
#include "shard/io/result_file.hpp"
#include "shard/preprocessor/geometry_error.hpp"
#include "shard/preprocessor/particle_set_file.hpp"
#include "shard/preprocessor/triangle_mesh_reader.hpp"
#include "shard/preprocessor/triangle_surface.hpp"

namespace shard {
namespace {

/// A finding's input under tests/fuzz/findings/, in the source tree of SHARD_SOURCE_DIR.
std::filesystem::path finding(const std::string& relative) {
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

/// Replaces the root attribute `name` of the HDF5 file at path by an int64 attribute of values.
void replace_int_attribute(const std::filesystem::path& path, const char* name,
                           std::span<const std::int64_t> values) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  ASSERT_GE(H5Adelete(file, name), 0);
  const std::array<hsize_t, 1> dims{values.size()};
  const hid_t space = H5Screate_simple(1, dims.data(), nullptr);
  const hid_t attribute = H5Acreate2(file, name, H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(H5Awrite(attribute, H5T_NATIVE_INT64, values.data()), 0);
  H5Aclose(attribute);
  H5Sclose(space);
  H5Fclose(file);
}

// fuzz_particle_set: a damaged symbol table made the reader throw HDF5's message alone
// ("HDF5: cannot open dataset position: ... bad symbol table node signature"), which does not
// say which file.
// The finding is a version 1 set, which is now refused at its version (below); the same damage to
// a version 2 set is the second case.
TEST_F(FuzzFindings, ParticleSetRefusalsNameTheFile) {
  const auto path = finding("particle_set/damaged-symbol-table.h5");
  const std::string message = refusal([&] { (void)read_particle_set(path); });
  EXPECT_EQ(message.rfind(path.string() + ": particle set format version 1", 0), 0u) << message;

  const auto set = particle_set();
  {
    // The dataset's object header signature ("OHDR" in the 1.8 format) damaged.
    const hid_t file = H5Fopen(set.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    H5O_info_t info;
    ASSERT_GE(H5Oget_info_by_name(file, "position", &info, H5P_DEFAULT), 0);  // HDF5 1.10
    H5Fclose(file);
    std::fstream bytes(set, std::ios::in | std::ios::out | std::ios::binary);
    bytes.seekg(static_cast<std::streamoff>(info.addr));
    std::array<char, 4> signature{};
    bytes.read(signature.data(), 4);
    ASSERT_EQ(std::string(signature.data(), 4), "OHDR");
    bytes.seekp(static_cast<std::streamoff>(info.addr));
    // A first byte of 1 is the damage HDF5 1.10 would read as a version 1 header, unchecked.
    bytes.write("\1HDR", 4);
  }
  const std::string damaged = refusal([&] { (void)read_particle_set(set); });
  EXPECT_EQ(damaged, set.string() +
                         ": the object header of /position is not a version 2 header (its "
                         "signature is damaged)");
}

// fuzz_particle_set: a string attribute's type damaged into a variable-length string made HDF5
// 1.10 follow the bytes as a global-heap reference (a segfault in H5HG_read); version 2 stores
// fixed-length strings only and refuses another before reading it. A damaged fixed length that
// claims more than the file is refused before its buffer is allocated.
TEST_F(FuzzFindings, AVariableLengthOrOversizedStringInAParticleSetIsRefused) {
  const auto path = particle_set();
  {
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    ASSERT_GE(H5Adelete(file, "method"), 0);
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, H5T_VARIABLE);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t attribute = H5Acreate2(file, "method", type, space, H5P_DEFAULT, H5P_DEFAULT);
    const char* text = "lattice";
    ASSERT_GE(H5Awrite(attribute, type, &text), 0);
    H5Aclose(attribute);
    H5Sclose(space);
    H5Tclose(type);
    H5Fclose(file);
  }
  ParticleSetInfo info;
  const std::string message = refusal([&] { (void)read_particle_set(path, &info); });
  EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << message;
  EXPECT_NE(message.find("attribute method is a variable-length string, which this format does "
                         "not store (damaged)"),
            std::string::npos)
      << message;
}

// A string dataset's fixed-length type whose stored size is damaged (here raised to 2^31 - 1
// bytes, in an object header of the older format, which has no checksum) would size the read
// buffer: refused from the file's size before anything is allocated. (HDF5 checks an
// attribute's size against its header itself.)
TEST_F(FuzzFindings, AStringLongerThanItsFileIsRefused) {
  const auto path = folder_ / "strings.h5";
  std::size_t size = 0;
  char flags = 0;
  {
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    hdf5::write_string_dataset(file, "case_text", "[run]");
    const hid_t dataset = H5Dopen2(file, "case_text", H5P_DEFAULT);
    const hid_t stored = H5Dget_type(dataset);
    size = H5Tget_size(stored);
    flags = static_cast<char>(H5Tget_strpad(stored) | (H5Tget_cset(stored) << 4));
    H5Tclose(stored);
    H5Dclose(dataset);
    H5Fclose(file);
  }
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  // The datatype message of a version 1 string type: class 3, its padding and character set,
  // then the size in 4 bytes (little-endian).
  ASSERT_LT(size, 256u);
  const std::string type{'\x13', flags, '\0', '\0', static_cast<char>(size), '\0', '\0', '\0'};
  const std::size_t at = bytes.find(type);
  ASSERT_NE(at, std::string::npos);
  ASSERT_EQ(bytes.find(type, at + 1), std::string::npos);
  bytes.replace(at + 4, 4, std::string("\xff\xff\xff\x7f", 4));
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << bytes;
  }
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const std::string message = refusal([&] { (void)hdf5::read_string_dataset(file, "case_text"); });
  H5Fclose(file);
  EXPECT_NE(message.find("dataset case_text claims 1 strings of 2147483647 bytes, more than the "
                         "file's"),
            std::string::npos)
      << message;
}

// fuzz_particle_set: the root group's object header claims 13 GB. HDF5 1.10 allocates what a
// header claims before it checks it against the file (H5C_protect); in Release the open failed
// with "addr overflow" in 0.6 s, the allocation untouched, and under ASan it timed out (hence the
// fuzzers' max_allocation_size_mb). The input's superblock is of version 0 as well, so it is now
// refused before HDF5 opens it (below).
TEST_F(FuzzFindings, AHeaderThatClaimsMoreThanTheFileIsRefused) {
  const auto path = finding("particle_set/root-header-13-gb.h5");
  const std::string message = refusal([&] { (void)read_particle_set(path); });
  EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << message;
  EXPECT_NE(message.find("its HDF5 superblock is of version 0"), std::string::npos) << message;
}

// fuzz_particle_set (the UBSan campaign of session 24): the stored size of the volume's one chunk
// damaged from 68 bytes (8 doubles and the Fletcher32 checksum) to 1 in the chunk index, a
// version 1 B-tree, which has no checksum. HDF5 1.10's Fletcher32 filter then read the checksum
// from before the start of the 1-byte buffer: a segfault in H5_checksum_fletcher32, in Release
// too. A chunk's stored size is now checked against its values and checksum before it is read
// (hdf5::chunk_index_problem), for result files as well.
TEST_F(FuzzFindings, AChunkIndexedShorterThanItsChecksumIsRefused) {
  const auto path = finding("particle_set/chunk-stored-size-1.h5");
  const std::string message = refusal([&] { (void)read_particle_set(path); });
  EXPECT_EQ(message, path.string() +
                         ": 'volume': the chunk at (0) is indexed as 1 bytes, not the 68 its "
                         "values and checksum take (damaged index)");
}

// fuzz_particle_set: the superblock's version byte damaged from 2 to 0 made HDF5 1.10 read the
// file in the older format, which has no checksums, and parse bytes as unchecked object headers
// (a segfault in H5Aexists, in Release too). The superblock is checked before HDF5 opens the
// file (io/hdf5_superblock.hpp); its checksum and the root header's signature as well.
TEST_F(FuzzFindings, ADamagedSuperblockVersionIsRefusedBeforeHdf5ReadsIt) {
  const auto path = finding("particle_set/superblock-version-0.h5");
  const std::string message = refusal([&] { (void)read_particle_set(path); });
  EXPECT_EQ(message.rfind(path.string() + ": particle set format version 1", 0), 0u) << message;
  EXPECT_NE(message.find("its HDF5 superblock is of version 0"), std::string::npos) << message;
  // A byte of the superblock's addresses changed: its checksum no longer holds.
  const auto set = particle_set();
  {
    std::fstream bytes(set, std::ios::in | std::ios::out | std::ios::binary);
    bytes.seekp(30);
    bytes.put('\x7f');
  }
  const std::string checksum = refusal([&] { (void)read_particle_set(set); });
  EXPECT_NE(checksum.find("the superblock's checksum does not match (damaged)"), std::string::npos)
      << checksum;
  // The lookup3 hash of the specification's test vector (Jenkins 2006: "Four score and seven
  // years ago" with initial value 0 hashes to 0x17770551).
  const std::string text = "Four score and seven years ago";
  EXPECT_EQ(hdf5::jenkins_lookup3(
                std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size())),
            0x17770551u);
}

// Reading a numeric attribute that holds several values wrote them all into one double or
// int64 (a stack overflow that AddressSanitizer reports): refused now.
TEST_F(FuzzFindings, AnAttributeOfSeveralValuesIsRefused) {
  const auto path = particle_set();
  const std::array<std::int64_t, 2> versions{1, 1};
  replace_int_attribute(path, "format_version", versions);
  const std::string message = refusal([&] { (void)read_particle_set_header(path); });
  EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << message;
  EXPECT_NE(message.find("attribute format_version holds 2 values, not one"), std::string::npos)
      << message;
}

// A particle count the file cannot hold (a chunked dataset HDF5 never allocated) was allocated
// for before anything was read: refused from the file's size now.
TEST_F(FuzzFindings, AParticleCountTheFileCannotHoldIsRefused) {
  const auto path = particle_set();
  {
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    ASSERT_GE(H5Ldelete(file, "position", H5P_DEFAULT), 0);
    ASSERT_GE(H5Ldelete(file, "volume", H5P_DEFAULT), 0);
    const hsize_t n = 1000000000000ull;
    const auto add = [&](const char* name, int rank, const hsize_t* dims, const hsize_t* chunk) {
      const hid_t space = H5Screate_simple(rank, dims, nullptr);
      const hid_t properties = H5Pcreate(H5P_DATASET_CREATE);
      H5Pset_chunk(properties, rank, chunk);
      const hid_t dataset =
          H5Dcreate2(file, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, properties, H5P_DEFAULT);
      ASSERT_GE(dataset, 0);
      H5Dclose(dataset);
      H5Pclose(properties);
      H5Sclose(space);
    };
    const std::array<hsize_t, 2> position_dims{n, 3}, position_chunk{1024, 3};
    const std::array<hsize_t, 1> volume_dims{n}, volume_chunk{1024};
    add("position", 2, position_dims.data(), position_chunk.data());
    add("volume", 1, volume_dims.data(), volume_chunk.data());
    H5Fclose(file);
  }
  const std::string message = refusal([&] { (void)read_particle_set(path); });
  EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << message;
  EXPECT_NE(message.find("claim 1000000000000 particles"), std::string::npos) << message;
}

// Non-finite positions and volumes are refused with the particle (they became NaN masses).
TEST_F(FuzzFindings, NonFiniteOrNonPositiveVolumesAreRefused) {
  ShapeFill fill;
  fill.x = {Vec<3>(0.0, 0.0, 0.0), Vec<3>(1.0, 0.0, 0.0)};
  fill.volume = {0.5, std::numeric_limits<double>::quiet_NaN()};
  fill.shape_volume = fill.raw_volume = fill.spacing = 1.0;
  const auto path = folder_ / "nan.h5";
  write_particle_set(path, fill, {"cube.stl", "lattice", 1.0, "closed surface"}, true);
  EXPECT_NE(refusal([&] { (void)read_particle_set(path); }).find("'volume' of particle 1 is"),
            std::string::npos);
  fill.volume[1] = 0.5;
  fill.x[0][1] = std::numeric_limits<double>::infinity();
  write_particle_set(path, fill, {"cube.stl", "lattice", 1.0, "closed surface"}, true);
  EXPECT_NE(refusal([&] {
              (void)read_particle_set(path);
            }).find("'position' of particle 0 is not finite"),
            std::string::npos);
}

// fuzz_result_reader: a chunk whose stored size in the chunk index was damaged made HDF5
// allocate and clear 4 GB on each read of the field (seconds a read, gigabytes of memory);
// a chunk indexed past the end of the file is refused before it is read.
TEST_F(FuzzFindings, AChunkIndexedPastTheEndOfTheFileIsRefused) {
  const auto path = finding("result_reader/chunk-past-end.h5");
  const std::string message = refusal([&] { (void)ResultFile(path).verify(); });
  EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << message;
  EXPECT_NE(message.find("past the end of the file"), std::string::npos) << message;
}

/// The message of the GeometryError `read` throws ("" if it throws none).
template <class Read>
std::string geometry_refusal(Read read) {
  try {
    read();
  } catch (const GeometryError& error) {
    return error.what();
  }
  return "";
}

// fuzz_mesh_obj: a polygon of six corners that repeats one reached CGAL's triangulation of a
// wall's polygon, which fails an assertion (Debug) or links null halfedges (Release).
TEST_F(FuzzFindings, AWallPolygonThatRepeatsAVertexIsRefused) {
  const auto path = finding("mesh/open-repeated-vertex.obj");
  const std::string message = geometry_refusal([&] { (void)read_open_triangle_mesh_file(path); });
  EXPECT_EQ(message.rfind(path.string() + ": OBJ face 0 cannot be triangulated", 0), 0u) << message;
}

// fuzz_mesh_off: a quad that repeats a corner; CGAL's triangulation left a face of more than
// three corners, which overflowed the triangle being filled (a stack-buffer-overflow).
TEST_F(FuzzFindings, AWallQuadThatRepeatsAVertexIsRefused) {
  const auto path = finding("mesh/quad-repeated-vertex.off");
  const std::string message = geometry_refusal([&] { (void)read_open_triangle_mesh_file(path); });
  EXPECT_EQ(message.rfind(path.string() + ": OFF face 0 cannot be triangulated", 0), 0u) << message;
}

// fuzz_mesh_obj: a body's face CGAL could not triangulate was left a polygon, and the
// self-intersection check that follows requires triangles (a CGAL precondition).
TEST_F(FuzzFindings, ABodyFaceThatCannotBeTriangulatedIsRefused) {
  const auto path = finding("mesh/closed-untriangulated.obj");
  const std::string message = geometry_refusal([&] { (void)read_triangle_mesh_file(path); });
  EXPECT_EQ(message.rfind(path.string() + ": OBJ has a face that cannot be triangulated", 0), 0u)
      << message;
}

// fuzz_mesh_ply: a property line before any element line (here the element line is damaged)
// made CGAL's PLY reader write through an empty list of elements: a segfault of `shard fill`.
TEST_F(FuzzFindings, APlyPropertyBeforeAnyElementIsRefused) {
  const auto path = finding("mesh/property-before-element.ply");
  for (const bool open : {false, true}) {
    const std::string message = geometry_refusal(
        [&] { (void)(open ? read_open_triangle_mesh_file(path) : read_triangle_mesh_file(path)); });
    EXPECT_EQ(message.rfind(path.string() + ": cannot read it as PLY: PLY header line 4 is a "
                                            "property before any element",
                            0),
              0u)
        << message;
  }
}

// fuzz_mesh_obj: polygons of a wall whose corners coincide once projected on the polygon's
// plane, or whose edges cross, reached CGAL's constrained triangulation (preconditions such as
// `vaa != vbb`, compiled out in Release); our own ear clipping refuses them, naming the face.
TEST_F(FuzzFindings, AWallPolygonCgalCouldNotTriangulateIsRefusedByOurs) {
  const auto coincide = finding("mesh/open-polygon-corners-coincide.obj");
  EXPECT_EQ(geometry_refusal([&] { (void)read_open_triangle_mesh_file(coincide); }),
            coincide.string() +
                ": OBJ face 0 cannot be triangulated: its corners 0 and 3 (0-based) coincide once "
                "projected on its plane");
  const auto crossing = finding("mesh/open-polygon-not-simple.obj");
  EXPECT_EQ(geometry_refusal([&] { (void)read_open_triangle_mesh_file(crossing); }),
            crossing.string() +
                ": OBJ face 0 cannot be triangulated: its edges 0 and 1 (0-based, edge k from "
                "corner k) cross or overlap once projected on its plane: not a simple polygon");
}

// fuzz_mesh_off: a bow tie whose two lobes cancel (a zero Newell normal) as a body's face and as
// a wall's; the body's refusal names the file face id.
TEST_F(FuzzFindings, AFaceOfZeroNormalIsRefusedNamingIt) {
  const auto path = finding("mesh/bow-tie-zero-normal.off");
  EXPECT_EQ(geometry_refusal([&] { (void)read_triangle_mesh_file(path); }),
            path.string() +
                ": OFF has a face that cannot be triangulated: face 1, its normal is zero (its "
                "corners are collinear or its turns cancel)");
  EXPECT_EQ(geometry_refusal([&] { (void)read_open_triangle_mesh_file(path); }),
            path.string() +
                ": OFF face 1 cannot be triangulated: its normal is zero (its corners are "
                "collinear or its turns cancel)");
}

// fuzz_mesh_off: CGAL's OFF scanner converted a negative index to an unsigned one (undefined
// behaviour, File_scanner_OFF.h:751) and read a face's colour past its buffer; Shard's own OFF
// reader refuses both, naming the line.
TEST_F(FuzzFindings, OffIndicesAndCornerCountsAreCheckedNamingTheLine) {
  const auto negative = finding("mesh/negative-index.off");
  const auto past = finding("mesh/corner-count-past-its-line.off");
  for (const bool open : {false, true}) {
    const auto read = [&](const std::filesystem::path& path) {
      (void)(open ? read_open_triangle_mesh_file(path) : read_triangle_mesh_file(path));
    };
    EXPECT_EQ(geometry_refusal([&] { read(negative); }),
              negative.string() +
                  ": cannot read it as OFF: line 11: face 0's vertex index -1 is negative");
    EXPECT_EQ(geometry_refusal([&] { read(past); }),
              past.string() +
                  ": cannot read it as OFF: line 7: face 0 lists 8 corners, but its line holds 2 "
                  "numbers after the count");
  }
}

// fuzz_mesh_ply: a body whose points all lie on a line (the y and z properties are misnamed) has
// only faces of no area; CGAL's orientation of the surface failed an assertion on them
// (orientation.h:117). Refused as flat faces now; as a wall, the rigid surface names them.
TEST_F(FuzzFindings, ABodyOfFlatFacesIsRefusedBeforeItIsOriented) {
  const auto path = finding("mesh/collinear-body.ply");
  const std::string message = geometry_refusal([&] { (void)read_triangle_mesh_file(path); });
  EXPECT_EQ(message.rfind(path.string() + ": PLY has 10 flat faces: three collinear corners, "
                                          "no area (faces 0 at",
                          0),
            0u)
      << message;
  EXPECT_NE(message.find("shard fill --repair"), std::string::npos) << message;
  // The repair removes every face, and the empty mesh went on to CGAL's orientation (a null
  // dereference).
  EXPECT_EQ(geometry_refusal([&] { (void)read_triangle_mesh_file(path, true); }),
            path.string() + ": PLY holds only faces of no area (the repair removed them all)");
}

// Found replaying the findings with the repair on: a flat tetrahedron (its four corners in one
// plane) went to CGAL's autorefinement, whose orientation step fails the assertion
// `orientation_3(p1, p2, p3, p4) != COPLANAR`; refused as a flat component, with or without repair.
TEST_F(FuzzFindings, AFlatComponentIsRefusedBeforeAutorefinement) {
  const auto path = folder_ / "flat.off";
  std::ofstream(path) << "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n"
                         "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  for (const bool repair : {false, true})
    EXPECT_EQ(geometry_refusal([&] { (void)read_triangle_mesh_file(path, repair); }),
              path.string() +
                  ": OFF has 1 flat component: every point in one plane, no volume enclosed "
                  "(face 0 at (0.333333, 0.333333, 0))");
}

// fuzz_mesh_ply: headers CGAL's PLY reader takes as they come -- an element count followed by
// junk ("8ply"), a damaged format line, an element count or a binary list length the file cannot
// hold -- made it allocate past 2 GB or loop for over 10 s; the header (and a binary file's list
// lengths) are checked first, naming the line or the element.
TEST_F(FuzzFindings, PlyHeadersAreCheckedBeforeCgalReadsThem) {
  const auto count = finding("mesh/malformed-element-count.ply");
  const auto format = finding("mesh/malformed-format-line.ply");
  // A binary face's list length damaged: CGAL allocated by it (past 2 GB).
  const auto list = finding("mesh/list-length-past-the-end.ply");
  const auto large = folder_ / "large.ply";
  std::ofstream(large) << "ply\nformat ascii 1.0\nelement vertex 1000000000000\n"
                          "property float x\nproperty float y\nproperty float z\nelement face 1\n"
                          "property list uchar int vertex_indices\nend_header\n0 0 0\n3 0 0 0\n";
  for (const bool open : {false, true}) {
    const auto read = [&](const std::filesystem::path& path) {
      (void)(open ? read_open_triangle_mesh_file(path) : read_triangle_mesh_file(path));
    };
    EXPECT_EQ(geometry_refusal([&] { read(count); }),
              count.string() +
                  ": cannot read it as PLY: PLY header line 3 is not 'element NAME "
                  "COUNT' with a whole number COUNT");
    EXPECT_EQ(geometry_refusal([&] { read(format); }),
              format.string() +
                  ": cannot read it as PLY: PLY header line 2 is not 'format "
                  "ascii|binary_little_endian|binary_big_endian 1.0'");
    EXPECT_EQ(geometry_refusal([&] { read(list); }),
              list.string() +
                  ": cannot read it as PLY: PLY element 0 of header line 7 has a list of "
                  "1634035807 items, more than the 152 bytes left can hold");
    EXPECT_EQ(geometry_refusal([&] { read(large); }),
              large.string() +
                  ": cannot read it as PLY: PLY header line 3 claims 1000000000000 elements, more "
                  "than the 14 bytes after the header can hold (truncated?)");
  }
}

// ASCII PLY list lengths were taken as they came: CGAL resized each list to the length it read (a
// count of 10^9: 4 GB; a negative one: 2^64 - 1) and read the following lines' numbers as the
// list's items. Each line is now checked before CGAL reads the file, naming it.
TEST_F(FuzzFindings, AsciiPlyListsAreCheckedNamingTheLine) {
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 4\nproperty list COUNT int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
  const auto write = [&](const std::string& name, const std::string& count,
                         const std::string& first_face) {
    std::string text = header;
    text.replace(text.find("COUNT"), 5, count);
    const auto path = folder_ / name;
    std::ofstream(path) << text << first_face << "\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
    return path;
  };
  const auto refused = [](const std::filesystem::path& path, const std::string& problem) {
    for (const bool open : {false, true})
      EXPECT_EQ(geometry_refusal([&] {
                  (void)(open ? read_open_triangle_mesh_file(path) : read_triangle_mesh_file(path));
                }),
                path.string() + ": cannot read it as PLY: PLY line 14 (face 0 of header line 7) " +
                    problem);
  };
  // The well-formed tetrahedron is read.
  EXPECT_EQ(read_triangle_mesh_file(write("good.ply", "uchar", "3 0 2 1")).triangles.size(), 4u);
  refused(write("long.ply", "uchar", "4 0 2 1"),
          "has a list vertex_indices of 4 items, but 3 numbers follow it");
  refused(write("huge.ply", "int", "1000000000 0 2 1"),
          "has a list vertex_indices of 1000000000 items, but 3 numbers follow it");
  refused(write("wide.ply", "uchar", "300 0 2 1"),
          "has a list vertex_indices of 300 items, more than its length type holds");
  refused(write("negative.ply", "int", "-1 0 2 1"),
          "has a list vertex_indices of negative length -1");
  refused(write("index.ply", "uchar", "3 0 2 4"),
          "has vertex index '4', not one of the 4 vertices (0 to 3)");
  refused(write("below.ply", "uchar", "3 0 -2 1"),
          "has vertex index '-2', not one of the 4 vertices (0 to 3)");
  refused(write("short.ply", "uchar", "3 0 2 1 7"),
          "has 5 numbers, 1 more than its properties take");
  refused(write("word.ply", "uchar", "x 0 2 1"),
          "has 'x' for the length of its list vertex_indices, not a whole number");
  // A vertex line short of a coordinate, and a file that ends before its last face.
  const auto vertex = folder_ / "vertex.ply";
  std::string text = header;
  text.replace(text.find("COUNT"), 5, "uchar");
  text.replace(text.find("0 0 1\n"), 6, "0 0\n");
  std::ofstream(vertex) << text << "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  EXPECT_EQ(geometry_refusal([&] { (void)read_triangle_mesh_file(vertex); }),
            vertex.string() +
                ": cannot read it as PLY: PLY line 13 (vertex 3 of header line 3) "
                "ends before its property z");
  const auto truncated = folder_ / "truncated.ply";
  text = header;
  text.replace(text.find("COUNT"), 5, "uchar");
  std::ofstream(truncated) << text << "3 0 2 1\n3 0 1 3\n3 0 3 2\n";
  EXPECT_EQ(geometry_refusal([&] { (void)read_triangle_mesh_file(truncated); }),
            truncated.string() +
                ": cannot read it as PLY: PLY ends before (face 3 of header line "
                "7) (truncated)");
}

/// The volume of the union of the parts of an OBJ file of convex parts (each connected
/// component, by shared vertices, a convex polyhedron), estimated on the midpoints of an n^3 grid
/// over the bounding box: a point is inside a part when it lies on the inner side of each of the
/// part's face planes (the side of the part's centroid). Independent of the reader and of CGAL.
double convex_parts_union_volume(const std::filesystem::path& path, int n) {
  std::vector<Vec<3>> points;
  std::vector<std::vector<std::size_t>> faces;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string kind;
    words >> kind;
    if (kind == "v") {
      Vec<3> x;
      words >> x[0] >> x[1] >> x[2];
      points.push_back(x);
    } else if (kind == "f") {
      std::vector<std::size_t>& face = faces.emplace_back();
      for (std::string corner; words >> corner;)
        face.push_back(std::stoul(corner) - 1);
    }
  }
  std::vector<std::size_t> part(points.size());
  std::iota(part.begin(), part.end(), std::size_t{0});
  const auto root = [&](std::size_t v) {
    while (part[v] != v)
      v = part[v] = part[part[v]];
    return v;
  };
  for (const auto& face : faces)
    for (const std::size_t v : face)
      part[root(v)] = root(face[0]);
  struct Plane {
    Vec<3> point, normal;
  };
  std::map<std::size_t, std::vector<Plane>> planes;
  std::map<std::size_t, std::pair<Vec<3>, int>> centroid;
  for (std::size_t v = 0; v < points.size(); ++v) {
    auto& [sum, count] = centroid.try_emplace(root(v), Vec<3>::Zero(), 0).first->second;
    sum += points[v];
    ++count;
  }
  for (const auto& face : faces) {
    const Vec<3>& a = points[face[0]];
    const Vec<3> normal = (points[face[1]] - a).cross(points[face[2]] - a);
    if (normal.norm() == 0.0) continue;
    const auto& [sum, count] = centroid.at(root(face[0]));
    const double side = (sum / count - a).dot(normal) >= 0.0 ? 1.0 : -1.0;
    planes[root(face[0])].push_back({a, side * normal});
  }
  Vec<3> low = points[0], high = points[0];
  for (const Vec<3>& x : points) {
    low = low.cwiseMin(x);
    high = high.cwiseMax(x);
  }
  const Vec<3> cell = (high - low) / n;
  std::size_t inside = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Vec<3> x = low + Vec<3>(i + 0.5, j + 0.5, k + 0.5).cwiseProduct(cell);
        for (const auto& [r, bounds] : planes)
          if (std::all_of(bounds.begin(), bounds.end(), [&](const Plane& plane) {
                return (x - plane.point).dot(plane.normal) >= 0.0;
              })) {
            ++inside;
            break;
          }
      }
  return static_cast<double>(inside) * cell.prod();
}

/// A copy of the 1D shock tube result of the fuzzers' corpus in `folder`, with the bytes at
/// the given offsets replaced.
std::filesystem::path damaged_result(const std::filesystem::path& folder, const std::string& name,
                                     std::initializer_list<std::pair<std::streamoff, char>> bytes) {
  const char* root = std::getenv("SHARD_SOURCE_DIR");
  if (root == nullptr) root = SHARD_DEFAULT_SOURCE_DIR;
  const auto path = folder / name;
  std::filesystem::copy_file(std::filesystem::path(root) / "tests" / "fuzz" / "corpus" /
                                 "result_reader" / "shock-tube-1d.h5",
                             path, std::filesystem::copy_options::overwrite_existing);
  std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
  for (const auto& [offset, value] : bytes) {
    file.seekp(offset);
    file.put(value);
  }
  return path;
}

// Result files' superblocks are checked before HDF5 opens them (io/hdf5_superblock.hpp), as
// particle sets' are: results since the HDF5 1.8 format have a version 2 superblock with a
// checksum. In Release, HDF5 1.10 refused each of these damages too, but with its own words
// ("bad byte number in an address", "bad object header version number" once the file was open);
// a version byte damaged to 0 is one HDF5 would read in the format without checksums.
TEST_F(FuzzFindings, ADamagedResultSuperblockIsRefusedBeforeHdf5OpensIt) {
  const auto good = damaged_result(folder_, "good.h5", {});
  EXPECT_EQ(hdf5::check_superblock(good).version, 2);
  EXPECT_NO_THROW((void)ResultFile(good));
  const auto refused = [](const std::filesystem::path& path, const std::string& problem) {
    EXPECT_EQ(refusal([&] { (void)ResultFile(path); }), path.string() + ": superblock: " + problem);
  };
  // The version byte (offset 8) damaged to 0 or 1: the bytes after it are a version 2 one's.
  refused(damaged_result(folder_, "v0.h5", {{8, '\0'}}),
          "the superblock's version is 0, but its bytes 9 to 12 are not the zeros of that format "
          "(8, 8, 0, 0): a damaged version byte");
  refused(damaged_result(folder_, "v1.h5", {{8, '\1'}}),
          "the superblock's version is 1, but its bytes 9 to 12 are not the zeros of that format "
          "(8, 8, 0, 0): a damaged version byte");
  refused(damaged_result(folder_, "v7.h5", {{8, '\7'}}),
          "the superblock's version is 7, not the 2 this format is written in (damaged, or not "
          "written by this build)");
  // A byte of the end-of-file address, and one of the root group's address: the checksum.
  refused(damaged_result(folder_, "eof.h5", {{30, '\x7f'}}),
          "the superblock's checksum does not match (damaged)");
  refused(damaged_result(folder_, "root.h5", {{37, '\x40'}}),
          "the superblock's checksum does not match (damaged)");
  // The root group's object header (at 0x61 in this file) without its signature.
  refused(damaged_result(folder_, "ohdr.h5", {{0x61, 'X'}}),
          "the root group has no version 2 object header (damaged)");
  // A version 0 superblock of the older format's layout (its sizes of offsets and lengths,
  // bytes 13 and 14, 2, 4 or 8) is refused before HDF5 reads it: that format has no checksums.
  const auto older = damaged_result(folder_, "older.h5",
                                    {{8, '\0'}, {9, '\0'}, {10, '\0'}, {13, '\x08'}, {14, '\x08'}});
  EXPECT_TRUE(hdf5::check_superblock(older).older_format_problem.empty());
  const std::string message = refusal([&] { (void)ResultFile(older); });
  EXPECT_EQ(
      message.rfind(
          older.string() + ": superblock: the file is in the HDF5 format without checksums", 0),
      0u)
      << message;
  EXPECT_FALSE(ResultFile::is_result_file(older));
}

/// The address of the object header that the link `object` of the file at `path` points to.
std::streamoff header_address(const std::filesystem::path& path, const char* object) {
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  H5L_info_t info{};
  EXPECT_GE(H5Lget_info(file, object, &info, H5P_DEFAULT), 0) << object;
  H5Fclose(file);
  return static_cast<std::streamoff>(info.u.address);
}

// HDF5 1.10 tells a version 2 object header (checksummed) from a version 1 one (not) by its
// signature "OHDR" alone: a signature damaged so that its first byte reads 1 made it parse the
// header's bytes unchecked (here it then refused them as "actual len exceeds EOA", in its own
// words). The headers on the way to every object the reader opens are now checked first
// (io/hdf5_object_headers.hpp), the groups' as well as the datasets'.
TEST_F(FuzzFindings, AResultObjectHeaderWithADamagedSignatureIsRefusedBeforeHdf5ParsesIt) {
  const auto good = damaged_result(folder_, "good.h5", {});
  for (const char* object :
       {"/steps", "/steps/000000", "/steps/000000/position", "/diagnostics", "/case"}) {
    const auto path = damaged_result(folder_, "header.h5", {{header_address(good, object), '\1'}});
    const std::string message = refusal([&] {
      const ResultFile result(path);
      (void)result.case_text();
      (void)result.read_diagnostics();
      (void)result.read_field(0, "position");
    });
    EXPECT_EQ(message, path.string() + ": " + object + ": the object header of " + object +
                           " is not a version 2 header (its signature is damaged)");
  }
}

// The repair's class of faults, which a trial build reading with the repair found in
// fuzz_mesh_obj (those inputs were not kept), reproduced by generated inputs: 2 to 4 boxes (and a
// few tetrahedra) whose corners lie on a grid of 0.25, so that their faces overlap in one plane,
// edges lie on faces and corners on edges. CGAL 5.5's experimental autorefinement failed its
// assertions on 84 of 400 such inputs, and a Release build (assertions compiled out) segfaulted
// on 30, ran past 20 s on 1 and threw CGAL's exceptions ("Non-handled triple intersection of
// input triangles"), which name no file, on 48. Such contacts were then refused before
// autorefinement; now the parts are first moved apart by a millionth of the size, so that they
// cross in general position, and the crossing parts turned outward (two of these inputs have a
// part turned inward, which autorefinement took for a cavity: 0.305 instead of 0.863). Each is
// repaired into the union of its parts, whose volume is estimated independently here: the parts
// are boxes and tetrahedra, convex, so a point is inside one when it is on the inner side of each
// of its faces' planes (the midpoints of a 120^3 grid over the bounding box; the estimate's own
// error is a few 1e-3). Without the repair the surface is refused, with the repair hint.
TEST_F(FuzzFindings, TouchingPartsAreMovedApartAndRepairedIntoTheirUnion) {
  for (const char* name :
       {"repair-vertex-node-segfault.obj", "repair-vertex-node-hang.obj",
        "repair-triple-intersection.obj", "repair-left-turn-segfault.obj",
        "repair-segments-segfault.obj", "repair-coincident-vertices-segfault.obj",
        "repair-coplanar-orientation.obj"}) {
    const auto path = finding(std::string("mesh/") + name);
    MeshRepairReport report;
    const TriangleSurface repaired = read_triangle_mesh_file(path, true, &report);
    EXPECT_GT(report.moved_parts, 0u) << name;
    EXPECT_GT(report.self_intersections, 0u) << name;
    const double union_volume = convex_parts_union_volume(path, 120);
    EXPECT_NEAR(enclosed_volume(repaired), union_volume, 1e-2 * union_volume) << name;
    const std::string plain = geometry_refusal([&] { (void)read_triangle_mesh_file(path); });
    EXPECT_EQ(plain.rfind(path.string() + ": OBJ has ", 0), 0u) << plain;
    EXPECT_NE(plain.find("shard fill --repair"), std::string::npos) << plain;
  }
  // Two unit cubes, the second moved by half along x: four of their faces overlap in the planes
  // y = 0, y = 1, z = 0 and z = 1; moved apart, they are repaired into their union, of volume 1.5
  // to the move's order (1e-6 of the size). Moved also by 0.25 along y and 0.375 along z, they
  // cross in general position and are repaired without a move, of volume 2 - 0.5 * 0.75 * 0.625.
  // The second cube turned inside out is turned back, and the union is the same.
  const auto write_boxes = [&](const std::string& name, double dy, double dz, bool inward) {
    const auto path = folder_ / name;
    std::ofstream out(path);
    for (const double x0 : {0.0, 0.5}) {
      const double y0 = x0 > 0.0 ? dy : 0.0;
      const double z0 = x0 > 0.0 ? dz : 0.0;
      for (const double z : {z0, z0 + 1.0})
        for (const auto& [x, y] :
             {std::pair{x0, y0}, {x0 + 1.0, y0}, {x0 + 1.0, y0 + 1.0}, {x0, y0 + 1.0}})
          out << "v " << x << " " << y << " " << z << "\n";
    }
    for (const int o : {0, 8})
      for (const auto& [a, b, c] : {std::array{0, 2, 1},
                                    {0, 3, 2},
                                    {4, 5, 6},
                                    {4, 6, 7},
                                    {0, 1, 5},
                                    {0, 5, 4},
                                    {1, 2, 6},
                                    {1, 6, 5},
                                    {2, 3, 7},
                                    {2, 7, 6},
                                    {3, 0, 4},
                                    {3, 4, 7}}) {
        if (inward && o == 8)
          out << "f " << a + o + 1 << " " << c + o + 1 << " " << b + o + 1 << "\n";
        else
          out << "f " << a + o + 1 << " " << b + o + 1 << " " << c + o + 1 << "\n";
      }
    return path;
  };
  for (const bool inward : {false, true}) {
    MeshRepairReport report;
    const TriangleSurface coplanar = read_triangle_mesh_file(
        write_boxes(inward ? "coplanar-inward.obj" : "coplanar.obj", 0.0, 0.0, inward), true,
        &report);
    EXPECT_EQ(report.moved_parts, 1u);
    EXPECT_GT(report.largest_move, 0.0);
    EXPECT_LT(report.largest_move, 1e-5);
    EXPECT_EQ(report.turned_parts, inward ? 1u : 0u);
    EXPECT_NEAR(enclosed_volume(coplanar), 1.5, 1e-5);
    EXPECT_NE(report.summary().find("1 part moved by up to "), std::string::npos)
        << report.summary();
  }
  MeshRepairReport report;
  const TriangleSurface crossing =
      read_triangle_mesh_file(write_boxes("crossing.obj", 0.25, 0.375, false), true, &report);
  EXPECT_GT(report.self_intersections, 0u);
  EXPECT_EQ(report.moved_parts, 0u);
  EXPECT_NEAR(enclosed_volume(crossing), 2.0 - 0.5 * 0.75 * 0.625, 1e-12);
}

// Two unit cubes side by side, [0, 1]^3 and [1, 2] x [0, 1]^2, written as quadrilaterals: the
// face x = 1 is each cube's, in opposite orientations. The repair removes both (the union has no
// face there) and the surface is the box [0, 2] x [0, 1]^2; without the repair the shared face
// is refused (its edges have four faces). Written as triangles with different diagonals on that
// face, the two cubes are one part through their shared corners, whose edges on that face are
// not shared as whole edges: refused as before, not repaired.
TEST_F(FuzzFindings, AFaceTwoTouchingPartsShareIsRemovedByTheRepair) {
  const auto path = folder_ / "side-by-side.obj";
  {
    std::ofstream out(path);
    for (const double x0 : {0.0, 1.0})
      for (const double z : {0.0, 1.0})
        for (const auto& [x, y] : {std::pair{x0, 0.0}, {x0 + 1.0, 0.0}, {x0 + 1.0, 1.0}, {x0, 1.0}})
          out << "v " << x << " " << y << " " << z << "\n";
    for (const int o : {0, 8})
      for (const auto& q : {std::array{0, 3, 2, 1},
                            {4, 5, 6, 7},
                            {0, 1, 5, 4},
                            {1, 2, 6, 5},
                            {2, 3, 7, 6},
                            {3, 0, 4, 7}})
        out << "f " << q[0] + o + 1 << " " << q[1] + o + 1 << " " << q[2] + o + 1 << " "
            << q[3] + o + 1 << "\n";
  }
  MeshRepairReport report;
  const TriangleSurface box = read_triangle_mesh_file(path, true, &report);
  EXPECT_EQ(report.shared_faces, 1u);
  EXPECT_EQ(report.moved_parts, 0u);
  EXPECT_NEAR(enclosed_volume(box), 2.0, 1e-12);
  EXPECT_NE(report.summary().find("1 face two touching parts shared removed (both sides)"),
            std::string::npos)
      << report.summary();
  const std::string plain = geometry_refusal([&] { (void)read_triangle_mesh_file(path); });
  EXPECT_NE(plain.find("non-manifold edges"), std::string::npos) << plain;

  const auto triangles = folder_ / "side-by-side-triangles.obj";
  {
    std::ofstream out(triangles);
    for (const double x0 : {0.0, 1.0})
      for (const double z : {0.0, 1.0})
        for (const auto& [x, y] : {std::pair{x0, 0.0}, {x0 + 1.0, 0.0}, {x0 + 1.0, 1.0}, {x0, 1.0}})
          out << "v " << x << " " << y << " " << z << "\n";
    // Cube 0's face x = 1 (corners 1, 2, 6, 5) split along 1-6, cube 1's (8, 12, 15, 11) along
    // 11-12: the two triangulations overlap in one plane, and no triangle repeats another.
    for (const auto& t :
         {std::array{0, 2, 1}, {0, 3, 2},   {4, 5, 6},    {4, 6, 7},    {0, 1, 5},   {0, 5, 4},
          {1, 2, 6},           {1, 6, 5},   {2, 3, 7},    {2, 7, 6},    {3, 0, 4},   {3, 4, 7},
          {8, 10, 9},          {8, 11, 10}, {12, 13, 14}, {12, 14, 15}, {8, 9, 13},  {8, 13, 12},
          {9, 10, 14},         {9, 14, 13}, {10, 11, 15}, {10, 15, 14}, {11, 8, 12}, {11, 12, 15}})
      out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  }
  const std::string refused =
      geometry_refusal([&] { (void)read_triangle_mesh_file(triangles, true); });
  EXPECT_EQ(refused.rfind(triangles.string() + ": OBJ has ", 0), 0u) << refused;
  EXPECT_NE(refused.find("cannot be repaired"), std::string::npos) << refused;
}

// fuzz_mesh_obj_repair: autorefinement's output is not promised to be a closed manifold surface.
// Here (two overlapping boxes, one with a corner moved) it left a vertex where two sheets meet,
// and the reader before went on to orient and fill it ("repaired", 16 triangles); the mesh is now
// checked again after autorefinement, as a file's is.
TEST_F(FuzzFindings, WhatAutorefinementLeavesIsCheckedAgain) {
  const auto path = finding("mesh/repair-non-manifold-after-autorefinement.obj");
  const std::string message = geometry_refusal([&] { (void)read_triangle_mesh_file(path, true); });
  EXPECT_EQ(message.rfind(path.string() + ": OBJ has 1 non-manifold vertex: separate sheets of "
                                          "faces meet at a point (faces 2 at",
                          0),
            0u)
      << message;
  EXPECT_TRUE(message.ends_with("(left after autorefinement: cannot be repaired)")) << message;
}

}  // namespace
}  // namespace shard
