#pragma once
// A check of the object headers on the way to an object of an HDF5 file, made on the bytes
// before HDF5 reads them. In the HDF5 1.8 file format every object header is of version 2: it
// starts with the signature "OHDR" and carries a checksum, which HDF5 1.10 verifies. But HDF5
// tells the two versions apart by that signature alone: a header whose signature is damaged so
// that its first byte reads 1 is parsed as a version 1 header, which has no checksum, and its
// damaged bytes are then trusted. The links that lead to a header are themselves checksummed
// (they lie in the parent's version 2 header, or in its fractal heap and B-tree), so the address
// a link gives is as written. Layout: HDF5 File Format Specification, version 3.0, "Version 2
// Object Header".

#include <hdf5.h>

#include <filesystem>
#include <string>
#include <string_view>

namespace shard::hdf5 {

/// Checks, for each link on the path `object` from the root of `file` ("/steps/000000/position":
/// /steps, /steps/000000 and /steps/000000/position), that the object header the link points to
/// begins with "OHDR", reading 4 bytes of `path` (the file's name on disk; no user block, as
/// Shard writes its files) at the link's address. Returns an empty string, or the problem
/// ("the object header of /steps/000000 is not a version 2 header (its signature is damaged)").
/// A link that does not exist, or that HDF5 cannot look up, ends the check without a problem:
/// opening it refuses it, with HDF5's reason. Soft
/// and external links, which Shard does not write, are a problem.
std::string object_headers_problem(hid_t file, const std::filesystem::path& path,
                                   std::string_view object);

}  // namespace shard::hdf5
