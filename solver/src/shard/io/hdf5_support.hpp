#pragma once
// A thin checked layer over the HDF5 C API for the result writer and reader: owning identifiers,
// calls that throw std::runtime_error (with HDF5's own reason) instead of returning -1, the
// string and number attributes the result format uses, and the checksummed storage of its
// datasets (docs/results.md, "Integrity").

#include <hdf5.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace shard::hdf5 {

/// An owning HDF5 identifier: closes it with the matching H5?close on destruction.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer close) : id_(id), close_(close) {}
  ~Handle() { reset(); }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : id_(other.id_), close_(other.close_) { other.id_ = -1; }
  Handle& operator=(Handle&& other) noexcept;

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  /// Closes now; throws if HDF5 reports an error (a failed file close can lose data).
  void close();
  /// Closes without reporting errors (destructors).
  void reset() noexcept;

 private:
  hid_t id_ = -1;
  Closer close_ = nullptr;
};

/// Turns HDF5's automatic error printing off while alive (library code does not print; the
/// reason goes into the exception instead) and restores the previous handler afterwards.
class ErrorSilencer {
 public:
  ErrorSilencer();
  ~ErrorSilencer();
  ErrorSilencer(const ErrorSilencer&) = delete;
  ErrorSilencer& operator=(const ErrorSilencer&) = delete;

 private:
  H5E_auto2_t function_ = nullptr;
  void* data_ = nullptr;
};

/// Turns HDF5's automatic error printing off for the rest of the process (the command line does
/// it first thing): every error reaches the user through an exception instead. It also keeps
/// HDF5 1.10 from printing "infinite loop closing library" at exit after a failed metadata
/// checksum, when it still holds part of the damaged file internally.
void turn_off_error_printing();

/// Throws std::runtime_error("what: <HDF5's reason>") and clears the HDF5 error stack.
[[noreturn]] void fail(const std::string& what);
/// Throws through fail() when status < 0.
void check(herr_t status, const std::string& what);
/// Wraps a new identifier, throwing through fail() when it is invalid.
Handle checked(hid_t id, Handle::Closer close, const std::string& what);

Handle open_group(hid_t location, const std::string& name);
Handle open_dataset(hid_t location, const std::string& name);
/// Whether `name` (a path whose groups exist) is a link; throws through fail() when HDF5 cannot
/// tell (a damaged group header or link index), so that damage never reads as absence.
bool link_exists(hid_t location, const std::string& name);

/// How a dataset's values are stored. `none`: contiguous, as written. `fletcher32`: in chunks of
/// about kChunkBytes, each with HDF5's Fletcher32 checksum filter, so that a reader is told when
/// the stored bytes changed (H5Dread fails with "data error detected by Fletcher32 checksum").
enum class Checksum { none, fletcher32 };

/// The target size of a checksummed dataset's chunks: whole rows of the first dimension, at
/// least one row, so a field of up to about 128k particles (scalars) is a single chunk.
inline constexpr std::size_t kChunkBytes = std::size_t{1} << 20;

/// The chunk shape for a dataset of shape `dims` whose values take `value_bytes` bytes: the
/// trailing dimensions whole, and the rows split into as few chunks of equal rows as keep each
/// within kChunkBytes (at least one row a chunk).
std::vector<hsize_t> chunk_shape(std::span<const hsize_t> dims, std::size_t value_bytes);

/// File access properties that select the HDF5 1.8 file format (readable by HDF5 1.8 and later),
/// whose superblock, object headers (with their attributes and links) and heaps carry checksums:
/// what Shard's results and particle sets are written in.
Handle checksummed_format_access();

/// Dataset creation properties for `checksum`: the default (contiguous) for none or an empty
/// dataset, else chunks of chunk_shape() with the Fletcher32 filter.
Handle dataset_creation(std::span<const hsize_t> dims, hid_t file_type, Checksum checksum);

/// A dataset of shape `dims` written in one go from `data` (memory type `memory_type`, stored as
/// `file_type`), contiguous or checksummed in chunks (Checksum). Result steps are written once
/// and read whole.
Handle write_dataset(hid_t location, const std::string& name, hid_t memory_type, hid_t file_type,
                     std::span<const hsize_t> dims, const void* data,
                     Checksum checksum = Checksum::none);

