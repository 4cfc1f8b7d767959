#pragma once
// Geometry written by the tests themselves: a scratch directory per test, ASCII STL text, and CAD
// solids built with Gmsh's OpenCASCADE API and written as STEP or BREP.

#include <gmsh.h>
#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <array>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "shard/preprocessor/triangle_surface.hpp"

namespace shard::test {

/// A fresh directory for one test, removed afterwards.
class ScratchDirectory {
 public:
  ScratchDirectory() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            (std::string("shard-") + info->test_suite_name() + "-" + info->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

inline void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

/// The 12 triangles of the box [min, max], oriented outwards.
inline TriangleSurface box_surface(const Vec<3>& min, const Vec<3>& max) {
  TriangleSurface s;
  for (int k = 0; k < 8; ++k)
    s.vertices.emplace_back(k & 1 ? max[0] : min[0], k & 2 ? max[1] : min[1],
                            k & 4 ? max[2] : min[2]);
  // Quads (outward, counter-clockwise seen from outside) split into two triangles each.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    s.triangles.push_back({q[0], q[1], q[2]});
    s.triangles.push_back({q[0], q[2], q[3]});
  }
  return s;
}

/// ASCII STL text of a surface.
inline std::string stl_text(const TriangleSurface& s) {
  std::string text = "solid shape\n";
  for (const auto& t : s.triangles) {
    const Vec<3> n = (s.vertices[t[1]] - s.vertices[t[0]])
                         .cross(s.vertices[t[2]] - s.vertices[t[0]])
                         .normalized();
    text += "  facet normal " + std::to_string(n[0]) + " " + std::to_string(n[1]) + " " +
            std::to_string(n[2]) + "\n    outer loop\n";
    for (const int v : t) {
      const Vec<3>& x = s.vertices[v];
      text += "      vertex " + std::to_string(x[0]) + " " + std::to_string(x[1]) + " " +
              std::to_string(x[2]) + "\n";
    }
    text += "    endloop\n  endfacet\n";
  }
  return text + "endsolid shape\n";
}

/// Builds a model with Gmsh's OCC kernel (build() adds entities) and writes it to path (the
/// extension picks the format: .step, .brep, .msh after meshing to mesh_dim, ...).
inline void write_with_gmsh(const std::filesystem::path& path, const std::function<void()>& build,
                            int mesh_dim = 0) {
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::model::add("test");
  build();
  gmsh::model::occ::synchronize();
  if (mesh_dim > 0) gmsh::model::mesh::generate(mesh_dim);
  gmsh::write(path.string());
  gmsh::finalize();
}

}  // namespace shard::test
