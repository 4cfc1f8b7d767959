#pragma once
// Damage done to a result file on purpose, for the tests of the readers' checks
// (docs/results.md, "What the readers check"): bytes flipped inside a dataset's stored values or
// inside an object header (found through HDF5, then changed behind its back), a truncated file,
// and, through the HDF5 API (so that every checksum stays valid), a dataset of the wrong size, a
// value out of range and a missing dataset. Also the copy of a result in the layout of files
// written before checksums, which the readers must still read.

#include <cstddef>
#include <filesystem>
#include <string>

namespace shard::testing {

/// Flips bit 4 of `count` bytes (every bit with `invert`) in the middle of the stored values of
/// dataset `object` ("/steps/000003/mass"), where H5Dget_offset (contiguous) or
/// H5Dget_chunk_info (chunked: the values written into the first chunk) says they are. Throws
/// std::runtime_error when the dataset stores too few bytes.
void flip_dataset_bytes(const std::filesystem::path& file, const std::string& object,
                        std::size_t count = 4, bool invert = false);

/// Flips bit 4 of one byte of the object header of `object` (a group or dataset), 16 bytes past
/// its start (H5Oget_info), where the header's messages are.
void flip_header_byte(const std::filesystem::path& file, const std::string& object);

/// Cuts the file to `fraction` of its size.
void truncate_file(const std::filesystem::path& file, double fraction);

/// Replaces dataset `object` by one with `rows_removed` rows fewer (the first rows of the
/// values), with the same attributes and storage: a dataset of the wrong size.
void shorten_dataset(const std::filesystem::path& file, const std::string& object,
                     std::size_t rows_removed);

/// Replaces the chunked dataset `object` by one of the same shape, storage and attributes whose
/// chunks were never written, as a damaged chunk index leaves it: HDF5 reads its values as
/// zeros without an error.
void drop_chunks(const std::filesystem::path& file, const std::string& object);

/// Writes `value` at element `index` (C order) of dataset `object`, converted to its type.
void set_value(const std::filesystem::path& file, const std::string& object, std::size_t index,
               double value);

/// Removes the link `object`.
void remove_link(const std::filesystem::path& file, const std::string& object);

/// Copies result `source` into `target` as files were written before checksums: HDF5's earliest
/// file format, every dataset contiguous and unfiltered (the extendible tables chunked, without
/// filter), string attributes and /case variable-length strings. Hard links stay hard links.
void write_legacy_copy(const std::filesystem::path& source, const std::filesystem::path& target);

}  // namespace shard::testing
