#include "shard/fe/hex_surface.hpp"

#include <algorithm>
#include <map>

namespace shard {

namespace {

/// The local nodes of an element's six faces, outward (see the header).
constexpr std::array<std::array<int, 4>, 6> kFaceNodes{
    {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};

}  // namespace

std::vector<HexFace> hex_boundary_faces(const HexMesh& mesh) {
  // A face is shared when another element has the same four nodes (in the reverse order).
  std::map<std::array<std::int32_t, 4>, int> count;
  const auto key_of = [](std::array<std::int32_t, 4> nodes) {
    std::sort(nodes.begin(), nodes.end());
    return nodes;
  };
  const auto face_of = [&](std::size_t k, int f) {
    HexFace face;
    for (int c = 0; c < 4; ++c)
      face.nodes[c] = mesh.elements[k][kFaceNodes[f][c]];
    face.element = static_cast<std::int32_t>(k);
    return face;
  };
  for (std::size_t k = 0; k < mesh.element_count(); ++k)
    for (int f = 0; f < 6; ++f)
      ++count[key_of(face_of(k, f).nodes)];
  std::vector<HexFace> faces;
  for (std::size_t k = 0; k < mesh.element_count(); ++k)
    for (int f = 0; f < 6; ++f) {
      const HexFace face = face_of(k, f);
      if (count[key_of(face.nodes)] == 1) faces.push_back(face);
    }
  return faces;
}

}  // namespace shard
