#include "shard/fe/hex_solid.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "shard/boundaries/constraint_work.hpp"
#include "shard/boundaries/kinematic_constraint.hpp"
#include "shard/core/parallel.hpp"
#include "shard/materials/strength_update.hpp"

namespace shard {

HexSolid::HexSolid(HexMesh mesh, std::vector<Material> materials,
                   std::vector<std::int32_t> element_material, HexSolidParameters parameters)
    : mesh_(std::move(mesh)), materials_(std::move(materials)), parameters_(parameters) {
  const std::size_t ne = mesh_.element_count();
  const std::size_t nn = mesh_.node_count();
  if (element_material.size() != ne)
    throw std::invalid_argument("HexSolid: " + std::to_string(element_material.size()) +
                                " element materials for " + std::to_string(ne) + " elements");
  if (mesh_.X.size() != nn || mesh_.v.size() != nn)
    throw std::invalid_argument("HexSolid: the mesh's node arrays differ in length");
  check_element_orientation(mesh_);
  mesh_.a.assign(nn, Vec<3>::Zero());
  mesh_.m.assign(nn, 0.0);
  points_.resize(ne);
  for (std::size_t k = 0; k < ne; ++k) {
    const std::int32_t mat = element_material[k];
    if (mat < 0 || static_cast<std::size_t>(mat) >= materials_.size())
      throw std::invalid_argument("HexSolid: element " + std::to_string(k) + " has material " +
                                  std::to_string(mat) + ", outside the " +
                                  std::to_string(materials_.size()) + " materials");
    const double rho0 = materials_[mat].reference_density;
    if (!(rho0 > 0))
      throw std::invalid_argument("HexSolid: material '" + materials_[mat].name +
                                  "' has no reference density");
    const HexGeometry g = hex_geometry(mesh_.element_positions(k));
    points_.material[k] = mat;
    points_.id[k] = static_cast<std::int64_t>(k);
    points_.rho[k] = rho0;
    points_.m[k] = rho0 * g.volume;
    points_.T[k] = 298.0;
    for (const std::int32_t node : mesh_.elements[k])
      mesh_.m[node] += points_.m[k] / 8.0;
  }
  prescribed_.assign(nn, 0);
  prescribed_velocity_.assign(nn, Vec<3>::Zero());
  touching_length_ = smallest_edge(mesh_);
  // Node -> element incidence.
  incidence_offsets_.assign(nn + 1, 0);
  for (const auto& element : mesh_.elements)
    for (const std::int32_t node : element)
      ++incidence_offsets_[node + 1];
  for (std::size_t n = 0; n < nn; ++n)
    incidence_offsets_[n + 1] += incidence_offsets_[n];
  incidence_.resize(8 * ne);
  std::vector<std::size_t> fill(incidence_offsets_.begin(), incidence_offsets_.end() - 1);
  for (std::size_t k = 0; k < ne; ++k)
    for (int I = 0; I < 8; ++I)
      incidence_[fill[mesh_.elements[k][I]]++] = static_cast<std::int32_t>(8 * k + I);
  geometry_.resize(ne);
  element_forces_.assign(ne, Eigen::Matrix<double, 3, 8>::Zero());
  element_hourglass_forces_ = element_forces_;
  Q_.assign(ne, HexHourglassForces::Zero());
  g_ = Q_;
  hourglass_energy_.assign(ne, 0.0);
  trace_D_ = e_old_ = p_old_ = rho_middle_ = hourglass_energy_;
  S_old_.assign(ne, Mat<3>::Zero());
  f_stress_.assign(nn, Vec<3>::Zero());
  f_hourglass_ = f_stress_;
  f_external_ = f_stress_;
}

void HexSolid::prescribe_velocity(std::size_t node, int component, double value) {
  if (node >= prescribed_.size() || component < 0 || component > 2)
    throw std::invalid_argument("HexSolid::prescribe_velocity: node or component out of range");
  const auto bit = static_cast<std::uint8_t>(1u << component);
  if ((prescribed_[node] & bit) && prescribed_velocity_[node][component] != value)
    throw std::invalid_argument("HexSolid::prescribe_velocity: component " +
                                std::to_string(component) + " of node " + std::to_string(node) +
                                " is prescribed already at another value");
  prescribed_[node] |= bit;
  any_prescribed_ = true;
  prescribed_velocity_[node][component] = value;
  mesh_.v[node][component] = value;
  mesh_.a[node][component] = 0.0;
}

Vec<3> HexSolid::constraint_force(std::size_t node) const {
  Vec<3> force = Vec<3>::Zero();
  for (int i = 0; i < 3; ++i)
    if (prescribed_[node] & (1u << i))
      force[i] = -(f_stress_[node][i] + f_hourglass_[node][i] + f_external_[node][i]);
  return force;
}

double HexSolid::prescribed_power() const {
  double power = 0.0;
  const std::size_t nn = mesh_.node_count();
#pragma omp parallel for reduction(+ : power) schedule(static) if (parallel_worth(nn))
  for (std::size_t n = 0; n < nn; ++n)
    if (prescribed_[n]) power += constraint_force(n).dot(mesh_.v[n]);
  return power;
}

Vec<3> HexSolid::prescribed_reaction() const {
  Vec<3> reaction = Vec<3>::Zero();
  for (std::size_t n = 0; n < mesh_.node_count(); ++n)
    if (prescribed_[n]) reaction += constraint_force(n);
  return reaction;
}

void HexSolid::add_constraint_effect(double half) {
  constraint_work_ +=
      constraint_work<3>(mesh_.m, v_before_constraints_, mesh_.v) + half * prescribed_power();
  constraint_impulse_ += shard::constraint_impulse<3>(mesh_.m, v_before_constraints_, mesh_.v) +
                         half * prescribed_reaction();
}

void HexSolid::add_wall(const FeWall& wall) {
  if (!(std::abs(wall.normal.norm() - 1.0) < 1e-12))
    throw std::invalid_argument("HexSolid::add_wall: the normal must be a unit vector");
  if (!(wall.friction >= 0.0))
    throw std::invalid_argument("HexSolid::add_wall: friction must be >= 0");
  walls_.push_back(wall);
  wall_impulses_.assign(walls_.size(), Vec<3>::Zero());
  wall_forces_ = wall_impulses_;
}

void HexSolid::constrain_velocities(std::vector<Vec<3>>& v) const {
  for (std::size_t n = 0; n < v.size(); ++n)
    if (prescribed_[n])
      for (int i = 0; i < 3; ++i)
        if (prescribed_[n] & (1u << i)) v[n][i] = prescribed_velocity_[n][i];
}

void HexSolid::constrain_accelerations(std::vector<Vec<3>>& a) const {
  for (std::size_t n = 0; n < a.size(); ++n)
    if (prescribed_[n])
      for (int i = 0; i < 3; ++i)
        if (prescribed_[n] & (1u << i)) a[n][i] = 0.0;
}

template <class Rule>
void HexSolid::constrain_walls(double t, const Rule& rule) {
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const FeWall& wall = walls_[w];
    const kinematic_constraint::LocalPlane<3> plane{wall.point + t * wall.velocity, wall.normal,
                                                    wall.velocity, 0.0, wall.friction};
    wall_impulses_[w] += kinematic_constraint::sum_over_particles<3>(
        mesh_.node_count(), [&](std::size_t n) -> Vec<3> {
          return kinematic_constraint::constrain_particle<3>(plane, mesh_.x[n], mesh_.m[n],
                                                             touching_length_, mesh_.v[n], rule);
        });
  }
}

