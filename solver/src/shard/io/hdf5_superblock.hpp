#pragma once
// A check of an HDF5 file's superblock and root object header, made on the bytes before HDF5
// opens the file, for the formats Shard writes in the HDF5 1.8 file format (particle sets since
// version 2: docs/preprocessor.md). HDF5 1.10 verifies the checksums of version 2 superblocks
// and object headers, but it takes the superblock's version from the file: a damaged version
// byte (2 to 0) makes it read the file as the older format, which has no checksums, and parse
// the bytes as unchecked headers, a segfault in H5Aexists (found by fuzz_particle_set). Layout:
// HDF5 File Format Specification, version 3.0, "Superblock" (format version 2) and "Version 2
// Object Header".

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace shard::hdf5 {

/// Bob Jenkins's lookup3 hash ("hashlittle", lookup3.c, 2006), the checksum of HDF5's metadata
/// (the file format specification, "Checksums"), with initial value 0.
std::uint32_t jenkins_lookup3(std::span<const std::uint8_t> bytes);

/// What check_superblock found.
struct SuperblockCheck {
  bool hdf5 = false;    ///< whether the file starts with the HDF5 signature (48 bytes at least)
  int version = -1;     ///< the superblock's version byte (when hdf5)
  std::string problem;  ///< empty when the superblock and the root header are as written
  /// For a superblock of version 0 or 1 (the format before HDF5 1.8, which has no checksums):
  /// empty when the bytes that format fixes hold (the free-space, root symbol table entry and
  /// shared header versions 0, the reserved byte 0, offsets and lengths of 2, 4 or 8 bytes), else
  /// what does not. A version 2 superblock whose version byte was damaged to 0 or 1 fails it (its
  /// bytes 9 and 10 are the sizes, 8 and 8).
  std::string older_format_problem;
};

/// Checks the file at path: an HDF5 superblock of version 2 or 3 (8-byte offsets and lengths)
/// whose checksum holds, whose root object header address lies in the file and holds a version
/// 2 object header ("OHDR"). `problem` says what is not ("the superblock's version is 0, not the
/// 2 this format is written in"). Reads 48 bytes, and 4 at the root header. For versions 0 and 1,
/// older_format_problem says whether the superblock is one of that format (HDF5 File Format
/// Specification, version 3.0, "Superblock", format versions 0 and 1).
SuperblockCheck check_superblock(const std::filesystem::path& path);

}  // namespace shard::hdf5
