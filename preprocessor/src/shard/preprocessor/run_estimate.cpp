#include "shard/preprocessor/run_estimate.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "shard/io/hdf5_support.hpp"
#include "shard/io/result_writer.hpp"
#include "shard/kernels/kernel.hpp"
#include "shard/materials/material.hpp"
#include "shard/materials/material_library.hpp"
#include "shard/particles/particles.hpp"
#include "shard/preprocessor/case_vector.hpp"
#include "shard/preprocessor/fe_body_mesh.hpp"
#include "shard/preprocessor/geometry.hpp"
#include "shard/preprocessor/primitive_body.hpp"
#include "shard/simulation/physics_packages.hpp"

namespace shard {

namespace {

/// Volume of one tetrahedron of a Gmsh mesh of element size h, over h^3: the sphere of radius
/// 10 mm of docs/preprocessor.md ("Measured") gives 56 982 cells at 0.7 mm (0.214) and 529 924 at
/// 0.33 mm (0.220).
constexpr double kTetrahedronVolumeFactor = 0.22;

/// The memory per particle besides the fields, a + b n_nb bytes (run_estimate.hpp): the resident
/// growth of a Simulation built from a box of elastic steel and stepped twice, less the fields,
/// at eta = 1.2 and 1.5 (the two give a and b), on one thread, measured here with
/// tests/preprocessor/test_run_estimate.cpp (1D 50 000 particles, 2D 62 500, 3D 64 000; 2D and
/// 3D stress-point 78 376 and 73 261). It holds the integrator's half-step state, the neighbour
/// search (positions and h at the build, the cell list), the pair list (4 bytes a neighbour, and
/// as much again in the per-thread lists it is assembled from), the formulation's own arrays
/// (total-lagrangian: the reference bonds with their scalar kernel gradients and hourglass
/// weights; no pair list, which it does not read) and, in 1D, the allocator's granularity. The
/// total-lagrangian row was measured again after the bonds shrank (docs/performance.md,
/// "Memory"), with the test's RunEstimate.DISABLED_MeasureOtherBytes. Packages' arrays (pair
/// damage's bond state, contact pairs) are not in it. Index: dimension - 1, then FormulationKind.
struct OtherBytes {
  double per_particle;
  double per_neighbour;
};
constexpr OtherBytes kOtherBytes[3][5] = {
    // standard, cnsph, total-lagrangian, moving-referential, stress-point
    {{63, 21.8}, {80, 22.0}, {223, 22.6}, {68, 20.9}, {285, 12.7}},  // 1D
    {{149, 9.5}, {181, 9.8}, {648, 7.3}, {146, 9.6}, {68, 44.2}},    // 2D
    {{376, 6.5}, {462, 6.4}, {627, 14.0}, {382, 6.4}, {347, 33.9}},  // 3D
};

/// The bytes a neighbour adds when the materials keep bonds (keeps_bonds, physics_packages.hpp:
/// pair damage, Johnson-Cook fracture or Grady-Kipp damage): the bond list with its reference
/// kernel gradients (one scalar a bond), the damage state of each bond and their scratch.
/// Measured with RunEstimate.DISABLED_MeasureOtherBytes (tests/preprocessor/test_run_estimate.cpp:
/// the resident growth of the built and twice-stepped Simulation) on boxes of al-6061-t6 with
/// strain pair damage (2D 110 889 particles, 3D 125 000 and 1D 100 000: 79, 73 and 90 bytes a
/// neighbour), against the same boxes without damage; 96 before the bonds' reference gradient
/// became a scalar.
constexpr double kBondBytesPerNeighbour = 76;

/// The number of particles in a particle set file: the length of its /volume dataset.
double particle_set_count(const std::filesystem::path& path) {
  hdf5::ErrorSilencer silence;
  hdf5::Handle file = hdf5::checked(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose,
                                    "cannot open particle set file " + path.string());
  hdf5::Handle volume = hdf5::open_dataset(file.get(), "volume");
  const auto shape = hdf5::dataset_shape(volume.get());
  if (shape.size() != 1)
    throw std::runtime_error(path.string() + ": 'volume' must be one-dimensional");
  return static_cast<double>(shape[0]);
}

/// Lattice points per spacing^Dim of a fill method (1 for the cubic lattice, the polar fill and
/// the relaxed fill, which keeps the cubic lattice's points).
double points_per_cell(FillMethod fill, int dimension) {
  if (fill != FillMethod::hcp) return 1.0;
  return dimension == 3 ? std::numbers::sqrt2 : 2.0 / std::numbers::sqrt3;
}

/// The fraction of the box [min, max] on the modelled side (d > 0) of every symmetry plane.
template <int Dim>
double modelled_fraction(const CaseSpec& spec, const Vec<Dim>& min, const Vec<Dim>& max) {
  double fraction = 1.0;
  for (const BoundarySpec& boundary : spec.boundaries) {
    if (boundary.type != BoundaryType::symmetry_plane) continue;
    const Vec<Dim> n = first_components<Dim>(boundary.normal).normalized();
    const Vec<Dim> point = first_components<Dim>(boundary.point);
    // The box's extent along n, measured from the plane.
    double lo = 0.0, hi = 0.0;
    for (int d = 0; d < Dim; ++d) {
      const double a = n[d] * (min[d] - point[d]), b = n[d] * (max[d] - point[d]);
      lo += std::min(a, b);
      hi += std::max(a, b);
    }
    if (hi <= 0.0) return 0.0;
    if (lo < 0.0) fraction *= hi / (hi - lo);
  }
  return fraction;
}

struct Count {
  double particles = 0.0;
  double spacing = 0.0;
  std::string basis;
};

std::string fill_name(FillMethod fill) {
  return std::string(kFillMethodNames.name(fill));
}

template <int Dim>
Count primitive_count(const CaseSpec& spec, const BodySpec& body) {
  const PrimitiveExtent<Dim> extent = primitive_body_extent<Dim>(body);
  const double s = body.spacing;
  const bool staggered = spec.run.formulation == FormulationKind::stress_point;
  Count count{0.0, s, ""};
  double cells = 0.0;
  if (body.shape.type == ShapeType::box || body.shape.type == ShapeType::plate) {
    if (body.shape.fill == FillMethod::lattice || staggered) {
      cells = 1.0;
      double nodes = 1.0;
      // An even count where a symmetry plane crosses the centre, as fill_box is given it.
      const std::array<const BoundarySpec*, 3> planes = lattice_symmetry_planes<Dim>(body, spec);
      for (int d = 0; d < Dim; ++d) {
        const double n = static_cast<double>(
            staggered ? std::max(1L, std::lround((extent.max[d] - extent.min[d]) / s))
                      : lattice_point_count(extent.max[d] - extent.min[d], s,
                                            planes[static_cast<std::size_t>(d)] != nullptr));
        cells *= n;
        nodes *= n + 1.0;
      }
      count.particles = staggered ? nodes : cells;
      count.basis = "exact: whole cells of the lattice";
    }
  }
  if (count.particles == 0.0) {
    cells = extent.volume / std::pow(s, Dim);
    count.particles = cells * (staggered ? 1.0 : points_per_cell(body.shape.fill, Dim));
    count.basis = "shape volume / volume of a lattice point (" +
                  (staggered ? std::string("stress-point") : fill_name(body.shape.fill)) + ")";
  }
  if (staggered) {
    // Velocity particles on the nodes (about one per cell for a round shape), then the stress
    // particles at the Gauss points of each cell (case_builder.cpp: 2 per direction beyond 1D).
    const double points = Dim == 1 ? 1.0 : std::pow(2.0, Dim);
    count.particles += cells * points;
  }
  const double fraction = modelled_fraction<Dim>(spec, extent.min, extent.max);
  if (fraction < 1.0) {
    count.particles *= fraction;
    count.basis += ", the modelled side of the symmetry planes";
  }
  return count;
}

/// A geometry file: its surface read (no volume mesh, no fill), or the cells of its volume mesh.
Count file_count_3d(const CaseSpec& spec, const BodySpec& body) {
  const ShapeSpec& shape = body.shape;
  GeometryOptions options;
  options.placement = {shape.scale, shape.rotate_deg, shape.translate};
  options.mesh_size = shape.mesh_size;
  options.spacing = body.spacing;
  options.volume_mesh = false;
  options.repair = shape.repair;
  const Geometry geometry = load_geometry(shape.path, options);
  Count count{0.0, body.spacing, ""};
  if (shape.fill == FillMethod::mesh) {
    if (geometry.mesh) {
      count.particles = static_cast<double>(geometry.mesh->cell_count());
      count.basis = "exact: the cells of the volume mesh";
    } else {
      const double h = shape.mesh_size > 0.0 ? shape.mesh_size : body.spacing;
      count.particles = geometry.volume / (kTetrahedronVolumeFactor * h * h * h);
      count.basis = "shape volume / 0.22 h^3 (a tetrahedron of Gmsh's mesh of size h)";
    }
  } else {
    count.particles = geometry.volume / std::pow(body.spacing, 3) * points_per_cell(shape.fill, 3);
    count.basis = "volume of the file's shape (" + to_string(geometry.volume_source) +
                  ") / volume of a lattice point (" + fill_name(shape.fill) + ")";
  }
  Vec<3> min = Vec<3>::Constant(std::numeric_limits<double>::infinity()), max = -min;
  for (const Vec<3>& v : geometry.surface.vertices) {
    min = min.cwiseMin(v);
    max = max.cwiseMax(v);
  }
  if (!geometry.surface.vertices.empty()) {
    const double fraction = modelled_fraction<3>(spec, min, max);
    if (fraction < 1.0) {
      count.particles *= fraction;
      count.basis += ", the modelled side of the symmetry planes";
    }
  }
  return count;
}

/// A planar shape (2D file body): the cells of its mesh, or its area over a lattice point's; on
/// symmetry planes (lines) the fraction of its box on their modelled side, as in 3D.
Count file_count_2d(const CaseSpec& spec, const BodySpec& body) {
  const ShapeSpec& shape = body.shape;
  GeometryOptions options;
  options.placement = {shape.scale, {0.0, 0.0, 0.0}, shape.translate};
  options.mesh_size = shape.mesh_size;
  options.spacing = body.spacing;
  const PlanarShape planar = load_planar_shape(shape.path, options);
  Count count =
      shape.fill == FillMethod::mesh
          ? Count{static_cast<double>(planar.mesh.cell_count()), body.spacing,
                  "exact: the cells of the 2D mesh"}
          : Count{planar.area / (body.spacing * body.spacing) * points_per_cell(shape.fill, 2),
                  body.spacing,
                  "area of the file's shape / area of a lattice point (" + fill_name(shape.fill) +
                      ")"};
  if (!planar.mesh.nodes.empty()) {
    Vec<2> min = planar.mesh.nodes.front(), max = min;
    for (const Vec<2>& x : planar.mesh.nodes) {
      min = min.cwiseMin(x);
      max = max.cwiseMax(x);
    }
    const double fraction = modelled_fraction<2>(spec, min, max);
    if (fraction < 1.0) {
      count.particles *= fraction;
      count.basis += ", the modelled side of the symmetry planes";
    }
  }
  return count;
}

template <int Dim>
Count body_count(const CaseSpec& spec, const BodySpec& body) {
  switch (body.shape.type) {
    case ShapeType::file:
      if constexpr (Dim == 3) return file_count_3d(spec, body);
      if constexpr (Dim == 2) return file_count_2d(spec, body);
      break;
    case ShapeType::particles:
      if constexpr (Dim == 3)
        return {particle_set_count(body.shape.path), body.spacing,
                "exact: the particle set's count"};
      break;
    default:
      return primitive_count<Dim>(spec, body);
  }
  throw std::invalid_argument("body '" + body.name + "': shape type '" +
                              std::string(kShapeTypeNames.name(body.shape.type)) +
                              "' does not fill " + std::to_string(Dim) + "D bodies");
}

/// c_0 of a body: the sound speed of its material at its density and initial energy, as the
/// solver sets it (update_thermodynamic_state: the longitudinal speed of a solid with strength),
/// on one particle of the body's initial state.
double initial_sound_speed(const CaseSpec& spec, const BodySpec& body) {
  const auto found = std::find_if(spec.materials.begin(), spec.materials.end(),
                                  [&](const MaterialSpec& m) { return m.name == body.material; });
  if (found == spec.materials.end())
    throw std::invalid_argument("body '" + body.name + "': unknown material '" + body.material +
                                "'");
  const std::vector<Material> materials{make_material(found->model, found->name)};
  const EquationOfState& eos = *materials.front().eos;
  Particles<1> particle;
  particle.resize(1);
  particle.rho[0] = body.density;
  particle.e[0] = body.pressure ? eos.specific_energy_for_pressure(body.density, *body.pressure)
                                : body.specific_internal_energy.value_or(0.0);
  particle.T[0] = found->ideal_gas() ? 0.0 : found->model.initial_temperature;
  update_thermodynamic_state(materials, particle);
  return particle.c[0];
}

/// The bytes a particle's fields take (those named in `selection` and those every result writes,
/// when `selection` is given: an output step of [output].fields, io/result_writer.hpp).
template <int Dim>
double field_bytes(const std::vector<std::string>* selection = nullptr) {
  Particles<Dim> particles;
  double bytes = 0.0;
  particles.for_each_field([&](const FieldInfo& info, const auto& array) {
    const auto named = [&](const auto& names) {
      return std::find(std::begin(names), std::end(names), info.name) != std::end(names);
    };
    if (selection && !selection->empty() && !named(*selection) && !named(kAlwaysWrittenFields))
      return;
    bytes += sizeof(typename std::decay_t<decltype(array)>::value_type);
  });
  return bytes;
}

template <int Dim>
RunEstimate estimate_dimension(const CaseSpec& spec) {
  RunEstimate estimate;
  estimate.dimension = Dim;
  const double eta = spec.run.smoothing_length_factor;
  const double neighbours = neighbours_per_particle(Dim, eta, spec.run.neighbour_skin);
  double smallest_dt = std::numeric_limits<double>::infinity();
  for (const BodySpec& body : spec.bodies) {
    if (body.discretisation == Discretisation::fe) {
      // The body's mesh as the case builder makes it (fe_body_mesh.hpp), whose element step is
      // about 0.9 l / c (fe/hex_solid.hpp), l about its smallest edge.
      const HexMesh mesh = fe_body_mesh(spec, static_cast<std::size_t>(&body - spec.bodies.data()));
      BodyEstimate b;
      b.name = body.name;
      // A mesh file's body takes no spacing: its smallest edge then.
      b.spacing = body.spacing > 0.0 ? body.spacing : smallest_edge(mesh);
      b.basis = "exact: the body meshed";
      b.elements = static_cast<double>(mesh.element_count());
      b.nodes = static_cast<double>(mesh.node_count());
      b.sound_speed = initial_sound_speed(spec, body);
      b.first_time_step = b.sound_speed > 0.0 ? 0.9 * smallest_edge(mesh) / b.sound_speed
                                              : std::numeric_limits<double>::infinity();
      smallest_dt = std::min(smallest_dt, b.first_time_step);
      estimate.fe_elements += b.elements;
      estimate.fe_nodes += b.nodes;
      estimate.bodies.push_back(std::move(b));
      continue;
    }
    const Count count = body_count<Dim>(spec, body);
    BodyEstimate b;
    b.name = body.name;
    b.particles = std::round(count.particles);
    b.spacing = count.spacing;
    b.basis = count.basis;
    b.neighbours = neighbours;
    b.sound_speed = initial_sound_speed(spec, body);
    // h = eta (volume of a particle)^(1/Dim); the lattice point's volume is about spacing^Dim.
    const double h = eta * count.spacing;
    b.first_time_step = b.sound_speed > 0.0 ? spec.run.cfl * h / b.sound_speed
                                            : std::numeric_limits<double>::infinity();
    if (count.spacing > 0.0) smallest_dt = std::min(smallest_dt, b.first_time_step);
    estimate.particles += b.particles;
    estimate.bodies.push_back(std::move(b));
  }
  estimate.neighbours = neighbours;
  estimate.field_bytes = field_bytes<Dim>();
  estimate.other_bytes = other_bytes_per_particle(Dim, spec.run.formulation, neighbours);
  std::vector<Material> materials;
  for (const MaterialSpec& m : spec.materials)
    materials.push_back(make_material(m.model, m.name));
  estimate.bonds = keeps_bonds(materials);
  if (estimate.bonds) estimate.other_bytes += kBondBytesPerNeighbour * neighbours;
  estimate.memory_bytes = estimate.particles * estimate.bytes_per_particle() +
                          estimate.fe_elements * (particle_field_bytes(3) + kFeElementBytes) +
                          estimate.fe_nodes * kFeNodeBytes;
  if (spec.run.max_time_step > 0.0) smallest_dt = std::min(smallest_dt, spec.run.max_time_step);
  estimate.first_time_step = smallest_dt;
  estimate.steps = std::isfinite(smallest_dt) ? std::ceil(spec.run.end_time / smallest_dt) : 0.0;
  if (spec.run.max_steps > 0)
    estimate.steps = std::min(estimate.steps, static_cast<double>(spec.run.max_steps));
  estimate.output_steps =
      spec.output.interval > 0.0 ? std::floor(spec.run.end_time / spec.output.interval) + 1.0 : 2.0;
  estimate.output_bytes =
      estimate.output_steps *
      (estimate.particles * field_bytes<Dim>(&spec.output.fields) +
       estimate.fe_nodes * kFeNodeOutputBytes + estimate.fe_elements * kFeElementOutputBytes);
  return estimate;
}

}  // namespace

double neighbours_per_particle(int dimension, double smoothing_length_factor, double skin) {
  const double reach = Kernel<3>::support() * smoothing_length_factor * (1.0 + skin);
  const double ball = dimension == 1   ? 2.0 * reach
                      : dimension == 2 ? std::numbers::pi * reach * reach
                                       : 4.0 / 3.0 * std::numbers::pi * reach * reach * reach;
  return std::max(0.0, ball - 1.0);
}

double particle_field_bytes(int dimension) {
  return dimension == 1 ? field_bytes<1>() : dimension == 2 ? field_bytes<2>() : field_bytes<3>();
}

double other_bytes_per_particle(int dimension, FormulationKind formulation, double neighbours) {
  const OtherBytes& bytes =
      kOtherBytes[std::clamp(dimension, 1, 3) - 1][static_cast<int>(formulation)];
  return bytes.per_particle + bytes.per_neighbour * neighbours;
}

RunEstimate estimate_run(const CaseSpec& spec) {
  switch (spec.run.dimension) {
    case 1:
      return estimate_dimension<1>(spec);
    case 2:
      return estimate_dimension<2>(spec);
    case 3:
      return estimate_dimension<3>(spec);
  }
  throw std::invalid_argument("estimate_run: dimension " + std::to_string(spec.run.dimension));
}

}  // namespace shard
