// What the fuzzers of the triangle-mesh readers (tests/fuzz) found, kept as unit tests of the
// normal build (docs/testing.md, "Fuzzing"): each input a harness saved
// (tests/fuzz/findings/<harness>/) or the defect it pointed to, rebuilt here, must now be refused
// with a message that names the file and says what is wrong, or repaired where the repair is
// asked, never a crash, a hang, an overflow or an allocation sized by the damage.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "shard/preprocessor/geometry_error.hpp"
#include "shard/preprocessor/triangle_mesh_reader.hpp"
#include "shard/preprocessor/triangle_surface.hpp"

#include "fuzz_findings.hpp"

namespace shard {
namespace {

/// The message of the GeometryError `read` throws ("" if it throws none).
template <class Read>
std::string geometry_refusal(Read read) {
  try {
    read();
  } catch (const GeometryError& error) {
    return error.what();
  }
  return "";
}

// fuzz_mesh_obj: a polygon of six corners that repeats one reached CGAL's triangulation of a
// wall's polygon, which fails an assertion (Debug) or links null halfedges (Release).
TEST_F(FuzzFindings, AWallPolygonThatRepeatsAVertexIsRefused) {
  const auto path = finding("mesh/open-repeated-vertex.obj");
  const std::string message = geometry_refusal([&] { (void)read_open_triangle_mesh_file(path); });
  EXPECT_EQ(message.rfind(path.string() + ": OBJ face 0 cannot be triangulated", 0), 0u) << message;
}

// fuzz_mesh_off: a quad that repeats a corner; CGAL's triangulation left a face of more than
// three corners, which overflowed the triangle being filled (a stack-buffer-overflow).
TEST_F(FuzzFindings, AWallQuadThatRepeatsAVertexIsRefused) {
  const auto path = finding("mesh/quad-repeated-vertex.off");
  const std::string message = geometry_refusal([&] { (void)read_open_triangle_mesh_file(path); });
  EXPECT_EQ(message.rfind(path.string() + ": OFF face 0 cannot be triangulated", 0), 0u) << message;
}

// fuzz_mesh_obj: a body's face CGAL could not triangulate was left a polygon, and the
// self-intersection check that follows requires triangles (a CGAL precondition).
TEST_F(FuzzFindings, ABodyFaceThatCannotBeTriangulatedIsRefused) {
  const auto path = finding("mesh/closed-untriangulated.obj");
  const std::string message = geometry_refusal([&] { (void)read_triangle_mesh_file(path); });
  EXPECT_EQ(message.rfind(path.string() + ": OBJ has a face that cannot be triangulated", 0), 0u)
      << message;
}

// fuzz_mesh_ply: a property line before any element line (here the element line is damaged)
// made CGAL's PLY reader write through an empty list of elements: a segfault of `shard fill`.
TEST_F(FuzzFindings, APlyPropertyBeforeAnyElementIsRefused) {
  const auto path = finding("mesh/property-before-element.ply");
  for (const bool open : {false, true}) {
    const std::string message = geometry_refusal(
        [&] { (void)(open ? read_open_triangle_mesh_file(path) : read_triangle_mesh_file(path)); });
    EXPECT_EQ(message.rfind(path.string() + ": cannot read it as PLY: PLY header line 4 is a "
                                            "property before any element",
                            0),
              0u)
        << message;
  }
}

// fuzz_mesh_obj: polygons of a wall whose corners coincide once projected on the polygon's
// plane, or whose edges cross, reached CGAL's constrained triangulation (preconditions such as
// `vaa != vbb`, compiled out in Release); our own ear clipping refuses them, naming the face.
TEST_F(FuzzFindings, AWallPolygonCgalCouldNotTriangulateIsRefusedByOurs) {
  const auto coincide = finding("mesh/open-polygon-corners-coincide.obj");
  EXPECT_EQ(geometry_refusal([&] { (void)read_open_triangle_mesh_file(coincide); }),
            coincide.string() +
                ": OBJ face 0 cannot be triangulated: its corners 0 and 3 (0-based) coincide once "
                "projected on its plane");
  const auto crossing = finding("mesh/open-polygon-not-simple.obj");
  EXPECT_EQ(geometry_refusal([&] { (void)read_open_triangle_mesh_file(crossing); }),
            crossing.string() +
                ": OBJ face 0 cannot be triangulated: its edges 0 and 1 (0-based, edge k from "
                "corner k) cross or overlap once projected on its plane: not a simple polygon");
}

// fuzz_mesh_off: a bow tie whose two lobes cancel (a zero Newell normal) as a body's face and as
// a wall's; the body's refusal names the file face id.
TEST_F(FuzzFindings, AFaceOfZeroNormalIsRefusedNamingIt) {
  const auto path = finding("mesh/bow-tie-zero-normal.off");
  EXPECT_EQ(geometry_refusal([&] { (void)read_triangle_mesh_file(path); }),
            path.string() +
                ": OFF has a face that cannot be triangulated: face 1, its normal is zero (its "
                "corners are collinear or its turns cancel)");
  EXPECT_EQ(geometry_refusal([&] { (void)read_open_triangle_mesh_file(path); }),
            path.string() +
                ": OFF face 1 cannot be triangulated: its normal is zero (its corners are "
                "collinear or its turns cancel)");
}

// fuzz_mesh_off: CGAL's OFF scanner converted a negative index to an unsigned one (undefined
// behaviour, File_scanner_OFF.h:751) and read a face's colour past its buffer; Shard's own OFF
// reader refuses both, naming the line.
TEST_F(FuzzFindings, OffIndicesAndCornerCountsAreCheckedNamingTheLine) {
  const auto negative = finding("mesh/negative-index.off");
  const auto past = finding("mesh/corner-count-past-its-line.off");
  for (const bool open : {false, true}) {
    const auto read = [&](const std::filesystem::path& path) {
      (void)(open ? read_open_triangle_mesh_file(path) : read_triangle_mesh_file(path));
    };
    EXPECT_EQ(geometry_refusal([&] { read(negative); }),
              negative.string() +
                  ": cannot read it as OFF: line 11: face 0's vertex index -1 is negative");
    EXPECT_EQ(geometry_refusal([&] { read(past); }),
              past.string() +
                  ": cannot read it as OFF: line 7: face 0 lists 8 corners, but its line holds 2 "
                  "numbers after the count");
  }
}

// fuzz_mesh_ply: a body whose points all lie on a line (the y and z properties are misnamed) has
// only faces of no area; CGAL's orientation of the surface failed an assertion on them
// (orientation.h:117). Refused as flat faces now; as a wall, the rigid surface names them.
TEST_F(FuzzFindings, ABodyOfFlatFacesIsRefusedBeforeItIsOriented) {
  const auto path = finding("mesh/collinear-body.ply");
  const std::string message = geometry_refusal([&] { (void)read_triangle_mesh_file(path); });
  EXPECT_EQ(message.rfind(path.string() + ": PLY has 10 flat faces: three collinear corners, "
                                          "no area (faces 0 at",
                          0),
            0u)
      << message;
  EXPECT_NE(message.find("shard fill --repair"), std::string::npos) << message;
  // The repair removes every face, and the empty mesh went on to CGAL's orientation (a null
  // dereference).
  EXPECT_EQ(geometry_refusal([&] { (void)read_triangle_mesh_file(path, true); }),
            path.string() + ": PLY holds only faces of no area (the repair removed them all)");
}

// Found replaying the findings with the repair on: a flat tetrahedron (its four corners in one
// plane) went to CGAL's autorefinement, whose orientation step fails the assertion
// `orientation_3(p1, p2, p3, p4) != COPLANAR`; refused as a flat component, with or without repair.
TEST_F(FuzzFindings, AFlatComponentIsRefusedBeforeAutorefinement) {
  const auto path = folder_ / "flat.off";
  std::ofstream(path) << "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n"
                         "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  for (const bool repair : {false, true})
    EXPECT_EQ(geometry_refusal([&] { (void)read_triangle_mesh_file(path, repair); }),
              path.string() +
                  ": OFF has 1 flat component: every point in one plane, no volume enclosed "
                  "(face 0 at (0.333333, 0.333333, 0))");
}

// fuzz_mesh_ply: headers CGAL's PLY reader takes as they come -- an element count followed by
// junk ("8ply"), a damaged format line, an element count or a binary list length the file cannot
// hold -- made it allocate past 2 GB or loop for over 10 s; the header (and a binary file's list
// lengths) are checked first, naming the line or the element.
TEST_F(FuzzFindings, PlyHeadersAreCheckedBeforeCgalReadsThem) {
  const auto count = finding("mesh/malformed-element-count.ply");
  const auto format = finding("mesh/malformed-format-line.ply");
  // A binary face's list length damaged: CGAL allocated by it (past 2 GB).
  const auto list = finding("mesh/list-length-past-the-end.ply");
  const auto large = folder_ / "large.ply";
  std::ofstream(large) << "ply\nformat ascii 1.0\nelement vertex 1000000000000\n"
                          "property float x\nproperty float y\nproperty float z\nelement face 1\n"
                          "property list uchar int vertex_indices\nend_header\n0 0 0\n3 0 0 0\n";
  for (const bool open : {false, true}) {
    const auto read = [&](const std::filesystem::path& path) {
      (void)(open ? read_open_triangle_mesh_file(path) : read_triangle_mesh_file(path));
    };
    EXPECT_EQ(geometry_refusal([&] { read(count); }),
              count.string() +
                  ": cannot read it as PLY: PLY header line 3 is not 'element NAME "
                  "COUNT' with a whole number COUNT");
    EXPECT_EQ(geometry_refusal([&] { read(format); }),
              format.string() +
                  ": cannot read it as PLY: PLY header line 2 is not 'format "
                  "ascii|binary_little_endian|binary_big_endian 1.0'");
    EXPECT_EQ(geometry_refusal([&] { read(list); }),
              list.string() +
                  ": cannot read it as PLY: PLY element 0 of header line 7 has a list of "
                  "1634035807 items, more than the 152 bytes left can hold");
    EXPECT_EQ(geometry_refusal([&] { read(large); }),
              large.string() +
                  ": cannot read it as PLY: PLY header line 3 claims 1000000000000 elements, more "
                  "than the 14 bytes after the header can hold (truncated?)");
  }
}

// ASCII PLY list lengths were taken as they came: CGAL resized each list to the length it read (a
// count of 10^9: 4 GB; a negative one: 2^64 - 1) and read the following lines' numbers as the
// list's items. Each line is now checked before CGAL reads the file, naming it.
TEST_F(FuzzFindings, AsciiPlyListsAreCheckedNamingTheLine) {
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 4\nproperty list COUNT int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
  const auto write = [&](const std::string& name, const std::string& count,
                         const std::string& first_face) {
    std::string text = header;
    text.replace(text.find("COUNT"), 5, count);
    const auto path = folder_ / name;
    std::ofstream(path) << text << first_face << "\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
    return path;
  };
  const auto refused = [](const std::filesystem::path& path, const std::string& problem) {
    for (const bool open : {false, true})
      EXPECT_EQ(geometry_refusal([&] {
                  (void)(open ? read_open_triangle_mesh_file(path) : read_triangle_mesh_file(path));
                }),
                path.string() + ": cannot read it as PLY: PLY line 14 (face 0 of header line 7) " +
                    problem);
  };
  // The well-formed tetrahedron is read.
  EXPECT_EQ(read_triangle_mesh_file(write("good.ply", "uchar", "3 0 2 1")).triangles.size(), 4u);
  refused(write("long.ply", "uchar", "4 0 2 1"),
          "has a list vertex_indices of 4 items, but 3 numbers follow it");
  refused(write("huge.ply", "int", "1000000000 0 2 1"),
          "has a list vertex_indices of 1000000000 items, but 3 numbers follow it");
  refused(write("wide.ply", "uchar", "300 0 2 1"),
          "has a list vertex_indices of 300 items, more than its length type holds");
  refused(write("negative.ply", "int", "-1 0 2 1"),
          "has a list vertex_indices of negative length -1");
  refused(write("index.ply", "uchar", "3 0 2 4"),
          "has vertex index '4', not one of the 4 vertices (0 to 3)");
  refused(write("below.ply", "uchar", "3 0 -2 1"),
          "has vertex index '-2', not one of the 4 vertices (0 to 3)");
  refused(write("short.ply", "uchar", "3 0 2 1 7"),
          "has 5 numbers, 1 more than its properties take");
  refused(write("word.ply", "uchar", "x 0 2 1"),
          "has 'x' for the length of its list vertex_indices, not a whole number");
  // A vertex line short of a coordinate, and a file that ends before its last face.
  const auto vertex = folder_ / "vertex.ply";
  std::string text = header;
  text.replace(text.find("COUNT"), 5, "uchar");
  text.replace(text.find("0 0 1\n"), 6, "0 0\n");
  std::ofstream(vertex) << text << "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  EXPECT_EQ(geometry_refusal([&] { (void)read_triangle_mesh_file(vertex); }),
            vertex.string() +
                ": cannot read it as PLY: PLY line 13 (vertex 3 of header line 3) "
                "ends before its property z");
  const auto truncated = folder_ / "truncated.ply";
  text = header;
  text.replace(text.find("COUNT"), 5, "uchar");
  std::ofstream(truncated) << text << "3 0 2 1\n3 0 1 3\n3 0 3 2\n";
  EXPECT_EQ(geometry_refusal([&] { (void)read_triangle_mesh_file(truncated); }),
            truncated.string() +
                ": cannot read it as PLY: PLY ends before (face 3 of header line "
                "7) (truncated)");
}

/// The volume of the union of the parts of an OBJ file of convex parts (each connected
/// component, by shared vertices, a convex polyhedron), estimated on the midpoints of an n^3 grid
/// over the bounding box: a point is inside a part when it lies on the inner side of each of the
/// part's face planes (the side of the part's centroid). Independent of the reader and of CGAL.
double convex_parts_union_volume(const std::filesystem::path& path, int n) {
  std::vector<Vec<3>> points;
  std::vector<std::vector<std::size_t>> faces;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string kind;
    words >> kind;
    if (kind == "v") {
      Vec<3> x;
      words >> x[0] >> x[1] >> x[2];
      points.push_back(x);
    } else if (kind == "f") {
      std::vector<std::size_t>& face = faces.emplace_back();
      for (std::string corner; words >> corner;)
        face.push_back(std::stoul(corner) - 1);
    }
  }
  std::vector<std::size_t> part(points.size());
  std::iota(part.begin(), part.end(), std::size_t{0});
  const auto root = [&](std::size_t v) {
    while (part[v] != v)
      v = part[v] = part[part[v]];
    return v;
  };
  for (const auto& face : faces)
    for (const std::size_t v : face)
      part[root(v)] = root(face[0]);
  struct Plane {
    Vec<3> point, normal;
  };
  std::map<std::size_t, std::vector<Plane>> planes;
  std::map<std::size_t, std::pair<Vec<3>, int>> centroid;
  for (std::size_t v = 0; v < points.size(); ++v) {
    auto& [sum, count] = centroid.try_emplace(root(v), Vec<3>::Zero(), 0).first->second;
    sum += points[v];
    ++count;
  }
  for (const auto& face : faces) {
    const Vec<3>& a = points[face[0]];
    const Vec<3> normal = (points[face[1]] - a).cross(points[face[2]] - a);
    if (normal.norm() == 0.0) continue;
    const auto& [sum, count] = centroid.at(root(face[0]));
    const double side = (sum / count - a).dot(normal) >= 0.0 ? 1.0 : -1.0;
    planes[root(face[0])].push_back({a, side * normal});
  }
  Vec<3> low = points[0], high = points[0];
  for (const Vec<3>& x : points) {
    low = low.cwiseMin(x);
    high = high.cwiseMax(x);
  }
  const Vec<3> cell = (high - low) / n;
  std::size_t inside = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Vec<3> x = low + Vec<3>(i + 0.5, j + 0.5, k + 0.5).cwiseProduct(cell);
        for (const auto& [r, bounds] : planes)
          if (std::all_of(bounds.begin(), bounds.end(), [&](const Plane& plane) {
                return (x - plane.point).dot(plane.normal) >= 0.0;
              })) {
            ++inside;
            break;
          }
      }
  return static_cast<double>(inside) * cell.prod();
}

