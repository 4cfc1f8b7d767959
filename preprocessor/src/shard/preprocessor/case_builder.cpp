#include "shard/preprocessor/case_builder.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <string>

#include "shard/materials/material_library.hpp"
#include "shard/preprocessor/body_overlap.hpp"
#include "shard/preprocessor/boundary_builder.hpp"
#include "shard/preprocessor/case_vector.hpp"
#include "shard/preprocessor/contact_builder.hpp"
#include "shard/preprocessor/fe_body_mesh.hpp"
#include "shard/preprocessor/geometry.hpp"
#include "shard/preprocessor/particle_set_file.hpp"
#include "shard/preprocessor/primitive_body.hpp"
#include "shard/preprocessor/relaxed_fill.hpp"
#include "shard/preprocessor/shape_fill.hpp"
#include "shard/preprocessor/staggered_fill.hpp"
#include "shard/preprocessor/velocity_profile.hpp"

namespace shard {

namespace {

/// The solver's material of a case's [[materials]] entry: its models (an ideal gas's among them),
/// its failure and its damage (make_material sets them all).
Material make_case_material(const MaterialSpec& m) {
  return make_material(m.model, m.name);
}

/// The initial temperature of a body of this material, K (that of its preset or definition).
double initial_temperature(const MaterialSpec& m) {
  return m.ideal_gas() ? 0.0 : m.model.initial_temperature;
}

/// Particle centres and volumes of a body's shape.
template <int Dim>
struct BodyFill {
  std::vector<Vec<Dim>> x;
  std::vector<double> volume;                  ///< m^Dim
  std::optional<RelaxationReport> relaxation;  ///< a relaxed fill's figures
};

/// The staggered sets of a body (staggered_fill.hpp): velocity particles, then stress particles,
/// whose flags go to `stress`. A box on its own lattice (nodes on its faces), other primitive
/// shapes as the lattice cells inside them.
template <int Dim>
BodyFill<Dim> staggered_body_fill(const BodySpec& body, std::vector<std::int32_t>& stress) {
  if (!is_primitive_shape(body.shape.type))
    throw std::invalid_argument("body '" + body.name +
                                "': the stress-point formulation fills primitive shapes only");
  // In 2D and 3D the stress particles sit at each cell's Gauss points: one at the centre leaves
  // the checkerboard of the velocity particles free (tests/verification/test_stress_point_bar).
  const int points = Dim == 1 ? 1 : 2;
  const StaggeredFill<Dim> staggered =
      body.shape.type == ShapeType::box
          ? stagger_box<Dim>(first_components<Dim>(body.shape.min),
                             first_components<Dim>(body.shape.max), body.spacing, points)
          : stagger_primitive_body<Dim>(body, points);
  BodyFill<Dim> fill;
  fill.x = staggered.velocity_x;
  fill.volume = staggered.velocity_volume;
  stress.assign(fill.x.size(), 0);
  for (const Vec<Dim>& x : staggered.stress_x) {
    fill.x.push_back(x);
    fill.volume.push_back(staggered.stress_volume);
    stress.push_back(1);
  }
  return fill;
}

/// The case's symmetry planes as the mirrors of a relaxed fill of a geometry file (in 2D, lines:
/// their normals lie in the plane).
RelaxationOptions relaxation_on_symmetry_planes(const CaseSpec& spec) {
  RelaxationOptions relaxation;
  for (const BoundarySpec& boundary : spec.boundaries)
    if (boundary.type == BoundaryType::symmetry_plane)
      relaxation.mirrors.push_back(
          {first_components<3>(boundary.point), first_components<3>(boundary.normal).normalized()});
  return relaxation;
}

/// A geometry file, placed and filled as its shape says (shape_fill.hpp); 3D only. A relaxed fill
/// in a case with symmetry planes fills and relaxes only the modelled side, with the planes as
/// mirrors (relaxed_fill.hpp).
BodyFill<3> fill_file_shape(const BodySpec& body, const CaseSpec& spec) {
  const ShapeSpec& shape = body.shape;
  GeometryOptions options;
  options.placement = {shape.scale, shape.rotate_deg, shape.translate};
  options.mesh_size = shape.mesh_size;
  options.spacing = body.spacing;
  const FillMethod method = shape.fill;
  options.volume_mesh = method == FillMethod::mesh;
  options.repair = shape.repair;
  const Geometry geometry = load_geometry(shape.path, options);
  const RelaxationOptions relaxation = relaxation_on_symmetry_planes(spec);
  ShapeFill fill = method == FillMethod::relaxed && !relaxation.mirrors.empty()
                       ? fill_relaxed(geometry, body.spacing, relaxation)
                       : fill_shape(geometry, method, body.spacing);
  return {std::move(fill.x), std::move(fill.volume), fill.relaxation};
}

/// A particle set written by `shard fill` (particle_set_file.hpp), turned and moved; 3D only.
BodyFill<3> fill_particles_shape(const BodySpec& body) {
  ShapeFill set = read_particle_set(body.shape.path);
  const Placement placement{1.0, body.shape.rotate_deg, body.shape.translate};
  for (Vec<3>& x : set.x)
    x = placement.apply(x);
  return {std::move(set.x), std::move(set.volume), std::nullopt};
}

/// A planar shape (plane strain): on a square or hexagonal lattice, one particle per cell of its
/// 2D mesh with the cell's area, or relaxed in its outline (on the case's symmetry planes, only
/// the modelled side, with the planes as mirror lines: relaxed_fill.hpp).
BodyFill<2> fill_area_file_shape(const BodySpec& body, const CaseSpec& spec) {
  const ShapeSpec& shape = body.shape;
  GeometryOptions options;
  options.placement = {shape.scale, {0.0, 0.0, 0.0}, shape.translate};
  options.mesh_size = shape.mesh_size;
  options.spacing = body.spacing;
  const PlanarShape planar = load_planar_shape(shape.path, options);
  const FillMethod method = shape.fill;
  AreaFill fill =
      method == FillMethod::relaxed
          ? fill_relaxed(planar, body.spacing, relaxation_on_symmetry_planes(spec))
      : method == FillMethod::mesh
          ? fill_area_mesh(planar.mesh)
          : fill_area_lattice(planar,
                              method == FillMethod::hcp ? LatticeType::hcp : LatticeType::cubic,
                              body.spacing);
  return {std::move(fill.x), std::move(fill.area), fill.relaxation};
}

/// The directions in which a primitive body's cubic lattice must have an even number of points
/// (lattice_symmetry_planes, primitive_body.hpp), with a note in the report for each whose count
/// round(L / spacing) is odd and so was changed: the lattice is shifted by half a pitch there.
template <int Dim>
std::array<bool, 3> lattice_counts_for_symmetry(const BodySpec& body, const CaseSpec& spec,
                                                BuildReport* report) {
  const std::array<const BoundarySpec*, 3> planes = lattice_symmetry_planes<Dim>(body, spec);
  std::array<bool, 3> even{false, false, false};
  static constexpr const char* kAxis[3] = {"x", "y", "z"};
  const PrimitiveExtent<Dim> extent = primitive_body_extent<Dim>(body);
  for (int d = 0; d < Dim; ++d) {
    const BoundarySpec* plane = planes[static_cast<std::size_t>(d)];
    if (!plane) continue;
    even[static_cast<std::size_t>(d)] = true;
    const double length = extent.max[d] - extent.min[d];
    const long count = lattice_point_count(length, body.spacing, false);
    if (report && count % 2 == 1) {
      std::ostringstream note;
      note << "body '" << body.name << "': " << count << " lattice points across " << kAxis[d]
           << " would put a layer on the symmetry plane of "
           << plane->where.file.filename().string() << " line " << plane->where.line << "; "
           << lattice_point_count(length, body.spacing, true)
           << " are used, the lattice shifted by half a spacing";
      report->notes.push_back(note.str());
    }
  }
  return even;
}

template <int Dim>
BodyFill<Dim> fill_body(const BodySpec& body, const CaseSpec& spec, BuildReport* report) {
  switch (body.shape.type) {
    case ShapeType::box:
    case ShapeType::plate:
    case ShapeType::cylinder:
    case ShapeType::sphere:
    case ShapeType::disc:
    case ShapeType::annulus: {
      PrimitiveFill<Dim> fill =
          fill_primitive_body<Dim>(body, lattice_counts_for_symmetry<Dim>(body, spec, report));
      return {std::move(fill.x), std::move(fill.volume), fill.relaxation};
    }
    case ShapeType::file:
      if constexpr (Dim == 2) return fill_area_file_shape(body, spec);
      if constexpr (Dim == 3) return fill_file_shape(body, spec);
      break;
    case ShapeType::particles:
      if constexpr (Dim == 3) return fill_particles_shape(body);
      break;
  }
  throw std::invalid_argument("body '" + body.name + "': shape type '" +
                              std::string(kShapeTypeNames.name(body.shape.type)) +
                              "' does not fill " + std::to_string(Dim) + "D bodies");
}

/// The case's [[detonations]], with body names turned into indices (the reader has checked them).
template <int Dim>
void build_detonations(const CaseSpec& spec, Model<Dim>& model) {
  for (const DetonationSpec& d : spec.detonations) {
    Detonation<Dim> detonation;
    detonation.point = first_components<Dim>(d.point);
    detonation.time = d.time;
    detonation.velocity = d.velocity;
    for (const std::string& name : d.bodies) {
      const auto body = std::find(model.body_names.begin(), model.body_names.end(), name);
      if (body == model.body_names.end())
        throw std::invalid_argument("detonation: unknown body '" + name + "'");
      detonation.bodies.push_back(static_cast<int>(body - model.body_names.begin()));
    }
    model.detonations.push_back(std::move(detonation));
  }
}

/// The model's symmetry planes, from the [[boundaries]] entries of type "symmetry-plane".
template <int Dim>
std::vector<SymmetryPlane<Dim>> symmetry_planes(const CaseSpec& spec) {
  std::vector<SymmetryPlane<Dim>> planes;
  for (const BoundarySpec& boundary : spec.boundaries)
    if (boundary.type == BoundaryType::symmetry_plane)
      planes.push_back({first_components<Dim>(boundary.point),
                        first_components<Dim>(boundary.normal).normalized()});
  return planes;
}

/// Keeps the particles of a fill, with their stress-point flags, for which keep(i) holds (called
/// once per particle, in order); returns how many are left.
template <int Dim, class Keep>
std::size_t keep_particles(BodyFill<Dim>& fill, std::vector<std::int32_t>& stress, Keep keep) {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < fill.x.size(); ++i) {
    if (!keep(i)) continue;
    fill.x[kept] = fill.x[i];
    fill.volume[kept] = fill.volume[i];
    stress[kept] = stress[i];
    ++kept;
  }
  fill.x.resize(kept);
  fill.volume.resize(kept);
  stress.resize(kept);
  return kept;
}

/// Keeps the part of a body's fill on the modelled side of every symmetry plane: a case gives
/// whole bodies and models their half (quarter, eighth); `stress` (the stress-point flags) is
/// kept alongside. Throws std::invalid_argument, naming the boundary entry, when a particle lies
/// within a quarter spacing of a plane (its image would nearly coincide with it: the plane must
/// lie between two layers of particles, for stress-point between two layers of nodes), and when
/// nothing of the body is left.
template <int Dim>
void keep_modelled_side(const BodySpec& body, const CaseSpec& spec, BodyFill<Dim>& fill,
                        std::vector<std::int32_t>& stress) {
  std::vector<std::pair<SymmetryPlane<Dim>, const BoundarySpec*>> planes;
  for (const BoundarySpec& boundary : spec.boundaries)
    if (boundary.type == BoundaryType::symmetry_plane)
      planes.push_back({{first_components<Dim>(boundary.point),
                         first_components<Dim>(boundary.normal).normalized()},
                        &boundary});
  if (planes.empty()) return;
  const std::size_t kept = keep_particles(fill, stress, [&](std::size_t i) {
    bool modelled = true;
    for (const auto& [plane, boundary] : planes) {
      const double d = plane.distance(fill.x[i]);
      if (std::abs(d) < 0.25 * body.spacing) {
        std::ostringstream message;
        message << "body '" << body.name << "': a particle lies " << d
                << " m from the symmetry plane of " << boundary->where.file.filename().string()
                << " line " << boundary->where.line
                << ", within a quarter spacing; shift the body or the plane by half a spacing so "
                   "that the plane lies between two layers of particles (a polar fill has "
                   "particles on the planes through its axis: use a lattice fill)";
        throw std::invalid_argument(message.str());
      }
      modelled = modelled && d > 0.0;
    }
    return modelled;
  });
  if (kept == 0)
    throw std::invalid_argument("body '" + body.name +
                                "' lies wholly behind the symmetry planes: nothing is modelled");
}

/// The model's periodic boundaries, from the [[boundaries]] entries of type "periodic".
template <int Dim>
std::vector<PeriodicBoundary<Dim>> periodic_boundaries(const CaseSpec& spec) {
  std::vector<PeriodicBoundary<Dim>> periodic;
  for (const BoundarySpec& boundary : spec.boundaries)
    if (boundary.type == BoundaryType::periodic)
      periodic.push_back({first_components<Dim>(boundary.point),
                          first_components<Dim>(boundary.normal).normalized(), boundary.period});
  return periodic;
}

/// Fits a body's fill to the cell of every periodic boundary: a case gives the body over the
/// cell, 0 <= (x - point) . n < period. A collocated fill keeps its particles inside the cell.
/// A stress-point fill has velocity particles on the nodes of both faces: each node of the upper
/// face is merged into its image on the lower face, their lumped volumes added (the node then
/// has the volume of the cells on both sides). Throws std::invalid_argument, naming the boundary
/// entry, when the body comes within 2.5 spacings of its own images across the faces but the gap
/// is not one spacing (the lattice does not tile the period), when an upper node has no image,
/// or when nothing of the body is left.
template <int Dim>
void fit_to_periodic_cells(const BodySpec& body, const CaseSpec& spec, BodyFill<Dim>& fill,
                           std::vector<std::int32_t>& stress) {
  const double spacing = body.spacing;
  const bool staggered =
      std::any_of(stress.begin(), stress.end(), [](std::int32_t s) { return s != 0; });
  for (const BoundarySpec& entry : spec.boundaries) {
    if (entry.type != BoundaryType::periodic) continue;
    const PeriodicBoundary<Dim> cell{first_components<Dim>(entry.point),
                                     first_components<Dim>(entry.normal).normalized(),
                                     entry.period};
    const std::string where = "the periodic boundary of " + entry.where.file.filename().string() +
                              " line " + std::to_string(entry.where.line);
    const double L = cell.period;
    std::vector<bool> dropped(fill.x.size(), false);
    // Stress-point: the nodes of the upper face join their images on the lower face.
    const auto key = [&](const Vec<Dim>& x) {
      std::array<long, 3> k{0, 0, 0};
      for (int d = 0; d < Dim; ++d)
        k[d] = std::lround(x[d] / (0.5 * spacing));
      return k;
    };
    std::map<std::array<long, 3>, std::size_t> lower_nodes;
    for (std::size_t i = 0; staggered && i < fill.x.size(); ++i)
      if (stress[i] == 0 && std::abs(cell.coordinate(fill.x[i])) < 0.25 * spacing)
        lower_nodes[key(fill.x[i])] = i;
    for (std::size_t i = 0; staggered && i < fill.x.size(); ++i) {
      if (stress[i] != 0 || std::abs(cell.coordinate(fill.x[i]) - L) >= 0.25 * spacing) continue;
      // The lower node at the image position: in its key's bin or a neighbouring one (a
      // position may round either way).
      const Vec<Dim> image_x = fill.x[i] - cell.translation();
      std::size_t image = fill.x.size();
      const auto centre = key(image_x);
      for (int offset = 0; offset < 27 && image == fill.x.size(); ++offset) {
        auto k = centre;
        for (int d = 0, rest = offset; d < Dim; ++d, rest /= 3)
          k[d] += rest % 3 - 1;
        const auto found = lower_nodes.find(k);
        if (found != lower_nodes.end() && (fill.x[found->second] - image_x).norm() < 1e-6 * spacing)
          image = found->second;
      }
      if (image == fill.x.size()) {
        std::ostringstream message;
        message << "body '" << body.name << "': the velocity particle at " << fill.x[i].transpose()
                << " on the upper face of " << where
                << " has no image on the lower face; the stress-point lattice must span the "
                   "period (a box from the lower face to the upper one)";
        throw std::invalid_argument(message.str());
      }
      fill.volume[image] += fill.volume[i];
      dropped[i] = true;
    }
    // Kept: the particles in [0, L), and those within a quarter spacing below the lower face
    // (a node on it, by round-off; the Simulation wraps it).
    double lowest = L, highest = -L;
    const std::size_t kept = keep_particles(fill, stress, [&](std::size_t i) {
      const double d = cell.coordinate(fill.x[i]);
      if (dropped[i] || !(d >= -0.25 * spacing && d < L)) return false;
      if (stress[i] == 0) {  // the nodes of a stress-point lattice span it, face to face
        lowest = std::min(lowest, d);
        highest = std::max(highest, d);
      }
      return true;
    });
    if (kept == 0)
      throw std::invalid_argument("body '" + body.name + "' lies wholly outside the cell of " +
                                  where + ": nothing is modelled");
    // A body whose images come within a kernel's reach of it across the faces (2.5 spacings)
    // must continue its lattice there: the gap must be the lattice's spacing along n, the one
    // its layers have (the fill rounds the box to whole cells: (highest - lowest) / layers).
    const double gap = std::max(lowest, 0.0) + (L - highest);
    if (gap < 2.5 * spacing) {
      const double layers = std::max(1.0, std::round((highest - lowest) / spacing));
      const double layer_spacing = (highest - lowest) / layers;
      if (!(std::abs(gap - layer_spacing) < 1e-6 * layer_spacing)) {
        std::ostringstream message;
        message << "body '" << body.name << "' does not tile the period of " << where
                << ": across the faces its particles are " << gap
                << " m apart, its lattice's layers " << layer_spacing
                << " m; make the period a whole number of spacings, fill the body on a lattice "
                   "and span the cell from face to face";
        throw std::invalid_argument(message.str());
      }
    }
  }
}

/// The formulation's settings from [run], [artificial_viscosity], [artificial_stress] and the
/// formulations' own tables.
FormulationSettings formulation_settings(const CaseSpec& spec) {
  FormulationSettings settings;
  settings.kernel = spec.run.kernel;
  settings.density = spec.run.density;
  auto& av = settings.viscosity;
  av.type = spec.artificial_viscosity.type;
  av.monaghan = {spec.artificial_viscosity.alpha, spec.artificial_viscosity.beta};
  av.von_neumann_richtmyer = {spec.artificial_viscosity.quadratic,
                              spec.artificial_viscosity.linear};
  if (spec.artificial_stress) {
    auto& stress = settings.artificial_stress;
    stress.enabled = true;
    stress.epsilon = spec.artificial_stress->epsilon;
    stress.exponent = spec.artificial_stress->exponent;
  }
  settings.hourglass_coefficient = spec.total_lagrangian.hourglass_coefficient;
  settings.reference_update_strain = spec.total_lagrangian.reference_update_strain;
  settings.plastic_hourglass = spec.total_lagrangian.plastic_hourglass;
  settings.stress_point_hourglass_viscosity = spec.stress_point.hourglass_viscosity;
  settings.moving_referential_continuity = spec.moving_referential.continuity;
  return settings;
}

/// What [run] sets besides the formulation's settings: the time step, the smoothing length, the
/// neighbour search, the end (and the stop criterion) and gravity.
template <int Dim>
void set_run(const RunSpec& run, Model<Dim>& model) {
  model.formulation = run.formulation;
  model.time_step.cfl = run.cfl;
  model.time_step.force_factor = run.force_factor;
  model.time_step.max_time_step = run.max_time_step;
  model.smoothing_length = {run.smoothing_length_factor, run.variable_smoothing_length};
  model.neighbour_skin_fraction = run.neighbour_skin;
  model.end_time = run.end_time;
  model.max_steps = run.max_steps;
  model.stop_when = run.stop_when;
  model.guards = {run.min_time_step_fraction, run.max_energy_error};
  model.gravity = first_components<Dim>(run.gravity);
}

/// The particles of one body: its shape filled (staggered for stress-point), clipped to the
/// symmetry planes and fitted to the periodic cells, each with the body's initial state.
/// body_index, material and continuum are the indices the particles carry; first_id the id of the
/// first.
template <int Dim>
Particles<Dim> body_particles(const BodySpec& body, const CaseSpec& spec, const Model<Dim>& model,
                              int body_index, int material, int continuum, std::int64_t first_id,
                              BuildReport* report) {
  const bool staggered = spec.run.formulation == FormulationKind::stress_point;
  // Stress-point bodies: velocity particles on the lattice nodes, stress particles in the
  // cells (staggered_body_fill); the reader allows only primitive shapes for them.
  std::vector<std::int32_t> stress;
  BodyFill<Dim> fill =
      staggered ? staggered_body_fill<Dim>(body, stress) : fill_body<Dim>(body, spec, report);
  if (report && fill.relaxation) report->relaxations.push_back({body.name, *fill.relaxation});
  stress.resize(fill.x.size(), 0);
  keep_modelled_side(body, spec, fill, stress);
  fit_to_periodic_cells(body, spec, fill, stress);
  const EquationOfState& eos = *model.materials[material].eos;
  const double e = body.pressure ? eos.specific_energy_for_pressure(body.density, *body.pressure)
                                 : body.specific_internal_energy.value_or(0.0);
  const double temperature = initial_temperature(spec.materials[material]);
  Particles<Dim> added;
  added.resize(fill.x.size());
  for (std::size_t i = 0; i < fill.x.size(); ++i) {
    added.x[i] = fill.x[i];
    added.v[i] = first_components<Dim>(body.velocity);
    if (body.velocity_profile)
      add_velocity_profile<Dim>(*body.velocity_profile, fill.x[i], added.v[i]);
    added.m[i] = body.density * fill.volume[i];
    added.rho[i] = body.density;
    added.stress_point[i] = stress[i];
    // A velocity particle carries no thermodynamic state (formulations/stress_point.hpp).
    added.e[i] = staggered && stress[i] == 0 ? 0.0 : e;
    added.T[i] = temperature;
    added.body[i] = body_index;
    added.material[i] = material;
    added.continuum[i] = continuum;
    added.id[i] = first_id + static_cast<std::int64_t>(i);
  }
  return added;
}

/// An FE body (discretisation = "fe", 3D): its shape meshed with hexahedra (fe_body_mesh.hpp),
/// each node at the body's velocity plus its profile.
FeBody fe_body(const CaseSpec& spec, std::size_t index, int material) {
  const BodySpec& body = spec.bodies[index];
  FeBody fe{body.name, fe_body_mesh(spec, index), material, {}, {}};
  for (std::size_t k = 0; k < fe.mesh.node_count(); ++k) {
    fe.mesh.v[k] = first_components<3>(body.velocity);
    if (body.velocity_profile)
      add_velocity_profile<3>(*body.velocity_profile, fe.mesh.X[k], fe.mesh.v[k]);
  }
  return fe;
}

/// The case's materials, then its bodies' particles, in the order of the case.
template <int Dim>
void build_bodies(const CaseSpec& spec, Model<Dim>& model, BuildReport* report) {
  std::map<std::string, int> material_index;
  for (const auto& m : spec.materials) {
    material_index[m.name] = static_cast<int>(model.materials.size());
    model.materials.push_back(make_case_material(m));
  }
  std::map<std::string, int> continuum_index;
  for (std::size_t index = 0; index < spec.bodies.size(); ++index) {
    const BodySpec& body = spec.bodies[index];
    const auto found = material_index.find(body.material);
    if (found == material_index.end())
      throw std::invalid_argument("body '" + body.name + "': unknown material '" + body.material +
                                  "'");
    if (body.discretisation == Discretisation::fe) {
      if constexpr (Dim != 3)
        throw std::invalid_argument("body '" + body.name + "': FE bodies are 3D");
      else
        model.fe_bodies.push_back(fe_body(spec, index, found->second));
      continue;
    }
    const std::string continuum_name = body.continuum.empty() ? body.name : body.continuum;
    const int continuum =
        continuum_index.try_emplace(continuum_name, static_cast<int>(continuum_index.size()))
            .first->second;
    const int body_index = static_cast<int>(model.body_names.size());
    model.body_names.push_back(body.name);
    const auto first_id = static_cast<std::int64_t>(model.particles.size());
    model.particles.append(
        body_particles(body, spec, model, body_index, found->second, continuum, first_id, report));
  }
}

/// Refuses bodies that overlap (body_overlap.hpp), each particle taken as a cube of its volume.
template <int Dim>
void check_bodies_apart(const Model<Dim>& model) {
  const auto& p = model.particles;
  std::vector<double> size(p.size());
  for (std::size_t i = 0; i < size.size(); ++i)
    size[i] = std::pow(p.m[i] / p.rho[i], 1.0 / Dim);
  check_bodies_do_not_overlap<Dim>(p.x, size, p.body, model.body_names);
}

/// The case's [[initial_cracks]].
template <int Dim>
void build_initial_cracks(const CaseSpec& spec, Model<Dim>& model) {
  for (const InitialCrackSpec& c : spec.initial_cracks) {
    InitialCrack<Dim> crack;
    crack.point = first_components<Dim>(c.point);
    crack.normal = first_components<Dim>(c.normal);
    if (c.extent) crack.extent = *c.extent;
    model.initial_cracks.push_back(crack);
  }
}

}  // namespace

template <int Dim>
Model<Dim> build_model(const CaseSpec& spec, BuildReport* report) {
  if (spec.run.dimension != Dim)
    throw std::invalid_argument("build_model<" + std::to_string(Dim) + ">: the case is " +
                                std::to_string(spec.run.dimension) + "D");
  Model<Dim> model;
  model.title = spec.title;
  set_run(spec.run, model);
  model.formulation_settings = formulation_settings(spec);
  model.symmetry_planes = symmetry_planes<Dim>(spec);
  model.periodic_boundaries = periodic_boundaries<Dim>(spec);
  build_bodies(spec, model, report);
  check_bodies_apart(model);
  build_boundaries<Dim>(spec, model);
  build_contacts<Dim>(spec, model);
  build_detonations<Dim>(spec, model);
  model.burn.width = spec.burn.width;
  model.burn.compression = spec.burn.compression;
  build_initial_cracks(spec, model);
  return model;
}

template Model<1> build_model(const CaseSpec&, BuildReport*);
template Model<2> build_model(const CaseSpec&, BuildReport*);
template Model<3> build_model(const CaseSpec&, BuildReport*);

}  // namespace shard
