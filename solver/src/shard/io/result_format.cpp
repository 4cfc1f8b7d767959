#include "shard/io/result_format.hpp"

#include <cstddef>
#include <cstdio>

namespace shard::result_format {

hdf5::Handle time_step_limit_type() {
  hdf5::Handle text = hdf5::checked(H5Tcopy(H5T_C_S1), H5Tclose, "HDF5: cannot copy a type");
  hdf5::check(H5Tset_size(text.get(), kReasonLength), "HDF5: cannot size a string");
  hdf5::check(H5Tset_strpad(text.get(), H5T_STR_NULLTERM), "HDF5: cannot pad a string");
  hdf5::Handle record = hdf5::checked(H5Tcreate(H5T_COMPOUND, sizeof(TimeStepLimitRecord)),
                                      H5Tclose, "HDF5: cannot create a compound type");
  hdf5::check(
      H5Tinsert(record.get(), kReasonMember, offsetof(TimeStepLimitRecord, reason), text.get()),
      "HDF5: cannot build the time-step limit type");
  hdf5::check(H5Tinsert(record.get(), kParticleIdMember, offsetof(TimeStepLimitRecord, particle_id),
                        H5T_NATIVE_INT64),
              "HDF5: cannot build the time-step limit type");
  return record;
}

std::string step_group_path(std::size_t k) {
  char name[32];
  std::snprintf(name, sizeof name, "/steps/%06zu", k);
  return name;
}

std::string_view rank_name(FieldRank rank) {
  switch (rank) {
    case FieldRank::scalar:
      return "scalar";
    case FieldRank::vector:
      return "vector";
    case FieldRank::tensor:
      return "tensor";
  }
  return "scalar";
}

std::optional<FieldRank> rank_from_name(std::string_view name) {
  if (name == "scalar") return FieldRank::scalar;
  if (name == "vector") return FieldRank::vector;
  if (name == "tensor") return FieldRank::tensor;
  return std::nullopt;
}

std::string padded_vector_name(std::string_view field) {
  return std::string(field) + "3";
}

}  // namespace shard::result_format
