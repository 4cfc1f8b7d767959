#include "shard/contact/contact_interaction.hpp"

#include <cmath>
#include <stdexcept>

namespace shard {

template <int Dim>
std::vector<ParticleGroupMeans> particle_group_means(const Particles<Dim>& p,
                                                     std::span<const std::int32_t> group,
                                                     std::size_t group_count) {
  std::vector<ParticleGroupMeans> means(group_count);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto b = static_cast<std::size_t>(group[i]);
    if (b >= group_count)
      throw std::invalid_argument("contact: a particle's group index is unnamed");
    if (p.stress_point[i] != 0) continue;
    ParticleGroupMeans& m = means[b];
    m.spacing += std::pow(p.m[i] / p.rho[i], 1.0 / Dim);
    m.smoothing_length += p.h[i];
    m.modulus += p.rho[i] * p.c[i] * p.c[i];
    ++m.count;
  }
  for (ParticleGroupMeans& m : means) {
    if (m.count == 0) continue;
    const double n = static_cast<double>(m.count);
    m.spacing /= n;
    m.smoothing_length /= n;
    m.modulus /= n;
  }
  return means;
}

namespace {

/// lambda = -W'(dp) dp / W(dp), the kernel's logarithmic slope at the spacing.
template <int Dim>
double kernel_log_slope(double spacing, double smoothing_length, const Kernel<Dim>& kernel) {
  const double w = kernel.value(spacing, smoothing_length);
  const double lambda = -kernel.derivative(spacing, smoothing_length) * spacing / w;
  if (!(w > 0.0) || !(lambda > 0.0))
    throw std::invalid_argument("contact: the spacing is outside the kernel's support");
  return lambda;
}

}  // namespace

template <int Dim>
double contact_stiffness_rule(double modulus, double exponent, double spacing,
                              double smoothing_length, const Kernel<Dim>& kernel) {
  return modulus /
         (exponent * (exponent - 1.0) * kernel_log_slope(spacing, smoothing_length, kernel));
}

template <int Dim>
std::vector<ContactInteraction> resolve_contacts(const std::vector<ContactDefinition>& definitions,
                                                 const Particles<Dim>& p,
                                                 const std::vector<std::string>& body_names,
                                                 const Kernel<Dim>& kernel) {
  std::vector<ContactInteraction> interactions;
  if (definitions.empty()) return interactions;
  const auto means =
      particle_group_means(p, std::span<const std::int32_t>(p.body), body_names.size());
  std::vector<int> continuum_of(body_names.size(), -1);
  for (std::size_t i = 0; i < p.size(); ++i)
    continuum_of[static_cast<std::size_t>(p.body[i])] = p.continuum[i];

  for (const ContactDefinition& d : definitions) {
    const auto valid_body = [&](int b) {
      return b >= 0 && static_cast<std::size_t>(b) < body_names.size();
    };
    if (!valid_body(d.body_a) || !valid_body(d.body_b))
      throw std::invalid_argument("contact: a body index names no body");
    const std::string pair = "contact between bodies '" + body_names[d.body_a] + "' and '" +
                             body_names[d.body_b] + "': ";
    const ParticleGroupMeans& a = means[d.body_a];
    const ParticleGroupMeans& b = means[d.body_b];
    if (d.body_a == d.body_b) throw std::invalid_argument(pair + "a body with itself");
    if (a.count == 0 || b.count == 0) throw std::invalid_argument(pair + "a body has no particles");
    if (continuum_of[d.body_a] == continuum_of[d.body_b])
      throw std::invalid_argument(pair +
                                  "they are one continuum and interact through SPH sums already");
    if (!(d.exponent > 1.0)) throw std::invalid_argument(pair + "the exponent must be > 1");
    if (d.stiffness && !(*d.stiffness > 0.0))
      throw std::invalid_argument(pair + "the stiffness must be > 0 Pa");
    if (d.spacing && !(*d.spacing > 0.0))
      throw std::invalid_argument(pair + "the spacing must be > 0 m");
    const CoulombFriction& f = d.friction;
    if (!(f.dynamic_coefficient >= 0.0) || !(f.static_coefficient >= f.dynamic_coefficient) ||
        !(f.decay >= 0.0))
      throw std::invalid_argument(pair +
                                  "friction needs 0 <= dynamic <= static coefficient, decay >= 0");

    ContactInteraction c;
    c.body_a = d.body_a;
    c.body_b = d.body_b;
    c.friction = f;
    c.spacing = d.spacing ? *d.spacing : 0.5 * (a.spacing + b.spacing);
    c.smoothing_length = 0.5 * (a.smoothing_length + b.smoothing_length);
    c.potential.exponent = d.exponent;
    c.potential.kernel_at_dp = kernel.value(c.spacing, c.smoothing_length);
    if (!(c.potential.kernel_at_dp > 0.0))
      throw std::invalid_argument(pair + "the spacing " + std::to_string(c.spacing) +
                                  " m is beyond the kernel's support");
    if (d.stiffness) {
      c.potential.stiffness = *d.stiffness;
    } else {
      const double modulus = std::min(a.modulus, b.modulus);
      if (!(modulus > 0.0))
        throw std::invalid_argument(pair +
                                    "rho c^2 is 0 at t = 0, so no stiffness follows from the "
                                    "materials: give the stiffness");
      c.potential.stiffness =
          contact_stiffness_rule(modulus, d.exponent, c.spacing, c.smoothing_length, kernel);
      c.stiffness_from_rule = true;
    }
    c.modulus = c.potential.stiffness * d.exponent * (d.exponent - 1.0) *
                kernel_log_slope(c.spacing, c.smoothing_length, kernel);
    interactions.push_back(c);
  }
  return interactions;
}

template std::vector<ParticleGroupMeans> particle_group_means(const Particles<1>&,
                                                              std::span<const std::int32_t>,
                                                              std::size_t);
template std::vector<ParticleGroupMeans> particle_group_means(const Particles<2>&,
                                                              std::span<const std::int32_t>,
                                                              std::size_t);
template std::vector<ParticleGroupMeans> particle_group_means(const Particles<3>&,
                                                              std::span<const std::int32_t>,
                                                              std::size_t);
template double contact_stiffness_rule(double, double, double, double, const Kernel<1>&);
template double contact_stiffness_rule(double, double, double, double, const Kernel<2>&);
template double contact_stiffness_rule(double, double, double, double, const Kernel<3>&);
template std::vector<ContactInteraction> resolve_contacts(const std::vector<ContactDefinition>&,
                                                          const Particles<1>&,
                                                          const std::vector<std::string>&,
                                                          const Kernel<1>&);
template std::vector<ContactInteraction> resolve_contacts(const std::vector<ContactDefinition>&,
                                                          const Particles<2>&,
                                                          const std::vector<std::string>&,
                                                          const Kernel<2>&);
template std::vector<ContactInteraction> resolve_contacts(const std::vector<ContactDefinition>&,
                                                          const Particles<3>&,
                                                          const std::vector<std::string>&,
                                                          const Kernel<3>&);

}  // namespace shard
