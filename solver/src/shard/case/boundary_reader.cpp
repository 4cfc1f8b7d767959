#include <algorithm>
#include <cmath>

#include "shard/case/section_readers.hpp"

namespace shard::case_reading {
namespace {

constexpr std::string_view boundary_keys[] = {
    "type",     "point",  "normal",   "file", "points", "closed",     "scale", "translate",
    "friction", "bodies", "velocity", "body", "region", "components", "period"};
// The keys each type takes besides "type".
constexpr std::string_view rigid_plane_keys[] = {"point", "normal", "velocity", "friction",
                                                 "bodies"};
constexpr std::string_view rigid_surface_keys[] = {"file",      "points",   "closed",   "scale",
                                                   "translate", "velocity", "friction", "bodies"};
constexpr std::string_view symmetry_plane_keys[] = {"point", "normal"};
constexpr std::string_view periodic_keys[] = {"point", "normal", "period"};
constexpr std::string_view fixed_keys[] = {"body", "region", "components"};
constexpr std::string_view prescribed_keys[] = {"body", "region", "velocity", "components"};
constexpr std::string_view region_keys[] = {"min", "max"};

Names keys_of(BoundaryType type) {
  switch (type) {
    case BoundaryType::rigid_plane:
      return rigid_plane_keys;
    case BoundaryType::rigid_surface:
      return rigid_surface_keys;
    case BoundaryType::symmetry_plane:
      return symmetry_plane_keys;
    case BoundaryType::periodic:
      return periodic_keys;
    case BoundaryType::fixed:
      return fixed_keys;
    case BoundaryType::prescribed_velocity:
      return prescribed_keys;
  }
  return {};
}

/// 'rigid-plane', as boundary types appear in messages.
std::string quoted_name(BoundaryType type) {
  return in_quotes(kBoundaryTypeNames.name(type));
}

/// A wall's translation, friction and bodies (rigid planes and surfaces).
void read_wall_motion(const TableReader& reader, int dimension,
                      const std::vector<std::string_view>& body_names, BoundarySpec& boundary) {
  reader.read("velocity", boundary.velocity, dimension);
  reader.read("friction", boundary.friction, non_negative);
  if (reader.find("bodies")) boundary.bodies = read_names(reader, "bodies", body_names, "body");
}

void read_plane(const TableReader& reader, int dimension,
                const std::vector<std::string_view>& body_names, BoundarySpec& boundary) {
  reader.read_required("point", boundary.point, dimension);
  read_required_direction(reader, "normal", dimension, boundary.normal);
  read_wall_motion(reader, dimension, body_names, boundary);
}

/// Refuses, at `normal`, a periodic direction that is not perpendicular to an earlier symmetry
/// plane's normal or periodic direction, or a symmetry plane not perpendicular to an earlier
/// periodic direction: their images would not tile (boundaries/image_particles.hpp).
void check_image_directions(const TableReader& reader, const std::vector<BoundarySpec>& earlier,
                            const BoundarySpec& boundary) {
  const auto unit = [](const std::array<double, 3>& n) {
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    return std::array<double, 3>{n[0] / length, n[1] / length, n[2] / length};
  };
  const auto n = unit(boundary.normal);
  for (std::size_t k = 0; k < earlier.size(); ++k) {
    const BoundarySpec& other = earlier[k];
    const bool periodic_pair =
        boundary.type == BoundaryType::periodic || other.type == BoundaryType::periodic;
    const bool other_images =
        other.type == BoundaryType::periodic || other.type == BoundaryType::symmetry_plane;
    if (!periodic_pair || !other_images) continue;
    const auto m = unit(other.normal);
    const double cosine = n[0] * m[0] + n[1] * m[1] + n[2] * m[2];
    if (std::abs(cosine) > 1e-9)
      reader.fail_at(*reader.find("normal"), "normal",
                     "must be perpendicular to the normal of boundaries[" + std::to_string(k) +
                         "] (type = " + quoted_name(other.type) + ", line " +
                         std::to_string(other.where.line) +
                         "): periodic directions are perpendicular to each other and to the "
                         "symmetry planes' normals");
  }
}

/// Where a value is given.
SourcePosition position_of(const TableReader& reader, const toml::node& node) {
  return {reader.file(), static_cast<int>(node.source().begin.line),
          static_cast<int>(node.source().begin.column)};
}

/// "[x, y]" for messages.
std::string format_point(const std::array<double, 2>& point) {
  // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "[" + string&&.
  std::string text = "[";
  text += format_number(point[0]);
  text += ", ";
  text += format_number(point[1]);
  text += "]";
  return text;
}

/// A 2D polyline: points = [[x, y], ...], at least two, no segment of zero length; closed = true
/// joins the last point to the first (at least three points, the last not repeating the first).
void read_polyline(const TableReader& reader, BoundarySpec& boundary) {
  const toml::node* node = reader.find("points");
  if (!node) reader.fail_missing("points");
  boundary.geometry_where = position_of(reader, *node);
  const auto* array = node->as_array();
  if (!array) {
    reader.fail_at(*node, "points",
                   "expected an array of points [[x, y], ...], got " + type_name(*node));
  }
  if (array->size() < 2) {
    reader.fail_at(
        *node, "points",
        "expected at least 2 points [x, y] (one segment), got " + std::to_string(array->size()));
  }
  for (std::size_t k = 0; k < array->size(); ++k) {
    const toml::node& entry = *array->get(k);
    const std::string key = indexed("points", k);
    const auto* pair = entry.as_array();
    if (!pair || pair->size() != 2) {
      reader.fail_at(entry, key,
                     "expected a point [x, y] of 2 numbers (run.dimension = 2), got " +
                         (pair ? std::to_string(pair->size()) + " entries" : type_name(entry)));
    }
    const std::array<double, 2> point{reader.number(*pair->get(0), indexed(key, 0), any_number),
                                      reader.number(*pair->get(1), indexed(key, 1), any_number)};
    if (k > 0 && point == boundary.points.back()) {
      reader.fail_at(entry, key,
                     "repeats " + indexed("points", k - 1) + " " + format_point(point) +
                         ": a segment of no length");
    }
    boundary.points.push_back(point);
  }
  reader.read("closed", boundary.closed);
  if (boundary.closed && boundary.points.size() < 3) {
    reader.fail_at(*reader.find("closed"), "closed",
                   "a closed polyline needs at least 3 points (got " +
                       std::to_string(boundary.points.size()) + ")");
  }
  if (boundary.closed && boundary.points.back() == boundary.points.front()) {
    const std::size_t last = boundary.points.size() - 1;
    reader.fail_at(*array->get(last), indexed("points", last),
                   "repeats points[0] " + format_point(boundary.points.front()) +
                       ": closed = true joins the last point to the first already");
  }
}

/// A rigid triangulated surface: a triangle mesh file in 3D, a polyline in 2D.
void read_surface(const TableReader& reader, int dimension,
                  const std::vector<std::string_view>& body_names, BoundarySpec& boundary) {
  if (dimension == 1) {
    reader.fail_at(*reader.find("type"), "type",
                   "type = 'rigid-surface' is for 2D and 3D cases (run.dimension = 1); in 1D use "
                   "type = 'rigid-plane'");
  }
  if (dimension == 3) {
    for (const std::string_view key : {"points", "closed"}) {
      if (const toml::node* node = reader.find(key)) {
        reader.fail_at(*node, key,
                       "a 3D rigid surface is a triangle mesh file (file = \"wall.stl\"); points "
                       "and closed are for 2D polylines (run.dimension = 3)");
      }
    }
    boundary.file = read_existing_file(reader, "file");
    boundary.geometry_where = position_of(reader, *reader.find("file"));
  } else {
    if (const toml::node* node = reader.find("file")) {
      reader.fail_at(*node, "file",
                     "a 2D rigid surface is a polyline (points = [[x, y], ...]); triangle mesh "
                     "files are for 3D cases (run.dimension = 2)");
    }
    read_polyline(reader, boundary);
  }
  reader.read("scale", boundary.scale, positive);
  reader.read("translate", boundary.translate, dimension);
  read_wall_motion(reader, dimension, body_names, boundary);
}

void read_particle_set(const TableReader& reader, int dimension,
                       const std::vector<std::string_view>& body_names, BoundarySpec& boundary) {
  reader.read_required("body", boundary.body);
  if (std::find(body_names.begin(), body_names.end(), boundary.body) == body_names.end()) {
    reader.fail_at(*reader.find("body"), "body",
                   "unknown body " + in_quotes(boundary.body) +
                       suggestion(boundary.body, body_names, "the [[bodies]] are"));
  }
  if (boundary.type == BoundaryType::prescribed_velocity) {
    reader.read_required("velocity", boundary.velocity, dimension);
  }
  if (reader.find("components")) {
    const auto names =
        read_names(reader, "components", kAxisNames.names().first(dimension), "component");
    for (int d = 0; d < 3; ++d)
      boundary.components[d] =
          std::find(names.begin(), names.end(), kAxisNames.names()[d]) != names.end();
  }
  if (const toml::table* region = reader.read_table("region")) {
    const TableReader box(*region, reader.path_of("region"), region_keys, reader.file());
    std::array<double, 3> min{}, max{};
    box.read_required("min", min, dimension);
    box.read_required("max", max, dimension);
    for (int d = 0; d < dimension; ++d) {
      if (!(max[d] > min[d])) {
        box.fail_at(*box.find("max"), "max",
                    "must exceed min in every dimension (max" + indexed("", d) + " = " +
                        format_number(max[d]) + " <= min" + indexed("", d) + " = " +
                        format_number(min[d]) + ")");
      }
    }
    boundary.region_min = min;
    boundary.region_max = max;
  }
}

}  // namespace

void read_required_direction(const TableReader& reader, std::string_view key, int dimension,
                             std::array<double, 3>& out) {
  reader.read_required(key, out, dimension);
  double length = 0.0;
  for (int d = 0; d < dimension; ++d)
    length += out[d] * out[d];
  if (!(length > 0.0)) reader.fail_at(*reader.find(key), key, "must not be zero");
}

std::vector<BoundarySpec> read_boundaries(const TableReader& document, int dimension,
                                          const std::vector<BodySpec>& bodies) {
  std::vector<BoundarySpec> boundaries;
  const toml::array* array = document.read_array_of_tables("boundaries");
  if (!array) return boundaries;
  std::vector<std::string_view> body_names;
  for (const BodySpec& body : bodies)
    body_names.push_back(body.name);
  for (std::size_t i = 0; i < array->size(); ++i) {
    const TableReader reader(*array->get(i)->as_table(), indexed("boundaries", i), boundary_keys,
                             document.file());
    BoundarySpec boundary;
    boundary.where = reader.position();
    reader.read_required("type", boundary.type, kBoundaryTypeNames, "boundary type");
    const Names keys = keys_of(boundary.type);
    for (const std::string_view key : boundary_keys) {
      if (key == "type" || std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
      if (const toml::node* node = reader.find(key)) {
        reader.fail_at(*node, key,
                       "not a key of type = " + quoted_name(boundary.type) + " (it takes " +
                           list_of(keys) + ")");
      }
    }
    switch (boundary.type) {
      case BoundaryType::rigid_plane:
        read_plane(reader, dimension, body_names, boundary);
        break;
      case BoundaryType::symmetry_plane:
      case BoundaryType::periodic:
        reader.read_required("point", boundary.point, dimension);
        read_required_direction(reader, "normal", dimension, boundary.normal);
        if (boundary.type == BoundaryType::periodic)
          reader.read_required("period", boundary.period, positive);
        check_image_directions(reader, boundaries, boundary);
        break;
      case BoundaryType::rigid_surface:
        read_surface(reader, dimension, body_names, boundary);
        break;
      case BoundaryType::fixed:
      case BoundaryType::prescribed_velocity:
        read_particle_set(reader, dimension, body_names, boundary);
        break;
    }
    boundaries.push_back(std::move(boundary));
  }
  return boundaries;
}

}  // namespace shard::case_reading