void HexSolid::start() {
  constrain_velocities(mesh_.v);
  const std::size_t ne = mesh_.element_count();
  Particles<3>& p = points_;
#pragma omp parallel for schedule(static) if (parallel_worth(ne))
  for (std::size_t k = 0; k < ne; ++k) {
    const HexNodes x = mesh_.element_positions(k);
    const HexNodes v = mesh_.element_velocities(k);
    geometry_[k] = hex_geometry(x);
    const HexGeometry& g = geometry_[k];
    p.rho[k] = p.m[k] / g.volume;
    p.L[k] = hex_velocity_gradient(g.B, v);
    p.q[k] = 0.0;
    trace_D_[k] = 0.0;
    g_[k] = hex_hourglass_velocities(g, v);
  }
  update_thermodynamic_state(materials_, p);
  set_characteristic_lengths();
  compute_forces();
}

void HexSolid::set_characteristic_lengths() {
  const std::size_t ne = mesh_.element_count();
  Particles<3>& p = points_;
#pragma omp parallel for schedule(static) if (parallel_worth(ne))
  for (std::size_t k = 0; k < ne; ++k) {
    const Material& material = materials_[p.material[k]];
    const double G =
        material.strength ? material.strength->shear_modulus(strength_state(material, p, k)) : 0.0;
    p.h[k] = hex_characteristic_length(geometry_[k], p.rho[k], p.c[k], G);
  }
}

