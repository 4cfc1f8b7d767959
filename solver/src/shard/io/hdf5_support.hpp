#pragma once
// A thin checked layer over the HDF5 C API for the result writer and reader: owning identifiers,
// calls that throw std::runtime_error (with HDF5's own reason) instead of returning -1, and the
// string and number attributes the result format uses (docs/results.md).

#include <hdf5.h>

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

/// Throws std::runtime_error("what: <HDF5's reason>") and clears the HDF5 error stack.
[[noreturn]] void fail(const std::string& what);
/// Throws through fail() when status < 0.
void check(herr_t status, const std::string& what);
/// Wraps a new identifier, throwing through fail() when it is invalid.
Handle checked(hid_t id, Handle::Closer close, const std::string& what);

Handle open_group(hid_t location, const std::string& name);
Handle open_dataset(hid_t location, const std::string& name);
bool link_exists(hid_t location, const std::string& name);

/// A dataset of shape `dims` written in one go from `data` (memory type `memory_type`, stored as
/// `file_type`). Contiguous, because result steps are written once and read whole.
Handle write_dataset(hid_t location, const std::string& name, hid_t memory_type, hid_t file_type,
                     std::span<const hsize_t> dims, const void* data);

/// The shape of a dataset.
std::vector<hsize_t> dataset_shape(hid_t dataset);
/// All values of a dataset converted to double (integers included), in the file's C order.
std::vector<double> read_doubles(hid_t dataset);
/// All values of a dataset converted to int64 (HDF5 converts on read), in C order.
std::vector<std::int64_t> read_int64s(hid_t dataset);
/// Whether a dataset stores integers (its type class is H5T_INTEGER).
bool is_integer_dataset(hid_t dataset);

// Attributes. Writers replace an existing attribute of the same name.
void write_attribute(hid_t object, const std::string& name, std::string_view value);
void write_attribute(hid_t object, const std::string& name, double value);
void write_attribute(hid_t object, const std::string& name, std::int64_t value);
void write_attribute(hid_t object, const std::string& name, std::span<const std::string> values);

bool has_attribute(hid_t object, const std::string& name);
std::string read_string_attribute(hid_t object, const std::string& name);
double read_double_attribute(hid_t object, const std::string& name);
std::int64_t read_int_attribute(hid_t object, const std::string& name);
std::vector<std::string> read_strings_attribute(hid_t object, const std::string& name);

/// A scalar variable-length UTF-8 string dataset (for texts too long for an attribute).
void write_string_dataset(hid_t location, const std::string& name, std::string_view value);
std::string read_string_dataset(hid_t location, const std::string& name);

}  // namespace shard::hdf5
