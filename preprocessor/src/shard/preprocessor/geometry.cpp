#include "shard/preprocessor/geometry.hpp"

#include <cmath>
#include <stdexcept>

#include "shard/preprocessor/geometry_error.hpp"
#include "shard/preprocessor/gmsh_import.hpp"
#include "shard/preprocessor/triangle_mesh_reader.hpp"

namespace shard {

std::string to_string(VolumeSource source) {
  switch (source) {
    case VolumeSource::cad:
      return "CAD solid (OpenCASCADE)";
    case VolumeSource::volume_mesh:
      return "volume mesh";
    case VolumeSource::surface:
      return "closed surface";
  }
  return "unknown";
}

Geometry load_geometry(const std::filesystem::path& file, const GeometryOptions& options) {
  const double scale = options.placement.scale;
  if (!(scale > 0.0) || !std::isfinite(scale))
    throw std::invalid_argument("load_geometry: scale must be a finite number > 0");
  if (!(options.mesh_size >= 0.0) || !(options.spacing >= 0.0))
    throw std::invalid_argument("load_geometry: mesh_size and spacing must be >= 0");
  std::error_code error;
  if (!std::filesystem::exists(file, error)) throw GeometryError(file, "no such file");
  Geometry geometry;
  geometry.file = file;
  const double volume_scale = scale * scale * scale;
  if (is_gmsh_file(file)) {
    GmshShape shape = import_gmsh_shape(
        file, {options.mesh_size / scale, options.spacing / scale, options.volume_mesh});
    geometry.surface = std::move(shape.surface);
    geometry.mesh = std::move(shape.mesh);
    if (shape.cad_volume) {
      geometry.volume = *shape.cad_volume * volume_scale;
      geometry.volume_source = VolumeSource::cad;
    } else {
      geometry.volume = mesh_volume(*geometry.mesh) * volume_scale;
      geometry.volume_source = VolumeSource::volume_mesh;
    }
  } else if (is_triangle_mesh_file(file)) {
    geometry.surface = read_triangle_mesh_file(file, options.repair, &geometry.repair);
    geometry.volume = enclosed_volume(geometry.surface) * volume_scale;
    geometry.volume_source = VolumeSource::surface;
  } else {
    throw GeometryError(file, "unknown geometry file type '" + file.extension().string() +
                                  "' (known: .step .stp .iges .igs .brep .geo .msh .stl .obj "
                                  ".off .ply)");
  }
  if (!(geometry.volume > 0.0))
    throw GeometryError(file, "the shape encloses no volume (" + std::to_string(geometry.volume) +
                                  " m^3 from its " + to_string(geometry.volume_source) + ")");
  place(geometry.surface, options.placement);
  if (geometry.mesh) place(*geometry.mesh, options.placement);
  return geometry;
}

PlanarShape load_planar_shape(const std::filesystem::path& file, const GeometryOptions& options) {
  const double scale = options.placement.scale;
  if (!(scale > 0.0) || !std::isfinite(scale))
    throw std::invalid_argument("load_planar_shape: scale must be a finite number > 0");
  std::error_code error;
  if (!std::filesystem::exists(file, error)) throw GeometryError(file, "no such file");
  if (!is_gmsh_file(file))
    throw GeometryError(file,
                        "a 2D body needs a 2D mesh or a planar surface that Gmsh reads "
                        "(.msh .geo .step .stp .iges .igs .brep), not '" +
                            file.extension().string() + "'");
  GmshArea read =
      import_gmsh_area(file, {options.mesh_size / scale, options.spacing / scale, false});
  PlanarShape shape;
  shape.file = file;
  shape.mesh = std::move(read.mesh);
  const Vec<2> shift(options.placement.translate[0], options.placement.translate[1]);
  for (Vec<2>& x : shape.mesh.nodes)
    x = scale * x + shift;
  if (read.cad_area) {
    shape.area = *read.cad_area * scale * scale;
    shape.area_source = VolumeSource::cad;
  } else {
    for (const AreaMoments& m : cell_moments(shape.mesh))
      shape.area += std::abs(m.area);
  }
  return shape;
}

}  // namespace shard