// The repair's class of faults, which a trial build reading with the repair found in
// fuzz_mesh_obj (those inputs were not kept), reproduced by generated inputs: 2 to 4 boxes (and a
// few tetrahedra) whose corners lie on a grid of 0.25, so that their faces overlap in one plane,
// edges lie on faces and corners on edges. CGAL 5.5's experimental autorefinement failed its
// assertions on 84 of 400 such inputs, and a Release build (assertions compiled out) segfaulted
// on 30, ran past 20 s on 1 and threw CGAL's exceptions ("Non-handled triple intersection of
// input triangles"), which name no file, on 48. Such contacts were then refused before
// autorefinement; now the parts are first moved apart by a millionth of the size, so that they
// cross in general position, and the crossing parts turned outward (two of these inputs have a
// part turned inward, which autorefinement took for a cavity: 0.305 instead of 0.863). Each is
// repaired into the union of its parts, whose volume is estimated independently here: the parts
// are boxes and tetrahedra, convex, so a point is inside one when it is on the inner side of each
// of its faces' planes (the midpoints of a 120^3 grid over the bounding box; the estimate's own
// error is a few 1e-3). Without the repair the surface is refused, with the repair hint.
TEST_F(FuzzFindings, TouchingPartsAreMovedApartAndRepairedIntoTheirUnion) {
  for (const char* name :
       {"repair-vertex-node-segfault.obj", "repair-vertex-node-hang.obj",
        "repair-triple-intersection.obj", "repair-left-turn-segfault.obj",
        "repair-segments-segfault.obj", "repair-coincident-vertices-segfault.obj",
        "repair-coplanar-orientation.obj"}) {
    const auto path = finding(std::string("mesh/") + name);
    MeshRepairReport report;
    const TriangleSurface repaired = read_triangle_mesh_file(path, true, &report);
    EXPECT_GT(report.moved_parts, 0u) << name;
    EXPECT_GT(report.self_intersections, 0u) << name;
    const double union_volume = convex_parts_union_volume(path, 120);
    EXPECT_NEAR(enclosed_volume(repaired), union_volume, 1e-2 * union_volume) << name;
    const std::string plain = geometry_refusal([&] { (void)read_triangle_mesh_file(path); });
    EXPECT_EQ(plain.rfind(path.string() + ": OBJ has ", 0), 0u) << plain;
    EXPECT_NE(plain.find("shard fill --repair"), std::string::npos) << plain;
  }
  // Two unit cubes, the second moved by half along x: four of their faces overlap in the planes
  // y = 0, y = 1, z = 0 and z = 1; moved apart, they are repaired into their union, of volume 1.5
  // to the move's order (1e-6 of the size). Moved also by 0.25 along y and 0.375 along z, they
  // cross in general position and are repaired without a move, of volume 2 - 0.5 * 0.75 * 0.625.
  // The second cube turned inside out is turned back, and the union is the same.
  const auto write_boxes = [&](const std::string& name, double dy, double dz, bool inward) {
    const auto path = folder_ / name;
    std::ofstream out(path);
    for (const double x0 : {0.0, 0.5}) {
      const double y0 = x0 > 0.0 ? dy : 0.0;
      const double z0 = x0 > 0.0 ? dz : 0.0;
      for (const double z : {z0, z0 + 1.0})
        for (const auto& [x, y] :
             {std::pair{x0, y0}, {x0 + 1.0, y0}, {x0 + 1.0, y0 + 1.0}, {x0, y0 + 1.0}})
          out << "v " << x << " " << y << " " << z << "\n";
    }
    for (const int o : {0, 8})
      for (const auto& [a, b, c] : {std::array{0, 2, 1},
                                    {0, 3, 2},
                                    {4, 5, 6},
                                    {4, 6, 7},
                                    {0, 1, 5},
                                    {0, 5, 4},
                                    {1, 2, 6},
                                    {1, 6, 5},
                                    {2, 3, 7},
                                    {2, 7, 6},
                                    {3, 0, 4},
                                    {3, 4, 7}}) {
        if (inward && o == 8)
          out << "f " << a + o + 1 << " " << c + o + 1 << " " << b + o + 1 << "\n";
        else
          out << "f " << a + o + 1 << " " << b + o + 1 << " " << c + o + 1 << "\n";
      }
    return path;
  };
  for (const bool inward : {false, true}) {
    MeshRepairReport report;
    const TriangleSurface coplanar = read_triangle_mesh_file(
        write_boxes(inward ? "coplanar-inward.obj" : "coplanar.obj", 0.0, 0.0, inward), true,
        &report);
    EXPECT_EQ(report.moved_parts, 1u);
    EXPECT_GT(report.largest_move, 0.0);
    EXPECT_LT(report.largest_move, 1e-5);
    EXPECT_EQ(report.turned_parts, inward ? 1u : 0u);
    EXPECT_NEAR(enclosed_volume(coplanar), 1.5, 1e-5);
    EXPECT_NE(report.summary().find("1 part moved by up to "), std::string::npos)
        << report.summary();
  }
  MeshRepairReport report;
  const TriangleSurface crossing =
      read_triangle_mesh_file(write_boxes("crossing.obj", 0.25, 0.375, false), true, &report);
  EXPECT_GT(report.self_intersections, 0u);
  EXPECT_EQ(report.moved_parts, 0u);
  EXPECT_NEAR(enclosed_volume(crossing), 2.0 - 0.5 * 0.75 * 0.625, 1e-12);
}

