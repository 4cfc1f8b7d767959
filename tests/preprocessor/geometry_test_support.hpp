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
#include <map>
#include <string>
#include <utility>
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

/// A sphere of radius R about the origin: an icosahedron whose triangles are split into four,
/// levels times, the new vertices pushed out onto the sphere; oriented outwards.
inline TriangleSurface icosphere(double R, int levels) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  TriangleSurface s;
  for (const auto& v : {Vec<3>(-1, t, 0), Vec<3>(1, t, 0), Vec<3>(-1, -t, 0), Vec<3>(1, -t, 0),
                        Vec<3>(0, -1, t), Vec<3>(0, 1, t), Vec<3>(0, -1, -t), Vec<3>(0, 1, -t),
                        Vec<3>(t, 0, -1), Vec<3>(t, 0, 1), Vec<3>(-t, 0, -1), Vec<3>(-t, 0, 1)})
    s.vertices.push_back(R * v.normalized());
  s.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> middle;
    const auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto [it, added] = middle.try_emplace(key, static_cast<int>(s.vertices.size()));
      if (added) s.vertices.push_back(R * (s.vertices[a] + s.vertices[b]).normalized());
      return it->second;
    };
    std::vector<std::array<int, 3>> finer;
    for (const auto& [a, b, c] : s.triangles) {
      const int ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      finer.insert(finer.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
    }
    s.triangles = std::move(finer);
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

/// Adds (OCC kernel, within write_with_gmsh's build) the planar face of the rectangle
/// [0, width] x [0, height] less the disc of `radius` at (cx, cy): the plate with a hole of the
/// 2D file tests.
inline void add_plate_with_hole(double width, double height, double cx, double cy, double radius) {
  const int rectangle = gmsh::model::occ::addRectangle(0, 0, 0, width, height);
  const int hole = gmsh::model::occ::addDisk(cx, cy, 0, radius, radius);
  gmsh::vectorpair out;
  std::vector<gmsh::vectorpair> map;
  gmsh::model::occ::cut({{2, rectangle}}, {{2, hole}}, out, map);
}

}  // namespace shard::test
