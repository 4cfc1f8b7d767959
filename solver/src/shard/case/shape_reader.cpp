#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "shard/case/particle_set_header.hpp"
#include "shard/case/section_readers.hpp"

namespace shard::case_reading {
namespace {

constexpr std::string_view shape_keys[] = {
    "type",         "min",          "max",    "path",        "scale",     "fill",   "translate",
    "rotate_deg",   "mesh_size",    "centre", "base_centre", "axis",      "normal", "radius",
    "inner_radius", "outer_radius", "length", "lengths",     "thickness", "size",   "repair"};
// The keys each shape type takes besides "type".
constexpr std::string_view box_shape_keys[] = {"min", "max", "fill"};
constexpr std::string_view file_shape_keys[] = {"path",       "scale",     "fill",  "translate",
                                                "rotate_deg", "mesh_size", "repair"};
constexpr std::string_view particles_shape_keys[] = {"path", "translate", "rotate_deg"};
constexpr std::string_view cylinder_shape_keys[] = {"centre", "base_centre",  "axis", "radius",
                                                    "length", "inner_radius", "fill"};
constexpr std::string_view sphere_shape_keys[] = {"centre", "radius", "inner_radius", "fill"};
constexpr std::string_view disc_shape_keys[] = {"centre", "radius", "fill"};
constexpr std::string_view annulus_shape_keys[] = {"centre", "inner_radius", "outer_radius",
                                                   "fill"};
constexpr std::string_view plate_shape_keys[] = {"centre", "normal", "lengths", "thickness",
                                                 "fill"};
constexpr std::string_view plate_2d_shape_keys[] = {"centre", "size", "fill"};
// The fill methods each kind of shape takes.
using Fills = std::span<const FillMethod>;
constexpr FillMethod file_fills[] = {FillMethod::lattice, FillMethod::hcp, FillMethod::mesh,
                                     FillMethod::relaxed};
// 2D files (planar shapes) take the relaxed fill too, relaxed in their mesh's outline.
constexpr FillMethod planar_file_fills[] = {FillMethod::lattice, FillMethod::hcp, FillMethod::mesh,
                                            FillMethod::relaxed};
constexpr FillMethod lattice_fills[] = {FillMethod::lattice, FillMethod::hcp};
// Round shapes (cylinder, sphere, disc, annulus) take the relaxed fill in 2D and 3D.
constexpr FillMethod round_fills[] = {FillMethod::lattice, FillMethod::hcp, FillMethod::polar,
                                      FillMethod::relaxed};
constexpr FillMethod segment_fills[] = {FillMethod::lattice};

/// Refuses any key that shapes of this type do not take (keys: those besides "type"); kind names
/// them in the message ("type = 'plate' shapes", "2D type = 'plate' shapes").
void refuse_keys_of_other_types(const TableReader& reader, Names keys, std::string_view kind) {
  for (const std::string_view key : shape_keys) {
    if (key == "type" || std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
    if (const toml::node* node = reader.find(key)) {
      reader.fail_at(
          *node, key,
          "not a key of " + std::string(kind) + " shapes (they take " + list_of(keys) + ")");
    }
  }
}

/// "type = 'box'", as shape types appear in messages.
std::string type_is(ShapeType type) {
  return "type = " + in_quotes(kShapeTypeNames.name(type));
}

/// Refuses a shape type in a run of a dimension it does not fill, located at its type; fills
/// says which it does ("3D bodies only"), hint what to use instead (may be empty).
void refuse_dimension(const TableReader& reader, ShapeType type, int dimension,
                      std::string_view fills, std::string_view hint) {
  reader.fail_at(*reader.find("type"), "type",
                 type_is(type) + " fills " + std::string(fills) +
                     " (run.dimension = " + std::to_string(dimension) + ")" +
                     (hint.empty() ? std::string() : "; " + std::string(hint)));
}

/// The fill method, one of allowed (kind names the shapes in the message).
void read_fill(const TableReader& reader, FillMethod& fill, Fills allowed, std::string_view kind) {
  if (!reader.read("fill", fill, kFillMethodNames, "fill method")) return;
  if (std::find(allowed.begin(), allowed.end(), fill) == allowed.end()) {
    reader.fail_at(*reader.find("fill"), "fill",
                   "fill = " + in_quotes(kFillMethodNames.name(fill)) + " is not for " +
                       std::string(kind) + " shapes (they take " +
                       list_of(allowed, kFillMethodNames) + ")");
  }
}

/// The spacing a particle set was filled at, from its file (shape.path, read already); refused at
/// path when the file is not a particle set this build reads.
void read_particle_set_spacing(const TableReader& reader, ShapeSpec& shape) {
  try {
    shape.particle_set_spacing = read_particle_set_header(shape.path).spacing;
  } catch (const std::runtime_error& error) {
    reader.fail_at(*reader.find("path"), "path", error.what());
  }
}

/// repair = true: the mesh checks' repair (docs/preprocessor.md, "Mesh checks"), for the STL,
/// OBJ, OFF and PLY files of 3D bodies only (the files CGAL reads); refused at the key elsewhere.
void read_repair(const TableReader& reader, bool planar, ShapeSpec& shape) {
  if (!reader.read("repair", shape.repair) || !shape.repair) return;
  std::string extension = shape.path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const bool mesh =
      extension == ".stl" || extension == ".obj" || extension == ".off" || extension == ".ply";
  if (planar || !mesh)
    reader.fail_at(*reader.find("repair"), "repair",
                   "repairs the STL, OBJ, OFF and PLY files of 3D bodies only, not '" +
                       shape.path.filename().string() + "'" + (planar ? " of a 2D body" : ""));
}

/// A geometry file (type = "file": 3D, or a planar shape for plane strain) or a particle set file
/// (type = "particles": 3D only).
void read_file_shape(const TableReader& reader, int dimension, ShapeSpec& shape) {
  const bool file = shape.type == ShapeType::file;
  const bool planar = dimension == 2 && file;
  if (dimension != 3 && !planar) {
    refuse_dimension(reader, shape.type, dimension,
                     file ? "2D and 3D bodies only" : "3D bodies only", "");
  }
  shape.path = read_existing_file(reader, "path");
  const toml::node& path = *reader.find("path");
  shape.path_where = {reader.file(), static_cast<int>(path.source().begin.line),
                      static_cast<int>(path.source().begin.column)};
  reader.read("translate", shape.translate, dimension);
  if (planar) {
    if (const toml::node* node = reader.find("rotate_deg"))
      reader.fail_at(*node, "rotate_deg", "2D bodies from files are not rotated (3D only)");
  } else {
    reader.read("rotate_deg", shape.rotate_deg, dimension);
  }
  if (!file) {
    read_particle_set_spacing(reader, shape);
    return;
  }
  reader.read("scale", shape.scale, positive);
  read_fill(reader, shape.fill, planar ? Fills(planar_file_fills) : Fills(file_fills),
            type_is(shape.type));
  reader.read("mesh_size", shape.mesh_size, non_negative);
  read_repair(reader, planar, shape);
}

/// An axis-aligned box from min to max.
void read_box_shape(const TableReader& reader, int dimension, ShapeSpec& shape) {
  reader.read_required("min", shape.min, dimension);
  reader.read_required("max", shape.max, dimension);
  for (int d = 0; d < dimension; ++d) {
    if (shape.max[d] <= shape.min[d]) {
      const std::string index = indexed("", static_cast<std::size_t>(d));
      reader.fail_at(*reader.find("max"), "max",
                     "must exceed min in every dimension (max" + index + " = " +
                         format_number(shape.max[d]) + " <= min" + index + " = " +
                         format_number(shape.min[d]) + ")");
    }
  }
  if (dimension == 1) {
    read_fill(reader, shape.fill, segment_fills, "1D " + type_is(ShapeType::box));
  } else {
    read_fill(reader, shape.fill, lattice_fills, type_is(ShapeType::box));
  }
}

/// The unit vector of a coordinate axis named "x", "y" or "z", or (when vectors are allowed) of
/// a direction given as 3 numbers; absent: the z axis.
std::array<double, 3> read_axis(const TableReader& reader, std::string_view key,
                                bool vectors_allowed) {
  std::array<double, 3> axis{0.0, 0.0, 1.0};
  const toml::node* node = reader.find(key);
  if (!node) return axis;
  if (node->is_string()) {
    Axis name = Axis::z;
    reader.read(key, name, kAxisNames, "axis");
    axis = {0.0, 0.0, 0.0};
    axis[static_cast<std::size_t>(name)] = 1.0;
    return axis;
  }
  if (!vectors_allowed || !node->is_array()) {
    reader.fail_at(*node, key,
                   "expected 'x', 'y' or 'z'" +
                       std::string(vectors_allowed ? " or an array of 3 numbers" : "") + ", got " +
                       type_name(*node));
  }
  reader.read(key, axis, 3);
  const double norm = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  if (!(norm > 0.0)) reader.fail_at(*node, key, "must not be the zero vector");
  for (double& a : axis)
    a /= norm;
  return axis;
}

/// An inner radius (required or not) that must be >= 0 and less than the outer radius, read
/// before it under outer_key.
void read_inner_radius(const TableReader& reader, double& inner, double outer,
                       std::string_view outer_key, bool required) {
  if (required) {
    reader.read_required("inner_radius", inner, positive);
  } else if (!reader.read("inner_radius", inner, non_negative)) {
    return;
  }
  if (inner >= outer) {
    reader.fail_at(*reader.find("inner_radius"), "inner_radius",
                   "must be < " + std::string(outer_key) + " (got " + format_number(inner) +
                       " >= " + format_number(outer) + ")");
  }
}

/// count lengths that must each be > 0, as an array of exactly count numbers (what says what they
/// are, for the message when there are not count of them).
void read_lengths(const TableReader& reader, std::string_view key, int count, std::string_view what,
                  std::array<double, 3>& out) {
  const toml::node* node = reader.find(key);
  if (!node) reader.fail_missing(key);
  const auto* array = node->as_array();
  if (array && array->size() != static_cast<std::size_t>(count)) {
    reader.fail_at(*node, key,
                   "expected " + std::to_string(count) + " numbers (" + std::string(what) +
                       "), got " + std::to_string(array->size()));
  }
  reader.read(key, out, count);
  for (int d = 0; d < count; ++d) {
    if (!(out[d] > 0.0)) {
      reader.fail_at(*array->get(d), indexed(key, static_cast<std::size_t>(d)),
                     "must be > 0 (got " + format_number(out[d]) + ")");
    }
  }
}

/// A cylinder (3D): centre or base_centre, axis, radius, length, inner_radius (a tube).
void read_cylinder_shape(const TableReader& reader, ShapeSpec& shape) {
  const bool centre = reader.read("centre", shape.centre, 3);
  std::array<double, 3> base{0.0, 0.0, 0.0};
  if (reader.read("base_centre", base, 3)) {
    if (centre) {
      reader.fail_at(*reader.find("base_centre"), "base_centre",
                     "give either centre or base_centre, not both");
    }
    shape.centre = base;
    shape.centre_at_base = true;
  } else if (!centre) {
    reader.fail_missing("centre", "missing required value: give centre or base_centre");
  }
  shape.axis = read_axis(reader, "axis", true);
  reader.read_required("radius", shape.radius, positive);
  reader.read_required("length", shape.length, positive);
  read_inner_radius(reader, shape.inner_radius, shape.radius, "radius", false);
  read_fill(reader, shape.fill, round_fills, type_is(ShapeType::cylinder));
}

/// A plate: in 3D centre, normal, lengths and thickness; in 2D a rectangle by centre and size.
void read_plate_shape(const TableReader& reader, int dimension, ShapeSpec& shape) {
  reader.read_required("centre", shape.centre, dimension);
  if (dimension == 3) {
    shape.axis = read_axis(reader, "normal", false);
    read_lengths(reader, "lengths", 2, "the lengths along the two in-plane axes", shape.size);
    reader.read_required("thickness", shape.size[2], positive);
  } else {
    read_lengths(reader, "size", 2, "the sizes in x and y", shape.size);
  }
  read_fill(reader, shape.fill, lattice_fills, type_is(ShapeType::plate));
}

/// A plate: 2D or 3D, refused in 1D, with the keys of its dimension.
void read_plate(const TableReader& reader, int dimension, ShapeSpec& shape) {
  if (dimension == 1) {
    refuse_dimension(reader, shape.type, dimension, "2D and 3D bodies only",
                     "in 1D use type = 'box'");
  }
  refuse_keys_of_other_types(reader,
                             dimension == 3 ? Names(plate_shape_keys) : Names(plate_2d_shape_keys),
                             (dimension == 3 ? "3D " : "2D ") + type_is(shape.type));
  read_plate_shape(reader, dimension, shape);
}

/// A sphere (3D): centre, radius, inner_radius (a shell).
void read_sphere_shape(const TableReader& reader, int dimension, ShapeSpec& shape) {
  refuse_keys_of_other_types(reader, sphere_shape_keys, type_is(shape.type));
  reader.read_required("centre", shape.centre, dimension);
  reader.read_required("radius", shape.radius, positive);
  read_inner_radius(reader, shape.inner_radius, shape.radius, "radius", false);
  read_fill(reader, shape.fill, round_fills, type_is(shape.type));
}

/// A disc (2D): centre and radius; a ring is an annulus.
void read_disc_shape(const TableReader& reader, int dimension, ShapeSpec& shape) {
  if (const toml::node* node = reader.find("inner_radius")) {
    reader.fail_at(*node, "inner_radius",
                   "not a key of " + type_is(shape.type) + " shapes (they take " +
                       list_of(disc_shape_keys) + "); a ring is type = 'annulus'");
  }
  refuse_keys_of_other_types(reader, disc_shape_keys, type_is(shape.type));
  reader.read_required("centre", shape.centre, dimension);
  reader.read_required("radius", shape.radius, positive);
  read_fill(reader, shape.fill, round_fills, type_is(shape.type));
}

/// An annulus (2D): centre, outer_radius and inner_radius.
void read_annulus_shape(const TableReader& reader, int dimension, ShapeSpec& shape) {
  refuse_keys_of_other_types(reader, annulus_shape_keys, type_is(shape.type));
  reader.read_required("centre", shape.centre, dimension);
  reader.read_required("outer_radius", shape.radius, positive);
  read_inner_radius(reader, shape.inner_radius, shape.radius, "outer_radius", true);
  read_fill(reader, shape.fill, round_fills, type_is(shape.type));
}

/// Refuses a solid of revolution (cylinder, sphere) outside 3D, with what to use instead.
void refuse_solid_outside_3d(const TableReader& reader, int dimension, ShapeType type) {
  if (dimension == 3) return;
  const char* hint_2d = type == ShapeType::cylinder ? "in 2D use type = 'disc' or 'annulus'"
                                                    : "in 2D use type = 'disc'";
  refuse_dimension(reader, type, dimension, "3D bodies only", dimension == 2 ? hint_2d : "");
}

/// Refuses a planar round shape (disc, annulus) outside 2D, with what to use instead.
void refuse_planar_outside_2d(const TableReader& reader, int dimension, ShapeType type) {
  if (dimension == 2) return;
  refuse_dimension(reader, type, dimension, "2D bodies only",
                   dimension == 3 ? (type == ShapeType::disc ? "in 3D use type = 'cylinder'"
                                                             : "in 3D use type = 'cylinder' with "
                                                               "inner_radius (a tube)")
                                  : "");
}

}  // namespace

std::filesystem::path read_existing_file(const TableReader& reader, std::string_view key) {
  std::string path;
  reader.read_required(key, path);
  std::filesystem::path resolved(path);
  if (resolved.is_relative()) resolved = reader.file().parent_path() / resolved;
  std::error_code error;
  if (!std::filesystem::is_regular_file(resolved, error)) {
    reader.fail_at(*reader.find(key), key,
                   "no such file " + in_quotes(path) +
                       (resolved.string() == path ? std::string()
                                                  : " (looked for " + resolved.string() + ")"));
  }
  return resolved;
}

ShapeSpec read_shape(const toml::table& table, const std::string& path,
                     const std::filesystem::path& file, int dimension) {
  const TableReader reader(table, path, shape_keys, file);
  ShapeSpec shape;
  reader.read("type", shape.type, kShapeTypeNames, "shape type");
  switch (shape.type) {
    case ShapeType::file:
      refuse_keys_of_other_types(reader, file_shape_keys, type_is(shape.type));
      read_file_shape(reader, dimension, shape);
      break;
    case ShapeType::particles:
      refuse_keys_of_other_types(reader, particles_shape_keys, type_is(shape.type));
      read_file_shape(reader, dimension, shape);
      break;
    case ShapeType::box:
      refuse_keys_of_other_types(reader, box_shape_keys, type_is(shape.type));
      read_box_shape(reader, dimension, shape);
      break;
    case ShapeType::plate:
      read_plate(reader, dimension, shape);
      break;
    case ShapeType::cylinder:
      refuse_solid_outside_3d(reader, dimension, shape.type);
      refuse_keys_of_other_types(reader, cylinder_shape_keys, type_is(shape.type));
      read_cylinder_shape(reader, shape);
      break;
    case ShapeType::sphere:
      refuse_solid_outside_3d(reader, dimension, shape.type);
      read_sphere_shape(reader, dimension, shape);
      break;
    case ShapeType::disc:
      refuse_planar_outside_2d(reader, dimension, shape.type);
      read_disc_shape(reader, dimension, shape);
      break;
    case ShapeType::annulus:
      refuse_planar_outside_2d(reader, dimension, shape.type);
      read_annulus_shape(reader, dimension, shape);
      break;
  }
  return shape;
}

}  // namespace shard::case_reading
