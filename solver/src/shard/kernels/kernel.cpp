#include "shard/kernels/kernel.hpp"

namespace shard {

KernelType kernel_type_from_name(std::string_view name) {
  return kKernelNames.parse(name, "kernel");
}

std::string_view kernel_name(KernelType type) {
  return kKernelNames.name(type);
}

}  // namespace shard
