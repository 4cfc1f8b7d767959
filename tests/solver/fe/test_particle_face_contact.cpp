// The SPH-FE contact's pieces (fe/hex_surface.hpp, fe/particle_face_potential.hpp,
// fe/particle_face_contact.hpp): the surface of a hexahedral mesh faces outward and covers its
// area; the potential's force is minus its energy's derivative and never weakens with depth;
// the forces on a particle and on a warped face's nodes are minus the gradients of the one
// energy (a conservative contact) and cancel (momentum), and friction's heat is the work it takes.

#include <gtest/gtest.h>

#include <Eigen/Geometry>  // cross products

#include <cmath>
#include <vector>

#include "shard/contact/contact_interaction.hpp"
#include "shard/fe/hex_surface.hpp"
#include "shard/fe/particle_face_contact.hpp"

namespace shard {
namespace {

constexpr double kDp = 1e-3, kH = 1.3e-3;

/// An interaction of body 0 with K = 1 GPa, n = 4 at dp = 1 mm, h = 1.3 mm (cubic spline).
ParticleFaceInteraction interaction(double friction = 0.0) {
  const Kernel<3> kernel;
  ParticleFaceInteraction c;
  c.body = 0;
  c.stiffness = 1e9;
  c.spacing = kDp;
  c.smoothing_length = kH;
  c.modulus = 1e10;
  c.friction.static_coefficient = c.friction.dynamic_coefficient = friction;
  c.potential =
      ParticleFacePotential(ContactPotential{1e9, 4.0, kernel.value(kDp, kH)}, kernel, kH);
  return c;
}

TEST(HexSurface, TheBoundaryFacesOfABoxFaceOutwardAndCoverItsArea) {
  const HexMesh mesh = box_hex_mesh(2, 3, 1, 2.0, 3.0, 0.5);
  const std::vector<HexFace> faces = hex_boundary_faces(mesh);
  EXPECT_EQ(faces.size(), 2u * (2 * 3 + 2 * 1 + 3 * 1));
  const Vec<3> centre(1.0, 1.5, 0.25);
  double area = 0.0;
  for (const HexFace& face : faces) {
    const auto& x = mesh.x;
    const Vec<3> n = 0.5 * (x[face.nodes[2]] - x[face.nodes[0]])
                               .cross(x[face.nodes[3]] - x[face.nodes[1]]);  // area vector
    area += n.norm();
    const Vec<3> middle =
        0.25 * (x[face.nodes[0]] + x[face.nodes[1]] + x[face.nodes[2]] + x[face.nodes[3]]);
    EXPECT_GT(n.dot(middle - centre), 0.0) << "face of element " << face.element;
  }
  EXPECT_NEAR(area, 2.0 * (2.0 * 3.0 + 2.0 * 0.5 + 3.0 * 0.5), 1e-12);
}

TEST(ParticleFacePotential, ItsForceIsMinusItsEnergysSlopeAndNeverWeakensWithDepth) {
  const ParticleFacePotential potential = interaction().potential;
  const double reach = potential.reach();
  EXPECT_DOUBLE_EQ(reach, kH);
  EXPECT_EQ(potential.force_density(reach), 0.0);
  EXPECT_EQ(potential.energy_density(reach), 0.0);
  // At d = dp / 2 the particle meets its mirror one spacing away: the pair force of
  // contact_potential.hpp, p_c(dp) |W'(dp)| = K n |W'(dp)|.
  const Kernel<3> kernel;
  EXPECT_NEAR(potential.force_density(0.5 * kDp), 1e9 * 4.0 * -kernel.derivative(kDp, kH),
              1e-12 * potential.force_density(0.5 * kDp));
  // d* lies inside the support, where the kernel's force peaks.
  EXPECT_GT(potential.peak_distance(), 0.0);
  EXPECT_LT(potential.peak_distance(), 0.5 * kDp);
  double previous = potential.force_density(-0.5 * kH);
  for (double d = -0.5 * kH; d < reach; d += 1e-3 * kH) {
    const double delta = 1e-7 * kH;
    const double slope =
        (potential.energy_density(d + delta) - potential.energy_density(d - delta)) / (2 * delta);
    const double f = potential.force_density(d);
    EXPECT_NEAR(f, -slope, 1e-5 * potential.force_density(0.0)) << "d = " << d;
    EXPECT_LE(f, previous * (1 + 1e-12)) << "the force grew with d at " << d;
    EXPECT_GE(potential.stiffness_density(d), 0.0);
    previous = f;
  }
}

/// One particle of body 0 at y, of 1 mm^3 and density 2700, moving at v.
Particles<3> one_particle(const Vec<3>& y, const Vec<3>& v = Vec<3>::Zero()) {
  Particles<3> p;
  p.resize(1);
  p.x[0] = y;
  p.v[0] = v;
  p.rho[0] = 2700.0;
  p.m[0] = 2700.0 * kDp * kDp * kDp;
  p.body[0] = 0;
  p.a[0] = Vec<3>::Zero();
  p.de[0] = 0.0;
  return p;
}

/// A single 2 x 2 x 1 mm hexahedron whose top face (z = 0) is warped: one corner raised 0.2 mm.
HexMesh warped_block() {
  HexMesh mesh = box_hex_mesh(1, 1, 1, 2e-3, 2e-3, 1e-3);
  for (Vec<3>& x : mesh.x)
    x.z() -= 1e-3;
  mesh.x[7].z() += 2e-4;  // node (0, 1, 1): top face, corner (0, 2 mm)
  mesh.m.assign(mesh.node_count(), 1e-3);
  return mesh;
}

TEST(ParticleFaceContact, TheForcesAreMinusTheGradientsOfOneEnergyAndCancel) {
  HexMesh mesh = warped_block();
  ParticleFaceContact contact(mesh, {interaction()});
  const auto evaluate = [&](const HexMesh& m, const Vec<3>& y, std::vector<Vec<3>>& nodes) {
    Particles<3> p = one_particle(y);
    nodes.assign(m.node_count(), Vec<3>::Zero());
    contact.add_forces(p, 1, m, 0.0, nodes);
    return std::pair<Vec<3>, double>(p.a[0] * p.m[0], contact.energy());
  };
  // Above the face's middle, over a warped triangle, near an edge, and behind the face.
  for (const Vec<3> y : {Vec<3>(1.0e-3, 1.0e-3, 4e-4), Vec<3>(0.4e-3, 1.5e-3, 5e-4),
                         Vec<3>(1.9e-3, 0.3e-3, 3e-4), Vec<3>(0.7e-3, 0.8e-3, -1e-4)}) {
    std::vector<Vec<3>> nodes;
    const auto [force, energy] = evaluate(mesh, y, nodes);
    ASSERT_GT(force.norm(), 0.0) << y.transpose();
    EXPECT_GT(energy, 0.0);
    // Momentum: the nodes' reactions sum to minus the particle's force.
    Vec<3> sum = force;
    for (const Vec<3>& f : nodes)
      sum += f;
    EXPECT_LT(sum.norm(), 1e-13 * force.norm()) << y.transpose();
    // The particle's force: minus the energy's gradient in y.
    const double delta = 1e-9;
    std::vector<Vec<3>> unused;
    for (int d = 0; d < 3; ++d) {
      Vec<3> plus = y, minus = y;
      plus[d] += delta;
      minus[d] -= delta;
      const double slope =
          (evaluate(mesh, plus, unused).second - evaluate(mesh, minus, unused).second) /
          (2 * delta);
      EXPECT_NEAR(force[d], -slope, 1e-5 * force.norm()) << "particle, axis " << d;
    }
    // A node's force: minus the energy's gradient in its position (the top face's nodes 4-7).
    for (int node = 4; node < 8; ++node)
      for (int d = 0; d < 3; ++d) {
        HexMesh plus = mesh, minus = mesh;
        plus.x[node][d] += delta;
        minus.x[node][d] -= delta;
        const double slope =
            (evaluate(plus, y, unused).second - evaluate(minus, y, unused).second) / (2 * delta);
        EXPECT_NEAR(nodes[node][d], -slope, 1e-5 * force.norm())
            << "node " << node << ", axis " << d << ", particle at " << y.transpose();
      }
    if (y.z() < 0.0) EXPECT_EQ(contact.penetrating_particles(), 1);
  }
}

TEST(ParticleFaceContact, FrictionOpposesSlidingAndItsHeatIsItsWork) {
  HexMesh mesh = warped_block();
  mesh.x[7].z() -= 2e-4;  // flat
  mesh.v.assign(mesh.node_count(), Vec<3>(0.0, 1.0, 0.0));
  ParticleFaceContact contact(mesh, {interaction(0.3)});
  Particles<3> p = one_particle(Vec<3>(1e-3, 1e-3, 4e-4), Vec<3>(2.0, 1.0, -1.0));
  std::vector<Vec<3>> nodes(mesh.node_count(), Vec<3>::Zero());
  contact.add_forces(p, 1, mesh, 1e-9, nodes);
  const Vec<3> force = p.a[0] * p.m[0];
  // The normal force along +z, the friction along -x (the sliding is (2, 0) m/s relative to
  // the face), mu times the normal force (the stick cap is far: 1 ns).
  EXPECT_GT(force.z(), 0.0);
  EXPECT_NEAR(force.x(), -0.3 * force.z(), 1e-12 * force.z());
  EXPECT_NEAR(force.y(), 0.0, 1e-12 * force.z());
  // The heat is the power friction takes from the relative sliding, F_t . v_t = 0.3 f 2 m/s.
  EXPECT_NEAR(p.de[0] * p.m[0], 0.3 * force.z() * 2.0, 1e-12 * force.z());
  Vec<3> sum = force;
  for (const Vec<3>& f : nodes)
    sum += f;
  EXPECT_LT(sum.norm(), 1e-13 * force.norm());
}

}  // namespace
}  // namespace shard