void HexSolid::compute_forces() {
  const std::size_t ne = mesh_.element_count();
  const Particles<3>& p = points_;
  const HexHourglassParameters& hg = parameters_.hourglass;
#pragma omp parallel for schedule(static) if (parallel_worth(ne))
  for (std::size_t k = 0; k < ne; ++k) {
    const HexGeometry& g = geometry_[k];
    const Mat<3> sigma = p.S[k] - (p.p[k] + p.q[k]) * Mat<3>::Identity();
    element_forces_[k] = hex_internal_forces(g, sigma);
    const HexHourglassForces Q =
        hg.form == HexHourglassForm::stiffness ? Q_[k]
        : hg.form == HexHourglassForm::viscous
            ? HexHourglassForces(
                  hex_viscous_hourglass_coefficient(hg.coefficient, p.rho[k], p.c[k], g.volume) *
                  g_[k])
            : HexHourglassForces::Zero();
    element_hourglass_forces_[k] = hex_hourglass_nodal_forces(g, Q);
  }
  // Gather the nodal forces; a = f / m.
  const std::size_t nn = mesh_.node_count();
#pragma omp parallel for schedule(static) if (parallel_worth(nn))
  for (std::size_t n = 0; n < nn; ++n) {
    Vec<3> fs = Vec<3>::Zero(), fh = Vec<3>::Zero();
    for (std::size_t e = incidence_offsets_[n]; e < incidence_offsets_[n + 1]; ++e) {
      const std::size_t k = static_cast<std::size_t>(incidence_[e]) / 8;
      const int I = incidence_[e] % 8;
      fs += element_forces_[k].col(I);
      fh += element_hourglass_forces_[k].col(I);
    }
    f_stress_[n] = fs;
    f_hourglass_[n] = fh;
    mesh_.a[n] = (fs + fh + f_external_[n]) / mesh_.m[n];
  }
  constrain_accelerations(mesh_.a);
}

void HexSolid::set_external_forces(const std::vector<Vec<3>>& forces) {
  const std::size_t nn = mesh_.node_count();
  if (forces.size() != nn)
    throw std::invalid_argument("HexSolid::set_external_forces: " + std::to_string(forces.size()) +
                                " forces for " + std::to_string(nn) + " nodes");
#pragma omp parallel for schedule(static) if (parallel_worth(nn))
  for (std::size_t n = 0; n < nn; ++n) {
    f_external_[n] = forces[n];
    mesh_.a[n] = (f_stress_[n] + f_hourglass_[n] + forces[n]) / mesh_.m[n];
  }
  constrain_accelerations(mesh_.a);
}

double HexSolid::element_time_step(std::size_t k) const {
  const Particles<3>& p = points_;
  const double l = p.h[k];
  const double Q = trace_D_[k] < 0.0 ? parameters_.linear_viscosity * p.c[k] +
                                           parameters_.quadratic_viscosity * l * -trace_D_[k]
                                     : 0.0;
  return l / (Q + std::sqrt(Q * Q + p.c[k] * p.c[k]));
}

double HexSolid::stable_time_step() const {
  double dt = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < mesh_.element_count(); ++k)
    dt = std::min(dt, element_time_step(k));
  return parameters_.time_step_fraction * dt;
}

std::size_t HexSolid::time_step_element() const {
  std::size_t best = 0;
  double dt = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < mesh_.element_count(); ++k) {
    const double dt_k = element_time_step(k);
    if (dt_k < dt) {
      dt = dt_k;
      best = k;
    }
  }
  return best;
}

void HexSolid::step(double dt, double t) {
  advance(dt, t);
  finish_step(dt);
}

