#include "shard/integration/leapfrog.hpp"

#include "shard/core/parallel.hpp"

namespace shard {

template <int Dim>
void Leapfrog<Dim>::half_kick(const Particles<Dim>& p, double dt) {
  const std::size_t n = p.size();
  v_half_.resize(n);
  rho_half_.resize(n);
  e_half_.resize(n);
  h_half_.resize(n);
  S_half_.resize(n);
  const double half = 0.5 * dt;
#pragma omp parallel for schedule(static) if (parallel_worth(n))
  for (std::size_t i = 0; i < n; ++i) {
    v_half_[i] = p.v[i] + half * p.a[i];
    rho_half_[i] = p.rho[i] + half * p.drho[i];
    e_half_[i] = p.e[i] + half * p.de[i];
    h_half_[i] = p.h[i] + half * p.dh[i];
    S_half_[i] = p.S[i] + half * p.dS[i];
  }
}

template <int Dim>
void Leapfrog<Dim>::drift_predict(Particles<Dim>& p, double dt) const {
  const std::size_t n = p.size();
  const double half = 0.5 * dt;
#pragma omp parallel for schedule(static) if (parallel_worth(n))
  for (std::size_t i = 0; i < n; ++i) {
    p.x[i] += dt * v_half_[i];
    p.v[i] = v_half_[i] + half * p.a[i];
    if (integrate_density_) p.rho[i] = rho_half_[i] + half * p.drho[i];
    p.e[i] = e_half_[i] + half * p.de[i];
    p.h[i] = h_half_[i] + half * p.dh[i];
    p.S[i] = S_half_[i] + half * p.dS[i];
  }
}

template <int Dim>
void Leapfrog<Dim>::kick(Particles<Dim>& p, double dt) const {
  const std::size_t n = p.size();
  const double half = 0.5 * dt;
#pragma omp parallel for schedule(static) if (parallel_worth(n))
  for (std::size_t i = 0; i < n; ++i) {
    p.v[i] = v_half_[i] + half * p.a[i];
    if (integrate_density_) p.rho[i] = rho_half_[i] + half * p.drho[i];
    p.e[i] = e_half_[i] + half * p.de[i];
    p.h[i] = h_half_[i] + half * p.dh[i];
    p.S[i] = S_half_[i] + half * p.dS[i];
  }
}

template <int Dim>
void Leapfrog<Dim>::save_state(StateArchive& archive, const std::string& prefix) const {
  archive.put(prefix + "v_half", v_half_);
  archive.put(prefix + "rho_half", rho_half_);
  archive.put(prefix + "e_half", e_half_);
  archive.put(prefix + "h_half", h_half_);
  archive.put(prefix + "S_half", S_half_);
}

template <int Dim>
void Leapfrog<Dim>::restore_state(const StateArchive& archive, const std::string& prefix) {
  archive.get(prefix + "v_half", v_half_);
  archive.get(prefix + "rho_half", rho_half_);
  archive.get(prefix + "e_half", e_half_);
  archive.get(prefix + "h_half", h_half_);
  archive.get(prefix + "S_half", S_half_);
}

template class Leapfrog<1>;
template class Leapfrog<2>;
template class Leapfrog<3>;

}  // namespace shard
