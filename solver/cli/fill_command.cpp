#include "fill_command.hpp"

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "shard/preprocessor/available_memory.hpp"
#include "shard/preprocessor/clipped_volume.hpp"
#include "shard/preprocessor/fill_estimate.hpp"
#include "shard/preprocessor/geometry.hpp"
#include "shard/preprocessor/particle_set_file.hpp"
#include "shard/preprocessor/relaxed_fill.hpp"
#include "shard/preprocessor/shape_fill.hpp"

namespace shard::cli {

namespace {

/// One --symmetry-plane value, "PX,PY,PZ,NX,NY,NZ": the point and the normal (normalised), the
/// modelled side along it. Throws std::invalid_argument naming the option for anything else.
MirrorPlane parse_symmetry_plane(const std::string& text) {
  const std::string option = "--symmetry-plane '" + text + "': ";
  std::vector<double> numbers;
  for (std::size_t start = 0;;) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma - start);
    char* end = nullptr;
    const double value = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(value))
      throw std::invalid_argument(option + "'" + item + "' is not a finite number");
    numbers.push_back(value);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (numbers.size() != 6)
    throw std::invalid_argument(
        option + "expected 6 numbers, the point and the normal PX,PY,PZ,NX,NY,NZ, got " +
        std::to_string(numbers.size()) +
        " (shard fill fills 3D shapes; a 2D body's symmetry lines are a case's [[boundaries]])");
  const Vec<3> point(numbers[0], numbers[1], numbers[2]);
  const Vec<3> normal(numbers[3], numbers[4], numbers[5]);
  if (!(normal.norm() > 0.0)) throw std::invalid_argument(option + "the normal is zero");
  return {point, normal.normalized()};
}

/// The --symmetry-plane values as the relaxed fill's mirrors. Throws std::invalid_argument naming
/// the option for a bad value, a fill method other than relaxed, more than three planes or planes
/// that are not perpendicular.
std::vector<MirrorPlane> symmetry_planes(const FillOptions& options, FillMethod method) {
  std::vector<MirrorPlane> planes;
  for (const std::string& text : options.symmetry_planes)
    planes.push_back(parse_symmetry_plane(text));
  if (planes.empty()) return planes;
  if (method != FillMethod::relaxed)
    throw std::invalid_argument(
        "--symmetry-plane is for --method relaxed (the planes are the relaxation's mirrors); a " +
        options.method + " fill is cut at a case's symmetry planes when the case is built");
  if (planes.size() > 3)
    throw std::invalid_argument("--symmetry-plane: at most three planes, got " +
                                std::to_string(planes.size()));
  for (std::size_t a = 0; a < planes.size(); ++a)
    for (std::size_t b = 0; b < a; ++b)
      if (std::abs(planes[a].normal.dot(planes[b].normal)) > 1e-9)
        throw std::invalid_argument("--symmetry-plane: the planes '" + options.symmetry_planes[b] +
                                    "' and '" + options.symmetry_planes[a] +
                                    "' are not perpendicular");
  return planes;
}

/// "(x y z)", as the summary prints a vector.
std::string vector_text(const Vec<3>& v) {
  std::ostringstream text;
  text << std::setprecision(6) << "(" << v[0] << " " << v[1] << " " << v[2] << ")";
  return text.str();
}

}  // namespace