void HexSolid::advance(double dt, double t) {
  const double half = 0.5 * dt;
  const std::size_t nn = mesh_.node_count();
  const std::size_t ne = mesh_.element_count();
  Particles<3>& p = points_;
  // Half kick and drift of the nodes: mesh_.v holds v_{n+1/2} until the final half kick.
#pragma omp parallel for schedule(static) if (parallel_worth(nn))
  for (std::size_t n = 0; n < nn; ++n)
    mesh_.v[n] += half * mesh_.a[n];
  // The walls, then the prescribed components (which win, as for the particles).
  step_end_time_ = t + dt;
  const bool constrained = any_prescribed_ || !walls_.empty();
  if (constrained) v_before_constraints_.assign(mesh_.v.begin(), mesh_.v.end());
  if (!walls_.empty()) {
    wall_impulses_.assign(walls_.size(), Vec<3>::Zero());
    constrain_walls(t, kinematic_constraint::DriftRule{dt});
  }
  constrain_velocities(mesh_.v);
  // The walls' impulses change v; the prescribed components' reaction R_n is taken out of a_n, so
  // its half kick's impulse is dt R_n / 2 (constraint_work.hpp: the impulse times v').
  if (constrained) add_constraint_effect(half);
#pragma omp parallel for schedule(static) if (parallel_worth(nn))
  for (std::size_t n = 0; n < nn; ++n)
    mesh_.x[n] += dt * mesh_.v[n];
  // The elements' kinematics at the half step; the configuration at the end of the step.
  const HexHourglassParameters& hg = parameters_.hourglass;
#pragma omp parallel for schedule(static) if (parallel_worth(ne))
  for (std::size_t k = 0; k < ne; ++k) {
    const HexNodes v = mesh_.element_velocities(k);
    HexNodes x = mesh_.element_positions(k);
    geometry_[k] = hex_geometry(x);
    for (int I = 0; I < 8; ++I)
      x[I] -= half * v[I];
    const HexGeometry middle = hex_geometry(x);
    p.L[k] = hex_velocity_gradient(middle.B, v);
    trace_D_[k] = p.L[k].trace();
    g_[k] = hex_hourglass_velocities(middle, v);
    Vec<3> centroid = Vec<3>::Zero(), mean_v = Vec<3>::Zero();
    for (int I = 0; I < 8; ++I) {
      centroid += mesh_.x[mesh_.elements[k][I]] / 8.0;
      mean_v += v[I] / 8.0;
    }
    p.x[k] = centroid;
    p.v[k] = mean_v;
    S_old_[k] = p.S[k];
    e_old_[k] = p.e[k];
    p_old_[k] = p.p[k];
    // The bulk viscosity of the half step, with rho and l of the midpoint configuration.
    const double rho = p.m[k] / middle.volume;
    const double l = std::cbrt(middle.volume);
    const double trD = trace_D_[k];
    p.q[k] = trD < 0.0 ? rho * l *
                             (parameters_.quadratic_viscosity * l * trD * trD -
                              parameters_.linear_viscosity * p.c[k] * trD)
                       : 0.0;
    // The stiffness form's forces and the work of the control over the step.
    if (hg.form == HexHourglassForm::stiffness) {
      const HexHourglassForces Q_old = Q_[k];
      Q_[k] +=
          dt * hex_stiffness_hourglass_coefficient(hg.coefficient, rho, p.c[k], middle) * g_[k];
      hourglass_energy_[k] += half * ((Q_old + Q_[k]).array() * g_[k].array()).sum();
    } else if (hg.form == HexHourglassForm::viscous) {
      const double c_v =
          hex_viscous_hourglass_coefficient(hg.coefficient, rho, p.c[k], middle.volume);
      hourglass_energy_[k] += dt * c_v * g_[k].squaredNorm();
    }
    rho_middle_[k] = rho;
    p.rho[k] = rho;  // the strength model's state during the stress update
  }
  // The deviatoric stress: the materials' Jaumann rate and radial return.
  set_deviatoric_stress_rate(materials_, p);
#pragma omp parallel for schedule(static) if (parallel_worth(ne))
  for (std::size_t k = 0; k < ne; ++k)
    p.S[k] += dt * p.dS[k];
  return_to_yield_surface(materials_, p, dt, true);
  // The energy: a predictor with p_n, then the midpoint pressure.
  const auto energy = [&](bool corrector) {
#pragma omp parallel for schedule(static) if (parallel_worth(ne))
    for (std::size_t k = 0; k < ne; ++k) {
      const Mat<3> D = 0.5 * (p.L[k] + p.L[k].transpose());
      const double pressure = corrector ? 0.5 * (p_old_[k] + p.p[k]) : p_old_[k];
      const double power =
          (0.5 * (S_old_[k] + p.S[k]).array() * D.array()).sum() - (pressure + p.q[k]) * D.trace();
      p.de[k] = power / rho_middle_[k];
      p.e[k] = e_old_[k] + dt * p.de[k];
    }
  };
#pragma omp parallel for schedule(static) if (parallel_worth(ne))
  for (std::size_t k = 0; k < ne; ++k)
    p.rho[k] = p.m[k] / geometry_[k].volume;
  energy(false);
  update_thermodynamic_state(materials_, p);  // p_{n+1} of the predicted e
  energy(true);
  update_thermodynamic_state(materials_, p);
  set_characteristic_lengths();
  compute_forces();
}