// Two unit cubes side by side, [0, 1]^3 and [1, 2] x [0, 1]^2, written as quadrilaterals: the
// face x = 1 is each cube's, in opposite orientations. The repair removes both (the union has no
// face there) and the surface is the box [0, 2] x [0, 1]^2; without the repair the shared face
// is refused (its edges have four faces). Written as triangles with different diagonals on that
// face, the two cubes are one part through their shared corners, whose edges on that face are
// not shared as whole edges: refused as before, not repaired.
TEST_F(FuzzFindings, AFaceTwoTouchingPartsShareIsRemovedByTheRepair) {
  // The two cubes' corners: cube k's bottom 8 k .. 8 k + 3, its top 8 k + 4 .. 8 k + 7.
  const auto write_corners = [](std::ofstream& out) {
    for (const double x0 : {0.0, 1.0})
      for (const double z : {0.0, 1.0})
        for (const auto& [x, y] : {std::pair{x0, 0.0}, {x0 + 1.0, 0.0}, {x0 + 1.0, 1.0}, {x0, 1.0}})
          out << "v " << x << " " << y << " " << z << "\n";
  };
  const auto path = folder_ / "side-by-side.obj";
  {
    std::ofstream out(path);
    write_corners(out);
    for (const int o : {0, 8})
      for (const auto& q : {std::array{0, 3, 2, 1},
                            {4, 5, 6, 7},
                            {0, 1, 5, 4},
                            {1, 2, 6, 5},
                            {2, 3, 7, 6},
                            {3, 0, 4, 7}})
        out << "f " << q[0] + o + 1 << " " << q[1] + o + 1 << " " << q[2] + o + 1 << " "
            << q[3] + o + 1 << "\n";
  }
  MeshRepairReport report;
  const TriangleSurface box = read_triangle_mesh_file(path, true, &report);
  EXPECT_EQ(report.shared_faces, 1u);
  EXPECT_EQ(report.moved_parts, 0u);
  EXPECT_NEAR(enclosed_volume(box), 2.0, 1e-12);
  EXPECT_NE(report.summary().find("1 face two touching parts shared removed (both sides)"),
            std::string::npos)
      << report.summary();
  const std::string plain = geometry_refusal([&] { (void)read_triangle_mesh_file(path); });
  EXPECT_NE(plain.find("non-manifold edges"), std::string::npos) << plain;

  const auto triangles = folder_ / "side-by-side-triangles.obj";
  {
    std::ofstream out(triangles);
    write_corners(out);
    // Cube 0's face x = 1 (corners 1, 2, 6, 5) split along 1-6, cube 1's (8, 12, 15, 11) along
    // 11-12: the two triangulations overlap in one plane, and no triangle repeats another.
    for (const auto& t :
         {std::array{0, 2, 1}, {0, 3, 2},   {4, 5, 6},    {4, 6, 7},    {0, 1, 5},   {0, 5, 4},
          {1, 2, 6},           {1, 6, 5},   {2, 3, 7},    {2, 7, 6},    {3, 0, 4},   {3, 4, 7},
          {8, 10, 9},          {8, 11, 10}, {12, 13, 14}, {12, 14, 15}, {8, 9, 13},  {8, 13, 12},
          {9, 10, 14},         {9, 14, 13}, {10, 11, 15}, {10, 15, 14}, {11, 8, 12}, {11, 12, 15}})
      out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  }
  const std::string refused =
      geometry_refusal([&] { (void)read_triangle_mesh_file(triangles, true); });
  EXPECT_EQ(refused.rfind(triangles.string() + ": OBJ has ", 0), 0u) << refused;
  EXPECT_NE(refused.find("cannot be repaired"), std::string::npos) << refused;
}

// fuzz_mesh_obj_repair: autorefinement's output is not promised to be a closed manifold surface.
// Here (two overlapping boxes, one with a corner moved) it left a vertex where two sheets meet,
// and the reader before went on to orient and fill it ("repaired", 16 triangles); the mesh is now
// checked again after autorefinement, as a file's is.
TEST_F(FuzzFindings, WhatAutorefinementLeavesIsCheckedAgain) {
  const auto path = finding("mesh/repair-non-manifold-after-autorefinement.obj");
  const std::string message = geometry_refusal([&] { (void)read_triangle_mesh_file(path, true); });
  EXPECT_EQ(message.rfind(path.string() + ": OBJ has 1 non-manifold vertex: separate sheets of "
                                          "faces meet at a point (faces 2 at",
                          0),
            0u)
      << message;
  EXPECT_TRUE(message.ends_with("(left after autorefinement: cannot be repaired)")) << message;
}

}  // namespace
}  // namespace shard
