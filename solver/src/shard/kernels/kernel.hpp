#pragma once
// The smoothing kernel W(r, h) and its gradient, chosen by name in the case.

#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

#include "shard/core/name_table.hpp"
#include "shard/core/tensor_types.hpp"
#include "shard/kernels/cubic_spline.hpp"
#include "shard/kernels/wendland_c2.hpp"

namespace shard {

enum class KernelType { cubic_spline, wendland_c2 };

/// The case file's names of the kernels (run.kernel).
inline constexpr NameTable<KernelType, 2> kKernelNames{
    {{{KernelType::cubic_spline, "cubic-spline"}, {KernelType::wendland_c2, "wendland-c2"}}}};
static_assert(is_complete(kKernelNames, 2));

/// The kernel named name (kKernelNames); throws std::invalid_argument, with the nearest name,
/// otherwise.
KernelType kernel_type_from_name(std::string_view name);
std::string_view kernel_name(KernelType type);

/// A kernel in Dim dimensions. The type is a run-time choice; the branch on it is uniform over a
/// whole loop, so it costs next to nothing (measured in bench/).
template <int Dim>
class Kernel {
 public:
  explicit Kernel(KernelType type = KernelType::cubic_spline)
      : type_(type),
        sigma_(type == KernelType::cubic_spline ? CubicSpline::normalisation(Dim)
                                                : WendlandC2::normalisation(Dim)) {}

  KernelType type() const { return type_; }
  /// kappa: W(r, h) = 0 for r >= kappa h.
  static constexpr double support() { return 2.0; }

  /// W(r, h).
  double value(double r, double h) const {
    const double q = r / h;
    return sigma_ / power_dim(h) * shape(q);
  }
  /// dW/dr at (r, h).
  double derivative(double r, double h) const {
    const double q = r / h;
    return sigma_ / (power_dim(h) * h) * shape_derivative(q);
  }
  /// grad_i W(x_i - x_j, h) = dW/dr (x_i - x_j) / r, given x_ij = x_i - x_j and r = |x_ij|.
  Vec<Dim> gradient(const Vec<Dim>& x_ij, double r, double h) const {
    if (r <= 0.0) return Vec<Dim>::Zero();
    return (derivative(r, h) / r) * x_ij;
  }

 private:
  static double power_dim(double h) {
    if constexpr (Dim == 1) return h;
    if constexpr (Dim == 2) return h * h;
    return h * h * h;
  }
  double shape(double q) const {
    return type_ == KernelType::cubic_spline ? CubicSpline::shape(q) : WendlandC2::shape(q, Dim);
  }
  double shape_derivative(double q) const {
    return type_ == KernelType::cubic_spline ? CubicSpline::shape_derivative(q)
                                             : WendlandC2::shape_derivative(q, Dim);
  }

  KernelType type_;
  double sigma_;
};

}  // namespace shard