void HexSolid::finish_step(double dt) {
  const double half = 0.5 * dt;
  const std::size_t nn = mesh_.node_count();
#pragma omp parallel for schedule(static) if (parallel_worth(nn))
  for (std::size_t n = 0; n < nn; ++n)
    mesh_.v[n] += half * mesh_.a[n];
  const bool constrained = any_prescribed_ || !walls_.empty();
  if (constrained) v_before_constraints_.assign(mesh_.v.begin(), mesh_.v.end());
  if (!walls_.empty()) {
    constrain_walls(step_end_time_, kinematic_constraint::ContactRule{});
    for (std::size_t w = 0; w < walls_.size(); ++w)
      wall_forces_[w] = wall_impulses_[w] / dt;
  }
  constrain_velocities(mesh_.v);
  // The walls' impulses change v; the prescribed components' reaction R_{n+1} is taken out of
  // a_{n+1}, so its half kick's impulse is dt R_{n+1} / 2 (constraint_work.hpp: the impulse times
  // v').
  if (constrained) add_constraint_effect(half);
}

HexSolidEnergies HexSolid::energies() const {
  HexSolidEnergies out;
  for (std::size_t n = 0; n < mesh_.node_count(); ++n)
    out.kinetic += 0.5 * mesh_.m[n] * mesh_.v[n].squaredNorm();
  for (std::size_t k = 0; k < mesh_.element_count(); ++k) {
    out.internal += points_.m[k] * points_.e[k];
    out.hourglass += hourglass_energy_[k];
  }
  out.constraint_work = constraint_work_;
  return out;
}

void HexSolid::save_state(StateArchive& archive, const std::string& prefix) const {
  archive.put(prefix + "x", mesh_.x);
  archive.put(prefix + "v", mesh_.v);
  archive.put(prefix + "a", mesh_.a);
  archive.put(prefix + "external_forces", f_external_);
  if (!walls_.empty()) archive.put(prefix + "wall_forces", wall_forces_);
  points_.for_each_field([&](const FieldInfo& info, const auto& values) {
    archive.put(prefix + "points/" + std::string(info.name), values);
  });
  archive.put(prefix + "hourglass_forces", Q_);
  archive.put(prefix + "hourglass_velocities", g_);
  archive.put(prefix + "hourglass_energy", hourglass_energy_);
  archive.put(prefix + "trace_D", trace_D_);
  archive.put_value(prefix + "constraint_work", constraint_work_);
  archive.put(prefix + "constraint_impulse", std::vector<Vec<3>>{constraint_impulse_});
}

void HexSolid::restore_state(const StateArchive& archive, const std::string& prefix) {
  const auto get = [&](const std::string& name, auto& values, std::size_t count) {
    archive.get(prefix + name, values);
    if (values.size() != count)
      throw StateArchiveError("state entry " + prefix + name + " has " +
                              std::to_string(values.size()) + " values for " +
                              std::to_string(count));
  };
  const std::size_t nn = mesh_.node_count(), ne = mesh_.element_count();
  get("x", mesh_.x, nn);
  get("v", mesh_.v, nn);
  get("a", mesh_.a, nn);
  get("external_forces", f_external_, nn);
  if (!walls_.empty()) get("wall_forces", wall_forces_, walls_.size());
  points_.for_each_field([&](const FieldInfo& info, auto& values) {
    get("points/" + std::string(info.name), values, ne);
  });
  get("hourglass_forces", Q_, ne);
  get("hourglass_velocities", g_, ne);
  get("hourglass_energy", hourglass_energy_, ne);
  get("trace_D", trace_D_, ne);
  // A checkpoint from before the constraints' work was kept has none: counted from here on.
  constraint_work_ = archive.contains(prefix + "constraint_work")
                         ? archive.get_value<double>(prefix + "constraint_work")
                         : 0.0;
  constraint_impulse_ = Vec<3>::Zero();
  if (archive.contains(prefix + "constraint_impulse")) {
    std::vector<Vec<3>> impulse;
    get("constraint_impulse", impulse, 1);
    constraint_impulse_ = impulse[0];
  }
  for (std::size_t k = 0; k < ne; ++k)
    geometry_[k] = hex_geometry(mesh_.element_positions(k));
  compute_forces();
}

}  // namespace shard