CLI::App* add_fill_command(CLI::App& app, FillOptions& options) {
  auto* command = app.add_subcommand(
      "fill",
      "Fill a geometry file (STEP, IGES, BREP, .geo, .msh, STL, OBJ, OFF, PLY) with "
      "particles and write them as a particle set (HDF5)");
  command->add_option("geometry", options.geometry, "geometry file")->required();
  command
      ->add_option("-s,--spacing", options.spacing,
                   "lattice spacing in m (mesh fill: the "
                   "element size for CAD and .geo files)")
      ->required()
      ->check(CLI::PositiveNumber);
  command
      ->add_option("-m,--method", options.method,
                   "lattice (cubic), hcp, mesh, or relaxed (the cubic lattice relaxed to fit the "
                   "surface)")
      ->check(CLI::IsMember({"lattice", "hcp", "mesh", "relaxed"}));
  command->add_option("--scale", options.scale, "metres per file unit (0.001 for mm)")
      ->check(CLI::PositiveNumber);
  command
      ->add_option("--mesh-size", options.mesh_size,
                   "largest Gmsh element in m for CAD and .geo files (default: the spacing)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("-o,--output", options.output, "particle set file to write (.h5)")
      ->required();
  command->add_flag("--overwrite", options.overwrite, "replace an existing output file");
  command->add_flag("--repair", options.repair,
                    "STL/OBJ/OFF/PLY: reorient faces, separate non-manifold sheets, remove "
                    "faces of no area and autorefine self-intersections, and say what changed");
  command
      ->add_option(
          "--symmetry-plane", options.symmetry_planes,
          "a symmetry plane through the point P with the modelled side along the normal N, "
          "in m after --scale (repeatable: perpendicular planes, at most three; "
          "--method relaxed): only that side is filled and relaxed, with the planes as "
          "mirrors, and its volumes add up to that side's volume")
      ->type_name("PX,PY,PZ,NX,NY,NZ")
      ->allow_extra_args(false);
  command->add_flag("--no-memory-check", options.no_memory_check,
                    "fill even when the estimated memory exceeds the available memory");
  return command;
}

int fill_geometry(const FillOptions& options, std::ostream& out) {
  using Clock = std::chrono::steady_clock;
  const FillMethod method = kFillMethodNames.parse(options.method, "fill method");
  RelaxationOptions relaxation;
  relaxation.mirrors = symmetry_planes(options, method);
  GeometryOptions geometry_options;
  geometry_options.placement.scale = options.scale;
  geometry_options.mesh_size = options.mesh_size;
  geometry_options.spacing = options.spacing;
  geometry_options.volume_mesh = method == FillMethod::mesh;
  geometry_options.repair = options.repair;

  const auto start = Clock::now();
  const Geometry geometry = load_geometry(options.geometry, geometry_options);
  const auto loaded = Clock::now();
  if (!options.no_memory_check) {  // before the lattice is laid (fill_estimate.hpp)
    const FillEstimate estimate = estimate_fill(geometry, method, options.spacing);
    check_memory({"the fill of " + options.geometry.filename().string(), estimate.particles,
                  estimate.bytes, estimate.bytes / std::max(estimate.particles, 1.0)},
                 available_memory_bytes());
  }
  if (!relaxation.mirrors.empty() && !(clipped_volume(geometry.surface, relaxation.mirrors) > 0.0))
    throw std::invalid_argument("--symmetry-plane: the planes leave no part of " +
                                options.geometry.filename().string() +
                                " on their modelled side (check the points, the normals' "
                                "directions and --scale)");
  // With planes, the relaxed fill the case builder makes of a file on a case's symmetry planes.
  const ShapeFill fill = relaxation.mirrors.empty()
                             ? fill_shape(geometry, method, options.spacing)
                             : fill_relaxed(geometry, options.spacing, relaxation);
  const auto filled = Clock::now();
  write_particle_set(
      options.output, fill,
      {options.geometry.string(), options.method, options.scale, to_string(geometry.volume_source)},
      options.overwrite);

  double filled_volume = 0.0;
  for (const double v : fill.volume)
    filled_volume += v;
  const auto seconds = [](Clock::duration d) { return std::chrono::duration<double>(d).count(); };
  const auto relative = [&](double v) { return (v - fill.shape_volume) / fill.shape_volume; };
  out << "Filled " << options.geometry.string() << " (" << to_string(method) << ")\n";
  out << std::setprecision(6);
  if (options.repair && geometry.repair.faces_after == 0)
    out << "  repaired            nothing (--repair is for STL, OBJ, OFF and PLY files)\n";
  else if (options.repair)
    out << "  repaired            " << geometry.repair.summary() << " ("
        << geometry.repair.faces_after << " triangles)\n";
  out << "  particles           " << fill.x.size() << "\n";
  for (const MirrorPlane& plane : relaxation.mirrors)
    out << "  symmetry plane      point " << vector_text(plane.point) << " m, normal "
        << vector_text(plane.normal) << ": its modelled side only, the plane a mirror\n";
  out << "  shape volume        " << fill.shape_volume << " m^3 ("
      << to_string(geometry.volume_source)
      << (relaxation.mirrors.empty() ? "" : ", the modelled side of the symmetry planes") << ")\n";
  out << "  filled volume       " << filled_volume << " m^3, error " << std::setprecision(3)
      << relative(filled_volume) << " (relative)\n";
  out << std::setprecision(6);
  if (method == FillMethod::mesh) {
    out << "  cells               " << geometry.mesh->cell_count() << "\n";
  } else if (fill.relaxation) {
    const RelaxationReport& r = *fill.relaxation;
    out << "  kernel volume       " << fill.raw_volume << " m^3 (sum of 1 / sum_j W_ij), error "
        << std::setprecision(3) << r.volume_error << " before the correction\n";
    out << "  relaxation          " << r.iterations << " iterations, residual " << r.residual_before
        << " -> " << r.residual_after << ", " << r.seconds << " s\n";
    out << "  surface error       RMS " << r.surface_before.rms << " -> " << r.surface_after.rms
        << ", max " << r.surface_before.max << " -> " << r.surface_after.max
        << " spacings (outer layer from half a spacing in: lattice -> relaxed)\n";
  } else {
    out << "  lattice volume      " << fill.raw_volume << " m^3 (particles x volume per lattice "
        << "point), error " << std::setprecision(3) << relative(fill.raw_volume)
        << " before the correction\n";
  }
  out << std::setprecision(3);
  out << "  time                " << seconds(filled - start) << " s (geometry "
      << seconds(loaded - start) << " s, fill " << seconds(filled - loaded) << " s)\n";
  out << "  written             " << options.output.string() << "\n";
  return 0;
}

}  // namespace shard::cli
