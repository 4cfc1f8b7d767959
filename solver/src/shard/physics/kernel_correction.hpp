#pragma once
// Kernel normalisation and gradient correction of corrected normalised SPH (CNSPH; Vignjevic,
// Campbell & Libersky 2000, CMAME 184:67; the reference presentation, "Corrected Normalised SPH";
// Bonet & Lok 1999, CMAME 180:97):
//   Shepard sum        S_i = sum_j V_j W_ij   (self included),   W~_ij = W_ij / S_i,
//   correction matrix  A_i = sum_j V_j grad_i W_ij (x) (x_j - x_i),
//   corrected gradient G_ij = A_i^-1 grad_i W_ij,
// so that sum_j V_j W~_ij = 1 and sum_j V_j (f_j - f_i) G_ij = grad f exactly for every linear
// field f, at free surfaces and corners too (patch test, docs/validation.md, case A2). The Shepard
// factor of grad W~ cancels in A^-1 grad W~, so G uses grad W directly. Where A_i is singular (a
// particle with fewer than Dim + 1 non-coplanar neighbours, e.g. an isolated fragment) G falls back
// to the uncorrected gradient; the count of such particles is reported.

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "shard/core/state_archive.hpp"

#include "shard/kernels/kernel.hpp"
#include "shard/neighbours/pair_list.hpp"
#include "shard/particles/particles.hpp"

namespace shard {

template <int Dim>
class KernelCorrection {
 public:
  explicit KernelCorrection(KernelType kernel) : kernel_(kernel) {}

  /// S_i and A_i^-1 for every particle at the current x, m, rho, h.
  void update(const Particles<Dim>& particles, const PairList& pairs);

  /// G_ij = A_i^-1 grad_i W(x_ij, h_ij).
  Vec<Dim> gradient(std::size_t i, const Vec<Dim>& x_ij, double r, double h_ij) const {
    return inverse_[i] * kernel_.gradient(x_ij, r, h_ij);
  }
  /// A_i^-1 (identity where A_i is singular).
  const Mat<Dim>& inverse(std::size_t i) const { return inverse_[i]; }
  /// S_i = sum_j V_j W_ij, self included.
  double shepard_sum(std::size_t i) const { return shepard_[i]; }
  /// max(1, ||A_i^-1||_2) per particle (physics/gradient_amplification.hpp): the factor by which
  /// the corrected gradient can amplify the signal speed, for the time step.
  std::span<const double> amplification() const { return amplification_; }
  /// Particles whose A_i was singular at the last update (uncorrected there).
  std::size_t uncorrected_count() const { return uncorrected_; }
  const Kernel<Dim>& kernel() const { return kernel_; }
  /// The last update's arrays under `prefix` (the time-step vote reads the amplification).
  void save_state(StateArchive& archive, const std::string& prefix) const;
  void restore_state(const StateArchive& archive, const std::string& prefix);

 private:
  Kernel<Dim> kernel_;
  std::vector<Mat<Dim>> inverse_;
  std::vector<double> shepard_;
  std::vector<double> amplification_;
  std::vector<unsigned char> singular_;  ///< per particle: A_i singular at the last update
  std::size_t uncorrected_ = 0;
};

extern template class KernelCorrection<1>;
extern template class KernelCorrection<2>;
extern template class KernelCorrection<3>;

}  // namespace shard