/// Whether a dataset is stored with the Fletcher32 checksum filter.
bool has_fletcher32(hid_t dataset);
/// For a chunked dataset, the first chunk of its shape that its chunk index (a version 1 B-tree,
/// which has no checksum) does not hold, or holds marked as unfiltered, described as "the chunk
/// at (0, 0) is missing from the dataset's chunk index"; empty when every chunk is there, for a
/// contiguous dataset, and with HDF5 before 1.10.5 (no H5Dget_chunk_info_by_coord). HDF5 reads
/// a chunk it cannot find as zeros without an error, so a reader asks first. A chunk indexed past
/// the end of the file is refused too ("the chunk at (0) is indexed as N bytes at A, past the end
/// of the file"): HDF5 would allocate and clear its damaged stored size on every read. So is a
/// chunk whose stored size is not its values' and checksum's, for a dataset whose only filter is
/// Fletcher32 (how Shard writes them), or under the checksum's 4 bytes with other filters: HDF5
/// 1.10 reads the checksum before the start of a shorter chunk.
std::string chunk_index_problem(hid_t dataset);
/// The class of a dataset's type (H5T_FLOAT, H5T_INTEGER, H5T_STRING, ...).
H5T_class_t type_class(hid_t dataset);

/// The shape of a dataset.
std::vector<hsize_t> dataset_shape(hid_t dataset);
/// All values of a dataset converted to double (integers included), in the file's C order.
std::vector<double> read_doubles(hid_t dataset);
/// All values of a dataset converted to int64 (HDF5 converts on read), in C order.
std::vector<std::int64_t> read_int64s(hid_t dataset);
/// Whether a dataset stores integers (its type class is H5T_INTEGER).
bool is_integer_dataset(hid_t dataset);

/// How a string attribute stores its text. `variable`: variable-length strings, whose bytes live
/// in the file's global heap (not checksummed: HDF5 trusts the stored lengths and addresses).
/// `fixed`: fixed-length, NUL-padded strings as long as the longest value (UTF-8 bytes under
/// HDF5's default ASCII tag, which every string reader converts), stored in the attribute itself
/// and so covered by the object header's checksum in the 1.8 file format.
/// Readers read both (read_string_attribute, read_strings_attribute).
enum class StringStorage { variable, fixed };

// Attributes. Writers replace an existing attribute of the same name.
void write_attribute(hid_t object, const std::string& name, std::string_view value,
                     StringStorage storage = StringStorage::variable);
void write_attribute(hid_t object, const std::string& name, double value);
void write_attribute(hid_t object, const std::string& name, std::int64_t value);
void write_attribute(hid_t object, const std::string& name, std::span<const std::string> values,
                     StringStorage storage = StringStorage::variable);

/// Which stored strings a reader accepts. `fixed_only` is for a format whose writer stores
/// fixed-length strings alone (the particle sets since version 2): a variable-length string type
/// in such a file can only be damage, and HDF5 1.10 follows a damaged variable-length string's
/// global-heap reference without checking it (a segfault in H5HG_read, found by
/// fuzz_particle_set), so it is refused before it is read.
enum class StringsAccepted { any, fixed_only };

bool has_attribute(hid_t object, const std::string& name);
std::string read_string_attribute(hid_t object, const std::string& name,
                                  StringsAccepted accepted = StringsAccepted::any);
double read_double_attribute(hid_t object, const std::string& name);
std::int64_t read_int_attribute(hid_t object, const std::string& name);
std::vector<std::string> read_strings_attribute(hid_t object, const std::string& name);

/// A text too long for an attribute, as a one-element dataset of one fixed-length UTF-8 string,
/// checksummed (Checksum::fletcher32).
void write_string_dataset(hid_t location, const std::string& name, std::string_view value);
/// The text of a dataset holding one string: fixed or variable length, of shape () or (1).
std::string read_string_dataset(hid_t location, const std::string& name);

}  // namespace shard::hdf5
