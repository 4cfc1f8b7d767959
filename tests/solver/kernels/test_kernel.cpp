// Kernel normalisation and lattice moments (docs/validation.md, case A1).

#include "shard/kernels/kernel.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "support/lattice.hpp"

namespace shard {
namespace {

/// Integral of W over R^Dim by the radial quadrature int_0^{2h} W(r) S_Dim r^(Dim-1) dr.
template <int Dim>
double radial_integral(const Kernel<Dim>& kernel, double h) {
  const int n = 200000;
  const double dr = kernel.support() * h / n;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double r = (k + 0.5) * dr;
    const double shell = Dim == 1   ? 2.0
                         : Dim == 2 ? 2.0 * std::numbers::pi * r
                                    : 4.0 * std::numbers::pi * r * r;
    sum += kernel.value(r, h) * shell * dr;
  }
  return sum;
}

template <int Dim>
void expect_normalised(KernelType type) {
  const Kernel<Dim> kernel(type);
  for (const double h : {0.1, 1.0, 3.7})
    EXPECT_NEAR(radial_integral(kernel, h), 1.0, 1e-8);
}

TEST(Kernel, CubicSplineIntegratesToOneIn1D2D3D) {
  expect_normalised<1>(KernelType::cubic_spline);
  expect_normalised<2>(KernelType::cubic_spline);
  expect_normalised<3>(KernelType::cubic_spline);
}

TEST(Kernel, WendlandC2IntegratesToOneIn1D2D3D) {
  expect_normalised<1>(KernelType::wendland_c2);
  expect_normalised<2>(KernelType::wendland_c2);
  expect_normalised<3>(KernelType::wendland_c2);
}

template <int Dim>
void expect_derivative_matches_finite_difference(KernelType type) {
  const Kernel<Dim> kernel(type);
  const double h = 0.7, step = 1e-6;
  for (double r = 0.01; r < 2.0 * h; r += 0.05) {
    const double fd = (kernel.value(r + step, h) - kernel.value(r - step, h)) / (2 * step);
    EXPECT_NEAR(kernel.derivative(r, h), fd, 1e-6) << "r = " << r;
  }
  EXPECT_EQ(kernel.value(2.0 * h, h), 0.0);
  EXPECT_EQ(kernel.derivative(2.0 * h, h), 0.0);
}

TEST(Kernel, DerivativeIsTheSlopeOfTheValue) {
  for (const auto type : {KernelType::cubic_spline, KernelType::wendland_c2}) {
    expect_derivative_matches_finite_difference<1>(type);
    expect_derivative_matches_finite_difference<2>(type);
    expect_derivative_matches_finite_difference<3>(type);
  }
}

/// A1: on a regular lattice, for an interior particle i,
///   sum_j V_j W_ij = 1  and  sum_j V_j (x_i - x_j) (x) grad_i W_ij = -I   (to 1e-3),
/// the uncorrected zeroth and first moments (grad_i W_ij = dW/dr (x_i - x_j) / r).
/// The lattice error oscillates with h/dx and decays as h/dx grows: at the usual h = 1.3 dx it is
/// up to 2e-2 for both kernels (measured in 1D-3D; that is what the corrected forms of issue 3
/// remove). 1e-3 is met in every dimension by the cubic spline at h = 2.0 dx and by the Wendland C2
/// (which needs more neighbours) at h = 3.0 dx; those are the ratios tested.
template <int Dim>
void expect_lattice_moments(KernelType type, double eta) {
  const int n = Dim == 3 ? 15 : Dim == 2 ? 31 : 61;
  const auto p = testing::lattice_particles<Dim>(n, 0.1, eta);
  const Kernel<Dim> kernel(type);
  // The particle nearest the centre.
  std::size_t centre = 0;
  const Vec<Dim> middle = Vec<Dim>::Constant(0.5 * n * 0.1);
  for (std::size_t i = 0; i < p.size(); ++i)
    if ((p.x[i] - middle).norm() < (p.x[centre] - middle).norm()) centre = i;
  double zeroth = 0.0;
  Mat<Dim> first = Mat<Dim>::Zero();
  for (std::size_t j = 0; j < p.size(); ++j) {
    const Vec<Dim> x_ij = p.x[centre] - p.x[j];
    const double r = x_ij.norm();
    const double V_j = p.m[j] / p.rho[j];
    zeroth += V_j * kernel.value(r, p.h[centre]);
    first += V_j * x_ij * kernel.gradient(x_ij, r, p.h[centre]).transpose();
  }
  EXPECT_NEAR(zeroth, 1.0, 1e-3) << Dim << "D, " << kernel_name(type) << ", h = " << eta << " dx";
  EXPECT_LT((first + Mat<Dim>::Identity()).cwiseAbs().maxCoeff(), 1e-3)
      << Dim << "D, " << kernel_name(type) << ", h = " << eta << " dx";
}

TEST(Kernel, LatticeMomentsOfTheCubicSpline) {
  expect_lattice_moments<1>(KernelType::cubic_spline, 2.0);
  expect_lattice_moments<2>(KernelType::cubic_spline, 2.0);
  expect_lattice_moments<3>(KernelType::cubic_spline, 2.0);
}

TEST(Kernel, LatticeMomentsOfTheWendlandC2) {
  expect_lattice_moments<1>(KernelType::wendland_c2, 3.0);
  expect_lattice_moments<2>(KernelType::wendland_c2, 3.0);
  expect_lattice_moments<3>(KernelType::wendland_c2, 3.0);
}

TEST(Kernel, NamesRoundTripAndUnknownNamesAreRefused) {
  EXPECT_EQ(kernel_type_from_name("cubic-spline"), KernelType::cubic_spline);
  EXPECT_EQ(kernel_type_from_name("wendland-c2"), KernelType::wendland_c2);
  EXPECT_EQ(kernel_name(KernelType::wendland_c2), "wendland-c2");
  EXPECT_THROW(kernel_type_from_name("gaussian"), std::invalid_argument);
}

}  // namespace
}  // namespace shard
