#pragma once
// The state of a simulation as named arrays, for checkpoints and restart (docs/results.md,
// "Checkpoints"). Each part of the simulation (particles, formulation, physics packages,
// integrator, neighbour search) puts the arrays that decide its later results under names of its
// own, and takes them back on restart. An entry keeps its element type (a scalar kind and a
// count of components per element), so an archive read from a file is checked against what the
// reader expects: a missing name or another type is an error, never a silent default.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace shard {

/// The scalar kind of an archive entry's components.
enum class StateScalar : std::uint8_t { f64, i32, i64, u8, u32, u64 };

/// The scalar kind of T (an arithmetic type of the archive), or of the components of an Eigen
/// fixed-size matrix (which has a Scalar and a fixed size). Anything else trivially copyable is
/// stored as its bytes (u8).
template <class T>
constexpr StateScalar state_scalar_of() {
  if constexpr (std::is_same_v<T, double>)
    return StateScalar::f64;
  else if constexpr (std::is_same_v<T, std::int32_t>)
    return StateScalar::i32;
  else if constexpr (std::is_same_v<T, std::int64_t>)
    return StateScalar::i64;
  else if constexpr (std::is_same_v<T, std::uint32_t>)
    return StateScalar::u32;
  else if constexpr (std::is_same_v<T, std::uint64_t>)
    return StateScalar::u64;
  else if constexpr (std::is_same_v<T, unsigned long> || std::is_same_v<T, long>)
    return sizeof(T) == 8 ? (std::is_signed_v<T> ? StateScalar::i64 : StateScalar::u64)
                          : (std::is_signed_v<T> ? StateScalar::i32 : StateScalar::u32);
  else if constexpr (requires {
                       typename T::Scalar;
                       T::SizeAtCompileTime;
                     })
    return state_scalar_of<typename T::Scalar>();
  else
    return StateScalar::u8;
}

/// The number of scalar components of one element of type T.
template <class T>
constexpr std::size_t state_components_of() {
  if constexpr (std::is_arithmetic_v<T>)
    return 1;
  else if constexpr (requires {
                       typename T::Scalar;
                       T::SizeAtCompileTime;
                     })
    return static_cast<std::size_t>(T::SizeAtCompileTime);
  else
    return sizeof(T);
}

/// Whether T can be an archive element: trivially copyable, or an Eigen fixed-size matrix (whose
/// bytes are its coefficients, though Eigen declares its own copy).
template <class T>
constexpr bool is_state_element() {
  if constexpr (requires {
                  typename T::Scalar;
                  T::SizeAtCompileTime;
                })
    return T::SizeAtCompileTime > 0 &&
           sizeof(T) == static_cast<std::size_t>(T::SizeAtCompileTime) * sizeof(typename T::Scalar);
  else
    return std::is_trivially_copyable_v<T>;
}

/// Thrown when an archive lacks what a part of the simulation needs, or holds it with another
/// type: the checkpoint does not belong to this simulation.
class StateArchiveError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Named arrays of plain data: the saved state of a simulation (see above).
class StateArchive {
 public:
  /// One array: `count` elements of `components` scalars of kind `scalar`, as bytes.
  struct Entry {
    StateScalar scalar = StateScalar::u8;
    std::size_t components = 1;
    std::size_t count = 0;
    std::vector<std::byte> bytes;
  };

  /// Stores `values` under `name` (replacing an entry of that name).
  template <class T>
  void put(const std::string& name, std::span<const T> values) {
    static_assert(is_state_element<T>(), "archive entries are plain data");
    constexpr std::size_t components = state_components_of<T>();
    Entry entry{state_scalar_of<T>(), components, values.size(), {}};
    entry.bytes.resize(values.size_bytes());
    if (!values.empty()) std::memcpy(entry.bytes.data(), values.data(), values.size_bytes());
    entries_[name] = std::move(entry);
  }
  template <class T>
  void put(const std::string& name, const std::vector<T>& values) {
    put(name, std::span<const T>(values));
  }
  /// Stores one value under `name`.
  template <class T>
  void put_value(const std::string& name, const T& value) {
    put(name, std::span<const T>(&value, 1));
  }

  /// Sets `values` to the array under `name`; throws StateArchiveError when there is none or its
  /// element type is not T's.
  template <class T>
  void get(const std::string& name, std::vector<T>& values) const {
    const Entry& entry = checked<T>(name);
    values.resize(entry.count);
    if (entry.count > 0) std::memcpy(values.data(), entry.bytes.data(), entry.bytes.size());
  }
  /// The single value under `name` (StateArchiveError when it is not one value of type T).
  template <class T>
  T get_value(const std::string& name) const {
    const Entry& entry = checked<T>(name);
    if (entry.count != 1)
      throw StateArchiveError("state entry " + name + ": " + std::to_string(entry.count) +
                              " values where one is expected");
    T value;
    std::memcpy(&value, entry.bytes.data(), sizeof(T));
    return value;
  }
  bool contains(const std::string& name) const { return entries_.count(name) > 0; }

  /// Stores a text (the case, a package's name) under `name`, as bytes.
  void put_text(const std::string& name, const std::string& text);
  std::string get_text(const std::string& name) const;

  /// Adds every entry of `part` under `prefix` + "/" + its name.
  void merge(const std::string& prefix, const StateArchive& part);
  /// The entries under `prefix` + "/", with the prefix taken off.
  StateArchive section(const std::string& prefix) const;

  const std::map<std::string, Entry>& entries() const { return entries_; }
  /// Adds an entry as read from a file (io/checkpoint_file.hpp).
  void put_entry(const std::string& name, Entry entry) { entries_[name] = std::move(entry); }
  /// The bytes of every entry together.
  std::size_t size_bytes() const;

  /// Whether both archives hold the same names with the same types and bytes.
  friend bool operator==(const StateArchive& a, const StateArchive& b);

 private:
  template <class T>
  const Entry& checked(const std::string& name) const {
    const auto found = entries_.find(name);
    if (found == entries_.end()) throw StateArchiveError("state entry " + name + " is missing");
    const Entry& entry = found->second;
    if (entry.scalar != state_scalar_of<T>() || entry.components != state_components_of<T>() ||
        entry.bytes.size() != entry.count * sizeof(T))
      throw StateArchiveError("state entry " + name + " has another element type");
    return entry;
  }

  std::map<std::string, Entry> entries_;
};

}  // namespace shard
