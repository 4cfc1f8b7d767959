#include "shard/physics/kernel_correction.hpp"

#include "shard/physics/gradient_amplification.hpp"

#include <Eigen/LU>
#include <cmath>

namespace shard {

namespace {
/// det A_i below which the neighbourhood is taken as degenerate and the gradient left
/// uncorrected: a lattice corner has det A ~ 1/2^Dim, a particle whose neighbours lie on a line
/// (in 2D and 3D) has det A ~ 0; below 1e-2 the inverse would amplify the gradient by more than
/// ~100^(1/Dim) in some direction and drive the surface particles of a free body unstably.
constexpr double kMinDeterminant = 1e-2;
}  // namespace

template <int Dim>
void KernelCorrection<Dim>::update(const Particles<Dim>& p, const PairList& pairs) {
  const std::size_t n = p.size();
  inverse_.resize(n);
  shepard_.resize(n);
  amplification_.resize(n);
  struct Sums {
    double S = 0.0;
    Mat<Dim> A = Mat<Dim>::Zero();
  };
  singular_.assign(n, 0);
  for_each_particle_pairs(
      pairs,
      [&](std::size_t i) {
        Sums s;
        s.S = p.m[i] / p.rho[i] * kernel_.value(0.0, p.h[i]);
        return s;
      },
      [&](std::size_t i, std::size_t j, Sums& s) {
        const Vec<Dim> x_ij = p.x[i] - p.x[j];
        const double r = x_ij.norm();
        const double h_ij = 0.5 * (p.h[i] + p.h[j]);
        const double V_j = p.m[j] / p.rho[j];
        s.S += V_j * kernel_.value(r, h_ij);
        s.A -= V_j * kernel_.gradient(x_ij, r, h_ij) * x_ij.transpose();
      },
      [&](std::size_t i, const Sums& s) {
        shepard_[i] = s.S;
        // A is dimensionless (identity for a full, uniform neighbourhood): a determinant far
        // below 1 means the neighbours do not span Dim dimensions.
        const double det = s.A.determinant();
        if (std::abs(det) > kMinDeterminant && std::isfinite(det)) {
          inverse_[i] = s.A.inverse();
          amplification_[i] = gradient_amplification<Dim>(inverse_[i]);
        } else {
          inverse_[i] = Mat<Dim>::Identity();
          amplification_[i] = 1.0;
          singular_[i] = 1;
        }
      });
  uncorrected_ = 0;
  for (const auto flag : singular_)
    uncorrected_ += flag;
}

template <int Dim>
void KernelCorrection<Dim>::save_state(StateArchive& archive, const std::string& prefix) const {
  archive.put(prefix + "inverse", inverse_);
  archive.put(prefix + "shepard", shepard_);
  archive.put(prefix + "amplification", amplification_);
  archive.put(prefix + "singular", singular_);
  archive.put_value(prefix + "uncorrected", uncorrected_);
}

template <int Dim>
void KernelCorrection<Dim>::restore_state(const StateArchive& archive, const std::string& prefix) {
  archive.get(prefix + "inverse", inverse_);
  archive.get(prefix + "shepard", shepard_);
  archive.get(prefix + "amplification", amplification_);
  archive.get(prefix + "singular", singular_);
  uncorrected_ = archive.get_value<std::size_t>(prefix + "uncorrected");
}

template class KernelCorrection<1>;
template class KernelCorrection<2>;
template class KernelCorrection<3>;

}  // namespace shard
