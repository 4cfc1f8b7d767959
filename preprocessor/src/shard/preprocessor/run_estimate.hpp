#pragma once
// What a case will cost, estimated from its specification alone, before any particle is made:
// the particles of each body, the neighbours of a particle, the memory the model holds, the steps
// and the size of the result. `shard run` refuses a case whose memory exceeds what the machine has
// (memory_check.hpp) and `shard run --dry-run` prints the estimate (docs/cli.md).
//
// Particles: a box on the cubic lattice has round(L_d / s) cells per side, exactly as the fill
// makes them; any other shape V / v_s, its volume V (exact for primitives, of the file's surface
// or mesh for geometry files) over the volume of a lattice point v_s: s^Dim on the cubic lattice
// and for the polar fill, s^3 / sqrt(2) hcp and (sqrt(3) / 2) s^2 hexagonal in 2D, one point per
// cell of volume 0.22 h^3 for a tetrahedral mesh fill of element size h (the two Gmsh meshes of
// the sphere in docs/preprocessor.md, "Measured", give 0.21 and 0.22), the stress-point
// formulation's nodes and 2^Dim stress points per cell (1 in 1D). Symmetry planes keep the
// fraction of the body's bounding box on their modelled side (exact for a box, and for a round
// shape centred on the plane). A particle set gives its own count.
//
// Neighbours: an interior particle of spacing s has h = eta s (smoothing_length.hpp) and lists
// every particle within kappa h (1 + skin) (neighbour_search.hpp), so
//   n_nb = B_Dim (kappa eta (1 + skin))^Dim - 1,
// B_Dim the volume of the unit ball (2, pi, 4 pi / 3), whatever the lattice (h follows each
// particle's own volume, so n_nb is the same on the cubic and hcp lattices). Boundary particles
// have fewer: the figure is an upper bound.
//
// Memory per particle: the fields of Particles<Dim> (counted from the struct), and for the rest
// (integrator, neighbour search, pair list, the formulation's arrays) a + b n_nb
// bytes, a and b per formulation and dimension measured once on boxes with the Simulation built and
// stepped (tests/preprocessor/test_run_estimate.cpp, which checks the estimate against the resident
// memory); the measured figures are kept in run_estimate.cpp with the formula. Materials that
// keep bonds (pair damage, Johnson-Cook fracture, Grady-Kipp damage: physics_packages.hpp) add
// 96 bytes a neighbour (measured likewise). Other packages' arrays (contact pairs, the burn) are
// not counted.
//
// Steps: end_time / dt_0 with dt_0 = cfl h / c_0 (time_step.hpp: the Courant limit at rest), c_0
// the sound speed of the material at the body's density and initial energy as the solver sets it
// (the longitudinal speed sqrt(c^2 + 4 G / (3 rho)) for a solid with strength), capped by
// run.max_time_step and run.max_steps. Output: (end_time / interval + 1) output steps (2 without
// an interval) of every field of Particles<Dim> (the result writer writes them all).

#include <string>
#include <vector>

#include "shard/case/case_spec.hpp"

namespace shard {

struct BodyEstimate {
  std::string name;
  double particles = 0.0;        ///< after the symmetry planes (0 for an FE body)
  double elements = 0.0;         ///< an FE body's hexahedra (discretisation = "fe"), else 0
  double nodes = 0.0;            ///< an FE body's nodes, else 0
  double spacing = 0.0;          ///< m, the spacing that sets its h (0 for a mesh-filled set)
  std::string basis;             ///< how the count was made, for the dry run's output
  double neighbours = 0.0;       ///< per interior particle
  double sound_speed = 0.0;      ///< m/s, c_0
  double first_time_step = 0.0;  ///< s, cfl h / c_0
};

struct RunEstimate {
  int dimension = 3;
  std::vector<BodyEstimate> bodies;
  double particles = 0.0;    ///< in all
  double neighbours = 0.0;   ///< per particle, the particle-weighted mean over the bodies
  double field_bytes = 0.0;  ///< per particle, the fields of Particles<Dim>
  double other_bytes = 0.0;  ///< per particle: pairs, integrator, formulation, bonds
  bool bonds = false;        ///< the materials keep bonds (damage): 96 bytes a neighbour more
  double fe_elements = 0.0;  ///< the FE bodies' hexahedra, in all
  double fe_nodes = 0.0;     ///< the FE bodies' nodes, in all
  /// particles x (field_bytes + other_bytes) + the FE bodies' elements x kFeElementBytes and
  /// nodes x kFeNodeBytes
  double memory_bytes = 0.0;
  double first_time_step = 0.0;  ///< s, the smallest over the bodies
  double steps = 0.0;            ///< to the end time (or run.max_steps)
  double output_steps = 0.0;     ///< output steps written
  /// of the result file: output steps x (particles x the bytes of the fields an output step
  /// writes, [output].fields with those every result has, + the FE parts' nodal and element
  /// fields)
  double output_bytes = 0.0;

  double bytes_per_particle() const { return field_bytes + other_bytes; }
};

/// The estimate of a case (see above). Reads the geometry of file shapes (surface only: no
/// volume mesh, no fill) and the header of particle sets; allocates nothing in proportion to the
/// particles. Throws what the case builder throws for a shape it cannot take.
RunEstimate estimate_run(const CaseSpec& spec);

/// Bytes of the fields of Particles<Dim> for one particle, counted from the struct.
double particle_field_bytes(int dimension);

/// An FE body's memory (fe/hex_solid.hpp's arrays), beside its integration point (a
/// Particles<3> entry, particle_field_bytes(3)): per hexahedron its geometry (V, B and the
/// hourglass vectors gamma: 57 doubles), nodal and hourglass forces (48), hourglass forces and
/// velocities (24), S_n (9), 6 scalars, 8 incidence entries and the model's copy of its
/// connectivity (int32 each); per node X, x, v, a, three force arrays and the contact force (8
/// vectors), m, the prescribed components, and the model's copy of X, x and v.
inline constexpr double kFeElementBytes = 8.0 * (57 + 48 + 24 + 9 + 6) + 4.0 * 16;
inline constexpr double kFeNodeBytes = 8.0 * (8 * 3 + 1) + 8.0 + 8.0 * 9;
/// Bytes a step of the result file takes per FE node (position, displacement, velocity,
/// acceleration, contact force, mass) and per element (stress and deviatoric stress, 9 scalars).
inline constexpr double kFeNodeOutputBytes = 8.0 * (5 * 3 + 1);
inline constexpr double kFeElementOutputBytes = 8.0 * (2 * 9 + 9);

/// The memory per particle besides the fields (the measured a + b n_nb above), in bytes.
double other_bytes_per_particle(int dimension, FormulationKind formulation, double neighbours);

/// Interior neighbours of a particle (see above); skin as run.neighbour_skin.
double neighbours_per_particle(int dimension, double smoothing_length_factor, double skin);

}  // namespace shard
