#include "shard/kernels/kernel.hpp"

namespace shard {

KernelType kernel_type_from_name(std::string_view name) {
  if (name == "cubic-spline") return KernelType::cubic_spline;
  if (name == "wendland-c2") return KernelType::wendland_c2;
  throw std::invalid_argument("unknown kernel '" + std::string(name) +
                              "' (known: cubic-spline, wendland-c2)");
}

std::string_view kernel_name(KernelType type) {
  return type == KernelType::cubic_spline ? "cubic-spline" : "wendland-c2";
}

}  // namespace shard
