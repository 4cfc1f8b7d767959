#include "shard/fe/particle_face_contact.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "shard/boundaries/closest_point.hpp"
#include "shard/contact/contact_interaction.hpp"
#include "shard/core/parallel.hpp"

namespace shard {

namespace {

/// The corners of triangle t = 4 f + e of the faces: nodes e and e + 1 of face f and the face's
/// node average.
std::array<Vec<3>, 3> triangle_corners(const std::vector<HexFace>& faces, const HexMesh& mesh,
                                       std::size_t t) {
  const HexFace& face = faces[t / 4];
  const int e = static_cast<int>(t % 4);
  Vec<3> centre = Vec<3>::Zero();
  for (const std::int32_t node : face.nodes)
    centre += mesh.x[node];
  return {mesh.x[face.nodes[e]], mesh.x[face.nodes[(e + 1) % 4]], 0.25 * centre};
}

/// The barycentric coordinates (u, v, w) of q in the triangle (a, b, c), q = u a + v b + w c
/// (Ericson, Real-Time Collision Detection, 2005, section 3.4), clamped against round-off.
std::array<double, 3> barycentric(const Vec<3>& q, const Vec<3>& a, const Vec<3>& b,
                                  const Vec<3>& c) {
  const Vec<3> e = b - a, f = c - a, r = q - a;
  const double ee = e.dot(e), ef = e.dot(f), ff = f.dot(f), re = r.dot(e), rf = r.dot(f);
  const double denominator = ee * ff - ef * ef;
  double v = std::clamp((ff * re - ef * rf) / denominator, 0.0, 1.0);
  double w = std::clamp((ee * rf - ef * re) / denominator, 0.0, 1.0);
  if (v + w > 1.0) {
    const double sum = v + w;
    v /= sum;
    w /= sum;
  }
  return {1.0 - v - w, v, w};
}

}  // namespace

ParticleFaceInteraction resolve_particle_face_contact(const ParticleFaceContactDefinition& d,
                                                      const Particles<3>& particles,
                                                      const std::vector<std::string>& body_names,
                                                      const std::string& part_name,
                                                      double part_modulus,
                                                      const Kernel<3>& kernel) {
  if (d.body < 0 || static_cast<std::size_t>(d.body) >= body_names.size())
    throw std::invalid_argument("SPH-FE contact: the body index names no SPH body");
  const std::string pair =
      "contact between bodies '" + body_names[d.body] + "' and '" + part_name + "' (FE): ";
  const auto means = particle_group_means(particles, std::span<const std::int32_t>(particles.body),
                                          body_names.size());
  const ParticleGroupMeans& sph = means[d.body];
  if (sph.count == 0) throw std::invalid_argument(pair + "the SPH body has no particles");
  if (!(d.exponent > 1.0)) throw std::invalid_argument(pair + "the exponent must exceed 1");
  if (d.stiffness && !(*d.stiffness > 0.0))
    throw std::invalid_argument(pair + "the stiffness must be positive");
  if (d.spacing && !(*d.spacing > 0.0))
    throw std::invalid_argument(pair + "the spacing must be positive");
  const CoulombFriction& mu = d.friction;
  if (mu.static_coefficient < 0.0 || mu.dynamic_coefficient < 0.0 || mu.decay < 0.0)
    throw std::invalid_argument(pair + "friction coefficients and decay must not be negative");
  if (mu.static_coefficient < mu.dynamic_coefficient)
    throw std::invalid_argument(pair + "the static friction must not be below the dynamic");

  ParticleFaceInteraction c;
  c.body = d.body;
  c.exponent = d.exponent;
  c.spacing = d.spacing.value_or(sph.spacing);
  c.smoothing_length = sph.smoothing_length;
  c.friction = d.friction;
  if (d.stiffness) {
    c.stiffness = *d.stiffness;
  } else {
    const double modulus = std::min(sph.modulus, part_modulus);
    if (!(modulus > 0.0))
      throw std::invalid_argument(pair + "no modulus rho c^2 for the stiffness rule: give it");
    c.stiffness =
        contact_stiffness_rule(modulus, c.exponent, c.spacing, c.smoothing_length, kernel);
    c.stiffness_from_rule = true;
  }
  const double w_dp = kernel.value(c.spacing, c.smoothing_length);
  const double lambda = -kernel.derivative(c.spacing, c.smoothing_length) * c.spacing / w_dp;
  c.modulus = c.stiffness * c.exponent * (c.exponent - 1.0) * lambda;
  c.potential = ParticleFacePotential(ContactPotential{c.stiffness, c.exponent, w_dp}, kernel,
                                      c.smoothing_length);
  return c;
}

ParticleFaceContact::ParticleFaceContact(const HexMesh& mesh,
                                         std::vector<ParticleFaceInteraction> interactions)
    : interactions_(std::move(interactions)) {
  if (interactions_.empty()) return;  // no surface to find: no SPH body meets the part
  faces_ = hex_boundary_faces(mesh);
  int bodies = 0;
  for (const ParticleFaceInteraction& c : interactions_) {
    bodies = std::max(bodies, c.body + 1);
    reach_ = std::max(reach_, c.potential.reach());
  }
  interaction_of_body_.assign(static_cast<std::size_t>(bodies), -1);
  for (std::size_t k = 0; k < interactions_.size(); ++k)
    interaction_of_body_[static_cast<std::size_t>(interactions_[k].body)] = static_cast<int>(k);
  skin_ = 0.5 * reach_;
  interaction_forces_.assign(interactions_.size(), Vec<3>::Zero());
  boxes_.resize(4 * faces_.size());
  build_grid(mesh);
}

void ParticleFaceContact::build_grid(const HexMesh& mesh) {
  for (std::size_t t = 0; t < boxes_.size(); ++t) {
    const auto corners = triangle_corners(faces_, mesh, t);
    Vec<3> lo = corners[0], hi = corners[0];
    for (const Vec<3>& x : corners) {
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
    boxes_[t] = {lo, hi};
  }
  // Cells of the reach with its skin, at most ~ 8 per triangle.
  grid_ = FacetGrid<3>(boxes_, reach_ + skin_, std::max<std::size_t>(64, 8 * boxes_.size()));
  grid_positions_ = mesh.x;
}

bool ParticleFaceContact::grid_is_stale(const HexMesh& mesh) const {
  const double skin2 = skin_ * skin_;
  for (std::size_t n = 0; n < mesh.node_count(); ++n)
    if ((mesh.x[n] - grid_positions_[n]).squaredNorm() > skin2) return true;
  return false;
}

void ParticleFaceContact::add_forces(Particles<3>& p, std::size_t rated, const HexMesh& mesh,
                                     double dt, std::vector<Vec<3>>& node_forces) {
  energy_ = 0.0;
  penetrating_ = 0;
  std::fill(interaction_forces_.begin(), interaction_forces_.end(), Vec<3>::Zero());
  if (interactions_.empty() || faces_.empty()) return;
  if (grid_is_stale(mesh)) build_grid(mesh);
  const std::size_t n = std::min(rated, p.size());
  if (triangle_.size() != p.size()) {
    triangle_.assign(p.size(), -1);
    gap_.assign(p.size(), 0.0);
    force_.assign(p.size(), Vec<3>::Zero());
    weight_.assign(p.size(), {0, 0, 0, 0});
  }
  const std::size_t bodies = interaction_of_body_.size();
#pragma omp parallel for schedule(dynamic, 256) if (parallel_worth(n))
  for (std::size_t i = 0; i < n; ++i) {
    triangle_[i] = -1;
    const auto body = static_cast<std::size_t>(p.body[i]);
    if (body >= bodies || interaction_of_body_[body] < 0 || p.stress_point[i] != 0) continue;
    const ParticleFaceInteraction& c = interactions_[interaction_of_body_[body]];
    const Vec<3>& y = p.x[i];
    const double reach = c.potential.reach();
    // The nearest triangle within the reach (the lowest index on a tie).
    double best = reach * reach;
    std::size_t nearest = std::numeric_limits<std::size_t>::max();
    Vec<3> q_best = Vec<3>::Zero();
    std::array<Vec<3>, 3> corners;  // of the nearest triangle
    grid_.for_each_near(y, reach, [&](std::size_t t) {
      const auto candidate = triangle_corners(faces_, mesh, t);
      const Vec<3> q = closest_point_on_triangle(y, candidate[0], candidate[1], candidate[2]);
      const double r2 = (y - q).squaredNorm();
      if (r2 < best || (r2 == best && t < nearest)) {
        best = r2;
        nearest = t;
        q_best = q;
        corners = candidate;
      }
    });
    if (nearest == std::numeric_limits<std::size_t>::max()) continue;
    const Vec<3> normal = (corners[1] - corners[0]).cross(corners[2] - corners[0]).normalized();
    const Vec<3> offset = y - q_best;
    const double distance = offset.norm();
    const bool behind = offset.dot(normal) < 0.0;
    const double gap = behind ? -distance : distance;
    const Vec<3> direction = distance > 1e-12 * c.smoothing_length
                                 ? Vec<3>((behind ? -1.0 : 1.0) / distance * offset)
                                 : normal;
    const double volume = p.m[i] / p.rho[i];
    const double f = volume * volume * c.potential.force_density(gap);
    if (!(f > 0.0)) continue;
    // The weights of q in the face's nodes: its triangle's two nodes and a quarter of the
    // node average's share to each.
    const auto [u, v, w] = barycentric(q_best, corners[0], corners[1], corners[2]);
    const int e = static_cast<int>(nearest % 4);
    std::array<double, 4> weights{0.25 * w, 0.25 * w, 0.25 * w, 0.25 * w};
    weights[e] += u;
    weights[(e + 1) % 4] += v;
    Vec<3> force = f * direction;
    if (c.friction.active()) {
      const HexFace& face = faces_[nearest / 4];
      Vec<3> v_face = Vec<3>::Zero();
      double m_face = 0.0;
      for (int a = 0; a < 4; ++a) {
        v_face += weights[a] * mesh.v[face.nodes[a]];
        m_face += weights[a] * mesh.m[face.nodes[a]];
      }
      const Vec<3> v_rel = p.v[i] - v_face;
      const Vec<3> v_t = v_rel - v_rel.dot(direction) * direction;
      const double reduced_mass = p.m[i] * m_face / (p.m[i] + m_face);
      const Vec<3> friction = c.friction.force(f, v_t, reduced_mass, dt);
      force += friction;
      p.de[i] += -friction.dot(v_t) / p.m[i];
    }
    p.a[i] += force / p.m[i];
    triangle_[i] = static_cast<std::int32_t>(nearest);
    gap_[i] = gap;
    force_[i] = force;
    weight_[i] = weights;
  }
  // The reactions, the energy and the totals in particle order (the same bits on any number of
  // threads).
  for (std::size_t i = 0; i < n; ++i) {
    if (triangle_[i] < 0) continue;
    const HexFace& face = faces_[static_cast<std::size_t>(triangle_[i]) / 4];
    for (int a = 0; a < 4; ++a)
      node_forces[face.nodes[a]] -= weight_[i][a] * force_[i];
    const ParticleFaceInteraction& c =
        interactions_[interaction_of_body_[static_cast<std::size_t>(p.body[i])]];
    const double volume = p.m[i] / p.rho[i];
    energy_ += volume * volume * c.potential.energy_density(gap_[i]);
    interaction_forces_[interaction_of_body_[static_cast<std::size_t>(p.body[i])]] += force_[i];
    if (gap_[i] < 0.0) ++penetrating_;
  }
}

void ParticleFaceContact::limit_time_step(const Particles<3>& p, double cfl,
                                          TimeStepVote& vote) const {
  const std::size_t n = std::min(p.size(), triangle_.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (triangle_[i] < 0) continue;
    const ParticleFaceInteraction& c =
        interactions_[interaction_of_body_[static_cast<std::size_t>(p.body[i])]];
    const double volume = p.m[i] / p.rho[i];
    const double omega =
        std::sqrt(volume * volume * c.potential.stiffness_density(gap_[i]) / p.m[i]);
    double dt = cfl * c.smoothing_length / std::sqrt(c.modulus / p.rho[i]);
    if (omega > 0.0) dt = std::min(dt, 4.0 * cfl / omega);
    if (dt < vote.dt) {
      vote.dt = dt;
      vote.limit = TimeStepLimit::contact;
      vote.particle = i;
      vote.particle_id = p.id[i];
    }
  }
}

void ParticleFaceContact::save_state(StateArchive& archive, const std::string& prefix) const {
  archive.put(prefix + "triangle", triangle_);
  archive.put(prefix + "gap", gap_);
  archive.put(prefix + "force", force_);
  archive.put(prefix + "interaction_forces", interaction_forces_);
  archive.put_value(prefix + "energy", energy_);
  archive.put_value(prefix + "penetrating", penetrating_);
}

void ParticleFaceContact::restore_state(const StateArchive& archive, const std::string& prefix) {
  archive.get(prefix + "triangle", triangle_);
  archive.get(prefix + "gap", gap_);
  archive.get(prefix + "force", force_);
  archive.get(prefix + "interaction_forces", interaction_forces_);
  energy_ = archive.get_value<double>(prefix + "energy");
  penetrating_ = archive.get_value<long>(prefix + "penetrating");
  if (gap_.size() != triangle_.size() || force_.size() != triangle_.size() ||
      interaction_forces_.size() != interactions_.size())
    throw StateArchiveError("state entry " + prefix + ": the SPH-FE contact's arrays differ");
  weight_.assign(triangle_.size(), {0, 0, 0, 0});
}

}  // namespace shard
