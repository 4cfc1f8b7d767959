#include "shard/preprocessor/triangle_mesh_check.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <sstream>
#include <unordered_map>
#include <utility>

namespace shard {

namespace {

/// An undirected edge as one key: the smaller vertex index in the high half.
std::uint64_t edge_key(std::size_t a, std::size_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint64_t>(b);
}

/// The faces on one undirected edge: how many, the first two (positions into faces), and whether
/// each traverses it from the smaller vertex index to the larger.
struct EdgeUse {
  std::size_t count = 0;
  std::size_t face[2] = {0, 0};
  bool forward[2] = {false, false};
  std::size_t first_other = 0;  ///< the third face, for a non-manifold edge's message
};

/// Disjoint sets over 0..n-1 (path halving).
struct DisjointSets {
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t i) {
    while (parent[i] != i)
      i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(std::size_t a, std::size_t b) { parent[find(a)] = find(b); }
  std::vector<std::size_t> parent;
};

/// A fault and every face concerned (positions into polygons.faces), of which its message names
/// the lowest file ids: the same faces whatever the order the edges were visited in.
struct FaultFaces {
  MeshFault fault;
  std::vector<std::size_t> faces;

  void note(std::size_t k) { faces.push_back(k); }
  MeshFault finish(const IndexedPolygons& polygons) {
    std::vector<std::pair<std::size_t, std::size_t>> ids;  // (file id, position)
    for (const std::size_t k : faces)
      ids.emplace_back(polygons.face_ids[k], k);
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    for (std::size_t j = 0; j < ids.size() && j < kMeshFaultFaces; ++j) {
      fault.faces.push_back(ids[j].first);
      fault.positions.push_back(polygon_centroid(polygons, ids[j].second));
    }
    return std::move(fault);
  }
};

std::string plural(std::size_t n, const std::string& singular, const std::string& plural_form) {
  return std::to_string(n) + " " + (n == 1 ? singular : plural_form);
}

/// Whether polygon b is polygon a (same vertices, none repeated) turned the other way: b read
/// backwards is a rotation of a.
bool opposite_orientation(const std::vector<std::size_t>& a, const std::vector<std::size_t>& b) {
  const std::size_t n = a.size();
  if (b.size() != n) return false;
  const auto start = static_cast<std::size_t>(std::find(b.begin(), b.end(), a[0]) - b.begin());
  if (start == n) return false;
  for (std::size_t c = 0; c < n; ++c)
    if (a[c] != b[(start + n - c) % n]) return false;
  return true;
}

}  // namespace

Vec<3> polygon_centroid(const IndexedPolygons& polygons, std::size_t k) {
  Vec<3> sum = Vec<3>::Zero();
  for (const std::size_t v : polygons.faces[k])
    sum += polygons.points[v];
  return sum / static_cast<double>(polygons.faces[k].size());
}

PolygonCleaning clean_polygons(IndexedPolygons& polygons, bool remove_shared_faces) {
  PolygonCleaning cleaning;
  std::vector<std::vector<std::size_t>> kept;
  std::vector<std::size_t> kept_ids;
  kept.reserve(polygons.faces.size());
  kept_ids.reserve(polygons.faces.size());
  std::unordered_map<std::string, std::size_t> seen;  // sorted vertex list -> first polygon
  std::vector<char> shared;  // per kept polygon: removed with its opposite repeat
  for (std::size_t k = 0; k < polygons.faces.size(); ++k) {
    std::vector<std::size_t> face;
    for (const std::size_t v : polygons.faces[k])
      if (face.empty() || face.back() != v) face.push_back(v);
    while (face.size() > 1 && face.front() == face.back())
      face.pop_back();
    std::vector<std::size_t> sorted = face;
    std::sort(sorted.begin(), sorted.end());
    if (face.size() < 3 || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
      ++cleaning.degenerate_faces;
      continue;
    }
    std::string key(reinterpret_cast<const char*>(sorted.data()),
                    sorted.size() * sizeof(std::size_t));
    const auto [first, added] = seen.emplace(std::move(key), kept.size());
    if (!added) {
      if (remove_shared_faces && !shared[first->second] &&
          opposite_orientation(kept[first->second], face)) {
        shared[first->second] = 1;
        ++cleaning.shared_faces;
      } else {
        ++cleaning.duplicate_faces;
      }
      continue;
    }
    kept.push_back(std::move(face));
    kept_ids.push_back(polygons.face_ids[k]);
    shared.push_back(0);
  }
  if (cleaning.shared_faces > 0) {
    std::size_t to = 0;
    for (std::size_t k = 0; k < kept.size(); ++k)
      if (!shared[k]) {
        if (to != k) kept[to] = std::move(kept[k]);  // a vector moved onto itself is emptied
        kept_ids[to++] = kept_ids[k];
      }
    kept.resize(to);
    kept_ids.resize(to);
  }
  // Points no polygon uses (left by removed faces, or stored unused) would widen the bounding box.
  std::vector<std::size_t> index(polygons.points.size(), SIZE_MAX);
  std::vector<Vec<3>> points;
  for (auto& face : kept)
    for (std::size_t& v : face) {
      if (index[v] == SIZE_MAX) {
        index[v] = points.size();
        points.push_back(polygons.points[v]);
      }
      v = index[v];
    }
  cleaning.unused_points = polygons.points.size() - points.size();
  polygons.points = std::move(points);
  polygons.faces = std::move(kept);
  polygons.face_ids = std::move(kept_ids);
  return cleaning;
}

TopologyCheck check_topology(const IndexedPolygons& polygons) {
  const auto& faces = polygons.faces;
  TopologyCheck result;
  std::unordered_map<std::uint64_t, EdgeUse> edges;
  edges.reserve(2 * faces.size());
  for (std::size_t k = 0; k < faces.size(); ++k) {
    const auto& face = faces[k];
    for (std::size_t c = 0; c < face.size(); ++c) {
      const std::size_t a = face[c], b = face[(c + 1) % face.size()];
      EdgeUse& use = edges[edge_key(a, b)];
      if (use.count < 2) {
        use.face[use.count] = k;
        use.forward[use.count] = a < b;
      } else if (use.count == 2) {
        use.first_other = k;
      }
      ++use.count;
    }
  }

  FaultFaces non_manifold{{"non-manifold edges", "shared by more than two faces", 0, {}, {}}, {}};
  FaultFaces boundary{{"boundary edges", "not a closed surface", 0, {}, {}}, {}};
  for (const auto& [key, use] : edges) {
    if (use.count > 2) {
      ++non_manifold.fault.count;
      non_manifold.note(use.face[0]);
      non_manifold.note(use.face[1]);
      non_manifold.note(use.first_other);
    } else if (use.count == 1) {
      ++boundary.fault.count;
      boundary.note(use.face[0]);
    }
  }

  // Around each vertex, faces that share an edge at the vertex form one fan; more than one fan
  // (two cones touching at their tips) is a non-manifold vertex.
  FaultFaces pinched{
      {"non-manifold vertices", "separate sheets of faces meet at a point", 0, {}, {}}, {}};
  {
    std::vector<std::vector<std::size_t>> around(polygons.points.size());
    for (std::size_t k = 0; k < faces.size(); ++k)
      for (const std::size_t v : faces[k])
        around[v].push_back(k);
    std::unordered_map<std::size_t, std::size_t> first_face;  // other vertex -> local face
    for (std::size_t v = 0; v < around.size(); ++v) {
      const auto& local = around[v];
      if (local.size() < 2) continue;
      DisjointSets fans(local.size());
      first_face.clear();
      for (std::size_t j = 0; j < local.size(); ++j) {
        const auto& face = faces[local[j]];
        const std::size_t n = face.size();
        const std::size_t c =
            static_cast<std::size_t>(std::find(face.begin(), face.end(), v) - face.begin());
        for (const std::size_t w : {face[(c + 1) % n], face[(c + n - 1) % n]}) {
          const auto [it, added] = first_face.emplace(w, j);
          if (!added) fans.join(j, it->second);
        }
      }
      std::size_t roots = 0;
      for (std::size_t j = 0; j < local.size(); ++j)
        if (fans.find(j) == j) ++roots;
      if (roots > 1) {
        ++pinched.fault.count;
        for (std::size_t j = 0; j < local.size(); ++j)
          if (fans.find(j) == j) pinched.note(local[j]);
      }
    }
  }

  // Orientation, where every edge has at most two faces: two faces of an edge agree when they
  // traverse it in opposite directions. A breadth-first walk gives each face of a component the
  // side it must be on; the smaller side is the one turned against the rest.
  FaultFaces turned{
      {"inconsistently oriented faces", "faces turned against their neighbours", 0, {}, {}}, {}};
  FaultFaces non_orientable{
      {"non-orientable components", "cannot be oriented (a Moebius strip)", 0, {}, {}}, {}};
  if (non_manifold.fault.count == 0) {
    std::vector<std::vector<std::pair<std::size_t, bool>>> neighbours(faces.size());
    for (const auto& [key, use] : edges) {
      if (use.count != 2) continue;
      const bool flip = use.forward[0] == use.forward[1];
      neighbours[use.face[0]].emplace_back(use.face[1], flip);
      neighbours[use.face[1]].emplace_back(use.face[0], flip);
    }
    std::vector<int> side(faces.size(), -1);
    std::vector<std::size_t> queue;
    for (std::size_t start = 0; start < faces.size(); ++start) {
      if (side[start] >= 0) continue;
      queue.assign(1, start);
      side[start] = 0;
      bool conflict = false;
      for (std::size_t q = 0; q < queue.size(); ++q) {
        const std::size_t f = queue[q];
        for (const auto& [g, flip] : neighbours[f]) {
          const int wanted = side[f] ^ static_cast<int>(flip);
          if (side[g] < 0) {
            side[g] = wanted;
            queue.push_back(g);
          } else if (side[g] != wanted) {
            conflict = true;
          }
        }
      }
      if (conflict) {
        ++non_orientable.fault.count;
        non_orientable.note(start);
        continue;
      }
      std::size_t ones = 0;
      for (const std::size_t f : queue)
        ones += static_cast<std::size_t>(side[f]);
      const int minority = 2 * ones <= queue.size() ? 1 : 0;
      for (const std::size_t f : queue)
        if (side[f] == minority) result.faces_to_flip.push_back(f);
    }
    std::sort(result.faces_to_flip.begin(), result.faces_to_flip.end());
    turned.fault.count = result.faces_to_flip.size();
    turned.faces = result.faces_to_flip;
  }
  result.orientable = non_orientable.fault.count == 0;
  for (FaultFaces* fault : {&non_manifold, &pinched, &boundary, &non_orientable, &turned})
    if (fault->fault.count > 0) result.faults.push_back(fault->finish(polygons));
  return result;
}

std::string describe(const MeshFault& fault, const std::string& format) {
  std::ostringstream text;
  text.precision(6);
  const std::string& name = fault.check;
  const std::string singular = name.ends_with("ices") ? name.substr(0, name.size() - 4) + "ex"
                                                      : name.substr(0, name.size() - 1);
  text << format << " has " << plural(fault.count, singular, fault.check) << ": "
       << fault.description << " (face";
  if (fault.faces.size() > 1) text << "s";
  for (std::size_t j = 0; j < fault.faces.size(); ++j) {
    const Vec<3>& x = fault.positions[j];
    text << (j ? ", " : " ");
    if (fault.faces[j] == kMeshFaultNewFace)
      text << "a new face";
    else
      text << fault.faces[j];
    text << " at (" << x[0] << ", " << x[1] << ", " << x[2] << ")";
  }
  text << ")";
  return text.str();
}

std::string MeshRepairReport::summary() const {
  std::vector<std::string> parts;
  const auto add = [&](std::size_t n, const char* singular, const char* plural_form) {
    if (n > 0) parts.push_back(plural(n, singular, plural_form));
  };
  add(merged_points, "duplicate point merged", "duplicate points merged");
  add(degenerate_faces, "degenerate face removed", "degenerate faces removed");
  add(duplicate_faces, "duplicate face removed", "duplicate faces removed");
  add(shared_faces, "face two touching parts shared removed (both sides)",
      "faces two touching parts shared removed (both sides)");
  add(split_vertices, "point split at a non-manifold vertex or edge",
      "points split at non-manifold vertices or edges");
  add(reoriented_faces, "face reoriented", "faces reoriented");
  add(flat_faces, "face of no area removed", "faces of no area removed");
  add(turned_parts, "inside-out part that crossed another turned outward",
      "inside-out parts that crossed others turned outward");
  if (moved_parts > 0) {
    char move[32];
    std::snprintf(move, sizeof move, "%.3g", largest_move);
    parts.push_back(plural(moved_parts, "part", "parts") + " moved by up to " + move +
                    " (file units) so that the faces where parts touched cross in general " +
                    "position");
  }
  add(absorbed_parts, "part inside another removed (the union holds it)",
      "parts inside others removed (the union holds them)");
  add(self_intersections, "self-intersection (pair of faces) resolved by autorefinement",
      "self-intersections (pairs of faces) resolved by autorefinement");
  if (parts.empty()) return "nothing to repair";
  std::string text;
  for (std::size_t j = 0; j < parts.size(); ++j)
    text += (j ? ", " : "") + parts[j];
  return text;
}

}  // namespace shard
