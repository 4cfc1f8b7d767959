// D1 (docs/validation.md) in hexahedral finite elements at the CI resolution: the sample
// samples/taylor-bar/taylor-bar-quarter-fe-ci.toml as it is, the quarter of the bar (symmetry
// planes x = 0 and y = 0) meshed with the O-grid of about 0.4 mm (5265 one-point hexahedra with
// the Flanagan-Belytschko stiffness hourglass control), bilinear copper on the rigid frictionless
// wall at 227 m/s, 80 us. Measured on the nodes, which lie on the bar's surface: the final length
// is the highest node less the lowest one's height above the wall (a bar that has sprung back is
// measured from its own bottom), the mushroom radius the largest
// distance of a node from the axis (no half spacing: samples/taylor-bar/measure.sh --fe-part
// measures the same way).
// Tolerances: the length within D1's 3 % (measured -2.1 %); the radius converges from below
// (-28 %, -13.0 %, -4.6 % at 0.8, 0.4, 0.267 mm: samples/taylor-bar/README.md, "FE"), so at this
// resolution it is held within 15 % and below the reference: a radius above it, or a length
// outside 3 %, means the element, the mesher or the wall changed. Also: the initial kinetic
// energy is that of the mesh's polygonal section (exact to round-off), the wall only takes
// energy, the bar is at rest at 80 us, no node is through the wall, and the hourglass energy
// stays below 3 % of the internal energy (measured 1.8 %; issue 26 asks below 1 %, not met).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "shard/case/case_reader.hpp"
#include "shard/fe/fe_parts.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/preprocessor/cylinder_hex_mesh.hpp"
#include "shard/simulation/simulation.hpp"
#include "support/sample_path.hpp"

namespace shard {
namespace {

TEST(TaylorBarFe, HexahedralQuarterAtCiResolution) {
  const CaseSpec spec =
      read_case_file(testing::sample_path("taylor-bar/taylor-bar-quarter-fe-ci.toml"));
  Simulation<3> simulation(build_model<3>(spec));
  const BodySpec& body = spec.bodies.at(0);
  const CylinderHexMeshDivisions divisions =
      cylinder_hex_mesh_divisions(body.shape.radius, body.shape.length, body.spacing);
  // The quarter of the prism over the inscribed polygon: 1/2 rho V v^2.
  const double volume =
      cylinder_hex_mesh_section_area(body.shape.radius, divisions.core) * body.shape.length / 4.0;
  const double kinetic = 0.5 * 8930.0 * volume * 227.0 * 227.0;
  const double initial_energy = simulation.diagnostics().total_energy();
  EXPECT_NEAR(simulation.diagnostics().kinetic_energy / kinetic, 1.0, 1e-12);
  while (!simulation.finished())
    simulation.step();
  const HexSolid& bar = simulation.package<FeParts>().parts()[0];
  const HexMesh& mesh = bar.mesh();
  double top = 0.0, radius = 0.0, lowest = 1e300;
  for (std::size_t n = 0; n < mesh.node_count(); ++n) {
    top = std::max(top, mesh.x[n].z());
    radius = std::max(radius, std::hypot(mesh.x[n].x(), mesh.x[n].y()));
    lowest = std::min(lowest, mesh.x[n].z());
  }
  // The nodes start on the wall (z = 0): a bar that has sprung back off it is measured from its
  // lowest node, as samples/taylor-bar/measure.sh does.
  const double length = top - std::max(0.0, lowest);
  const HexSolidEnergies energies = bar.energies();
  const double change = (simulation.diagnostics().total_energy() - initial_energy) / initial_energy;
  std::printf(
      "D1 FE quarter, %zu hexahedra, %ld steps: length %.3f mm (%+.2f %%), radius %.3f mm "
      "(%+.2f %%); kinetic %.4f J of %.3f J, internal %.3f J, hourglass %.4f J (%.2f %% of the "
      "internal), total energy change %+.4f\n",
      mesh.element_count(), simulation.step_index(), length * 1e3, 100.0 * (length / 0.0215 - 1.0),
      radius * 1e3, 100.0 * (radius / 0.0071 - 1.0), energies.kinetic, kinetic, energies.internal,
      energies.hourglass, 100.0 * energies.hourglass / energies.internal, change);
  EXPECT_NEAR(length / 0.0215, 1.0, 0.03);
  EXPECT_LT(radius, 0.0071) << "the radius converges from below";
  EXPECT_NEAR(radius / 0.0071, 1.0, 0.15);
  EXPECT_LE(change, 0.0) << "the wall only takes energy";
  EXPECT_GT(change, -0.02) << "measured -0.6 %";
  EXPECT_LT(energies.kinetic, 0.01 * kinetic) << "at rest at 80 us";
  EXPECT_GT(lowest, -1e-12) << "no node through the wall";
  EXPECT_LT(energies.hourglass, 0.03 * energies.internal);
}

}  // namespace
}  // namespace shard
