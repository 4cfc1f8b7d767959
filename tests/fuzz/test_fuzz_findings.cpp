// What the fuzzers of the HDF5 readers (particle sets and results, tests/fuzz) found, kept as
// unit tests of the normal build (docs/testing.md, "Fuzzing"): each input a harness saved
// (tests/fuzz/findings/<harness>/) or the defect it pointed to, rebuilt here, must now be refused
// with a message that names the file and says what is wrong, never a crash, a hang, an overflow
// or an allocation sized by the damage. The mesh readers' are in test_mesh_findings.cpp.

#include <gtest/gtest.h>
#include <hdf5.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "shard/case/particle_set_header.hpp"
#include "shard/io/hdf5_superblock.hpp"
#include "shard/io/hdf5_support.hpp"
#include "shard/io/result_file.hpp"
#include "shard/preprocessor/particle_set_file.hpp"

#include "fuzz_findings.hpp"

namespace shard {
namespace {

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

}  // namespace
}  // namespace shard
