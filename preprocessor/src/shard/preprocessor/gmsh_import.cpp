#include "shard/preprocessor/gmsh_import.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "shard/preprocessor/geometry_error.hpp"

namespace shard {

namespace {

std::string lower_extension(const std::filesystem::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

bool is_cad(const std::string& extension) {
  return extension == ".step" || extension == ".stp" || extension == ".iges" ||
         extension == ".igs" || extension == ".brep";
}

/// One Gmsh API session: initialise without reading the user's configuration files, keep Gmsh
/// quiet on the terminal (library code does not print), and finalise on every way out.
class GmshSession {
 public:
  GmshSession() {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
  }
  ~GmshSession() {
    try {
      gmsh::finalize();
    } catch (...) {
    }
  }
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;
};

/// Gmsh's own reason for the last failure (its API throws without a message of its own).
std::string gmsh_reason() {
  std::string error;
  try {
    gmsh::logger::getLastError(error);
  } catch (...) {
  }
  return error.empty() ? std::string("no reason given") : error;
}

/// Node tag -> index into the node array.
class NodeIndex {
 public:
  NodeIndex(const std::vector<std::size_t>& tags) {
    const std::size_t largest = tags.empty() ? 0 : *std::max_element(tags.begin(), tags.end());
    index_.assign(largest + 1, -1);
    for (std::size_t i = 0; i < tags.size(); ++i)
      index_[tags[i]] = static_cast<int>(i);
  }
  int operator()(std::size_t tag) const { return tag < index_.size() ? index_[tag] : -1; }

 private:
  std::vector<int> index_;
};

struct ElementType {
  std::string name;
  int nodes = 0;         // nodes per element
  int corner_nodes = 0;  // first-order (primary) nodes
};

ElementType element_type(int type) {
  ElementType properties;
  int dim = 0, order = 0;
  std::vector<double> local;
  gmsh::model::mesh::getElementProperties(type, properties.name, dim, order, properties.nodes,
                                          local, properties.corner_nodes);
  return properties;
}

/// The volume elements of the model, by corner nodes. Throws for other than tets and hexes.
VolumeMesh read_volume_mesh(const std::filesystem::path& file) {
  std::vector<std::size_t> node_tags;
  std::vector<double> coordinates, parametric;
  gmsh::model::mesh::getNodes(node_tags, coordinates, parametric, -1, -1, false, false);
  VolumeMesh mesh;
  mesh.nodes.resize(node_tags.size());
  for (std::size_t i = 0; i < node_tags.size(); ++i)
    mesh.nodes[i] = Vec<3>(coordinates[3 * i], coordinates[3 * i + 1], coordinates[3 * i + 2]);
  const NodeIndex index(node_tags);

  std::vector<int> types;
  std::vector<std::vector<std::size_t>> element_tags, element_nodes;
  gmsh::model::mesh::getElements(types, element_tags, element_nodes, 3, -1);
  std::map<std::string, std::size_t> unsupported;
  for (std::size_t k = 0; k < types.size(); ++k) {
    const ElementType type = element_type(types[k]);
    const std::size_t count = element_tags[k].size();
    const bool tetrahedron = type.name.rfind("Tetrahedron", 0) == 0 && type.corner_nodes == 4;
    const bool hexahedron = type.name.rfind("Hexahedron", 0) == 0 && type.corner_nodes == 8;
    if (!tetrahedron && !hexahedron) {
      unsupported[type.name] += count;
      continue;
    }
    const auto& nodes = element_nodes[k];
    for (std::size_t e = 0; e < count; ++e) {
      const std::size_t* first = nodes.data() + e * static_cast<std::size_t>(type.nodes);
      std::array<int, 8> corners{};
      for (int n = 0; n < type.corner_nodes; ++n) {
        corners[n] = index(first[n]);
        if (corners[n] < 0)
          throw GeometryError(file, "element refers to node " + std::to_string(first[n]) +
                                        ", which the mesh does not have");
      }
      if (tetrahedron)
        mesh.tetrahedra.push_back({corners[0], corners[1], corners[2], corners[3]});
      else
        mesh.hexahedra.push_back(corners);
    }
  }
  if (!unsupported.empty()) {
    std::string list;
    for (const auto& [name, count] : unsupported)
      list += (list.empty() ? "" : ", ") + std::to_string(count) + " '" + name + "'";
    throw GeometryError(file, "the volume mesh has elements other than tetrahedra and hexahedra (" +
                                  list + "): re-mesh with tetrahedra or hexahedra only");
  }
  return mesh;
}

/// The surface mesh of the outer boundary of the model's volumes, oriented as Gmsh meshed it.
TriangleSurface read_boundary_surface_mesh() {
  gmsh::vectorpair volumes, boundary;
  gmsh::model::getEntities(volumes, 3);
  gmsh::model::getBoundary(volumes, boundary, true, false, false);
  std::vector<std::size_t> node_tags;
  std::vector<double> coordinates, parametric;
  gmsh::model::mesh::getNodes(node_tags, coordinates, parametric, -1, -1, false, false);
  const NodeIndex index(node_tags);
  TriangleSurface surface;
  surface.vertices.resize(node_tags.size());
  for (std::size_t i = 0; i < node_tags.size(); ++i)
    surface.vertices[i] =
        Vec<3>(coordinates[3 * i], coordinates[3 * i + 1], coordinates[3 * i + 2]);
  for (const auto& [dim, tag] : boundary) {
    if (dim != 2) continue;
    std::vector<int> types;
    std::vector<std::vector<std::size_t>> element_tags, element_nodes;
    gmsh::model::mesh::getElements(types, element_tags, element_nodes, 2, std::abs(tag));
    for (std::size_t k = 0; k < types.size(); ++k) {
      const ElementType type = element_type(types[k]);
      if (type.corner_nodes != 3 && type.corner_nodes != 4) continue;
      for (std::size_t e = 0; e < element_tags[k].size(); ++e) {
        const std::size_t* first =
            element_nodes[k].data() + e * static_cast<std::size_t>(type.nodes);
        const int a = index(first[0]), b = index(first[1]), c = index(first[2]);
        surface.triangles.push_back({a, b, c});
        if (type.corner_nodes == 4) surface.triangles.push_back({a, c, index(first[3])});
      }
    }
  }
  return surface;
}

std::size_t element_count(int dim) {
  std::vector<int> types;
  std::vector<std::vector<std::size_t>> element_tags, element_nodes;
  gmsh::model::mesh::getElements(types, element_tags, element_nodes, dim, -1);
  std::size_t count = 0;
  for (const auto& tags : element_tags)
    count += tags.size();
  return count;
}

GmshShape import_in_session(const std::filesystem::path& file, const GmshImportOptions& options) {
  const std::string extension = lower_extension(file);
  try {
    gmsh::open(file.string());
  } catch (...) {
    throw GeometryError(file, "Gmsh cannot read it: " + gmsh_reason());
  }

  gmsh::vectorpair volumes;
  gmsh::model::getEntities(volumes, 3);
  const std::size_t volume_elements = element_count(3);
  if (volumes.empty() || (extension == ".msh" && volume_elements == 0)) {
    gmsh::vectorpair surfaces;
    gmsh::model::getEntities(surfaces, 2);
    const std::size_t surface_elements = element_count(2);
    if (surface_elements > 0)
      throw GeometryError(file, "holds a 2D mesh (" + std::to_string(surface_elements) +
                                    " surface elements) and no volume elements: a 3D body needs "
                                    "a volume mesh (tetrahedra or hexahedra) or a solid");
    if (!surfaces.empty())
      throw GeometryError(file, "holds " + std::to_string(surfaces.size()) +
                                    (surfaces.size() == 1 ? " surface" : " surfaces") +
                                    " and no solid volume: a 3D body needs a closed solid");
    throw GeometryError(file, "holds no volume (no solid and no volume mesh)");
  }

  GmshShape shape;
  gmsh::vectorpair solids;
  gmsh::model::occ::getEntities(solids, 3);
  if (!solids.empty()) {
    double total = 0.0;
    for (const auto& [dim, tag] : solids) {
      double mass = 0.0;
      gmsh::model::occ::getMass(dim, tag, mass);
      total += mass;
    }
    shape.cad_volume = total;
  }

  if (volume_elements == 0) {
    const int dim = options.volume_mesh || !shape.cad_volume ? 3 : 2;
    double x0, y0, z0, x1, y1, z1;
    gmsh::model::getBoundingBox(-1, -1, x0, y0, z0, x1, y1, z1);
    const double diagonal = std::hypot(x1 - x0, y1 - y0, z1 - z0);
    double size = options.mesh_size;
    if (size == 0.0 && options.spacing > 0.0)
      size = dim == 2 ? std::max(options.spacing, diagonal / 100.0) : options.spacing;
    if (size > 0.0) {
      // About 8.5 linear tetrahedra per size^3 (regular ones have size^3 / (6 sqrt 2)).
      const double cells = 8.5 * (x1 - x0) * (y1 - y0) * (z1 - z0) / (size * size * size);
      if (dim == 3 && cells > kMaxVolumeCells)
        throw GeometryError(file, "a mesh size of " + std::to_string(size) +
                                      " file units would give about " + std::to_string(cells) +
                                      " volume elements, more than this build meshes at once (" +
                                      std::to_string(kMaxVolumeCells) +
                                      "): use a larger mesh size or spacing");
      gmsh::option::setNumber("Mesh.MeshSizeMax", size);
    }
    try {
      gmsh::model::mesh::generate(dim);
    } catch (...) {
      throw GeometryError(file, "Gmsh cannot mesh it: " + gmsh_reason());
    }
    if (dim == 3 && element_count(3) == 0)
      throw GeometryError(file, "Gmsh made no volume elements from it (is the solid closed?)");
  }
  if (element_count(3) > 0) {
    shape.mesh = read_volume_mesh(file);
    shape.surface = boundary_surface(*shape.mesh);
  } else {
    shape.surface = read_boundary_surface_mesh();
  }
  if (shape.surface.triangles.empty())
    throw GeometryError(file, "Gmsh made no boundary triangles from it");
  return shape;
}

GmshArea area_in_session(const std::filesystem::path& file, const GmshImportOptions& options) {
  try {
    gmsh::open(file.string());
  } catch (...) {
    throw GeometryError(file, "Gmsh cannot read it: " + gmsh_reason());
  }
  if (element_count(3) > 0)
    throw GeometryError(file, "holds a volume mesh: a 2D (plane-strain) body needs a 2D mesh");
  gmsh::vectorpair surfaces;
  gmsh::model::getEntities(surfaces, 2);
  if (surfaces.empty())
    throw GeometryError(file, "holds no surface: a 2D (plane-strain) body needs a planar surface");
  if (element_count(2) == 0) {
    const double size = options.mesh_size > 0.0 ? options.mesh_size : options.spacing;
    if (size > 0.0) gmsh::option::setNumber("Mesh.MeshSizeMax", size);
    try {
      gmsh::model::mesh::generate(2);
    } catch (...) {
      throw GeometryError(file, "Gmsh cannot mesh it: " + gmsh_reason());
    }
  }
  std::vector<std::size_t> node_tags;
  std::vector<double> coordinates, parametric;
  gmsh::model::mesh::getNodes(node_tags, coordinates, parametric, -1, -1, false, false);
  AreaMesh mesh;
  mesh.nodes.resize(node_tags.size());
  double extent = 0.0, largest_z = 0.0;
  for (std::size_t i = 0; i < node_tags.size(); ++i) {
    mesh.nodes[i] = Vec<2>(coordinates[3 * i], coordinates[3 * i + 1]);
    extent = std::max({extent, std::abs(coordinates[3 * i]), std::abs(coordinates[3 * i + 1])});
    largest_z = std::max(largest_z, std::abs(coordinates[3 * i + 2]));
  }
  if (largest_z > 1e-9 * std::max(extent, 1.0))
    throw GeometryError(file, "the surface is not in the z = 0 plane (a node at |z| = " +
                                  std::to_string(largest_z) +
                                  "): a 2D body is meshed in the x-y plane");
  const NodeIndex index(node_tags);
  std::vector<int> types;
  std::vector<std::vector<std::size_t>> element_tags, element_nodes;
  gmsh::model::mesh::getElements(types, element_tags, element_nodes, 2, -1);
  for (std::size_t k = 0; k < types.size(); ++k) {
    const ElementType type = element_type(types[k]);
    if (type.corner_nodes != 3 && type.corner_nodes != 4)
      throw GeometryError(file, "has 2D elements of type '" + type.name +
                                    "': only triangles and quadrangles are supported");
    for (std::size_t e = 0; e < element_tags[k].size(); ++e) {
      const std::size_t* first = element_nodes[k].data() + e * static_cast<std::size_t>(type.nodes);
      std::array<int, 4> corners{};
      for (int n = 0; n < type.corner_nodes; ++n) {
        corners[n] = index(first[n]);
        if (corners[n] < 0)
          throw GeometryError(file, "element refers to node " + std::to_string(first[n]) +
                                        ", which the mesh does not have");
      }
      if (type.corner_nodes == 3)
        mesh.triangles.push_back({corners[0], corners[1], corners[2]});
      else
        mesh.quadrangles.push_back(corners);
    }
  }
  if (mesh.cell_count() == 0) throw GeometryError(file, "Gmsh made no 2D elements from it");
  GmshArea shape{std::move(mesh), std::nullopt};
  gmsh::vectorpair faces;
  gmsh::model::occ::getEntities(faces, 2);
  if (!faces.empty()) {
    double total = 0.0;
    for (const auto& [dim, tag] : faces) {
      double mass = 0.0;
      gmsh::model::occ::getMass(dim, tag, mass);
      total += mass;
    }
    shape.cad_area = total;
  }
  return shape;
}

}  // namespace

bool is_gmsh_file(const std::filesystem::path& file) {
  const std::string extension = lower_extension(file);
  return is_cad(extension) || extension == ".geo" || extension == ".msh";
}

namespace {

/// Checks that file exists, then runs read in a Gmsh session, turning Gmsh's own failures into
/// GeometryError.
template <class Read>
auto in_gmsh_session(const std::filesystem::path& file, Read read) {
  std::error_code error;
  const auto status = std::filesystem::status(file, error);
  if (status.type() == std::filesystem::file_type::not_found)
    throw GeometryError(file, "no such file");
  if (status.type() != std::filesystem::file_type::regular)
    throw GeometryError(file, "not a regular file");
  GmshSession session;
  try {
    return read();
  } catch (const GeometryError&) {
    throw;
  } catch (...) {
    throw GeometryError(file, "Gmsh failed on it: " + gmsh_reason());
  }
}

}  // namespace

GmshArea import_gmsh_area(const std::filesystem::path& file, const GmshImportOptions& options) {
  return in_gmsh_session(file, [&] { return area_in_session(file, options); });
}

GmshShape import_gmsh_shape(const std::filesystem::path& file, const GmshImportOptions& options) {
  return in_gmsh_session(file, [&] { return import_in_session(file, options); });
}

}  // namespace shard
