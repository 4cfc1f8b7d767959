// Shard's OFF reader (off_file.hpp): the seed corpus' cube of quads and tetrahedron read exactly
// as CGAL 5.5's OFF reader reads them, the header variants, comments and colours, and each
// refusal naming its line (every count, index and number checked before it is used).

#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/OFF.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "shard/preprocessor/geometry_error.hpp"
#include "shard/preprocessor/off_file.hpp"

namespace shard {
namespace {

/// A file of the fuzzers' seed corpus, tests/fuzz/corpus/mesh_off/.
std::filesystem::path corpus(const std::string& name) {
  const char* root = std::getenv("SHARD_SOURCE_DIR");
  if (root == nullptr) root = SHARD_DEFAULT_SOURCE_DIR;
  return std::filesystem::path(root) / "tests" / "fuzz" / "corpus" / "mesh_off" / name;
}

TEST(OffFile, ReadsTheCorpusAsCgalDoes) {
  for (const char* name : {"cube-quads.off", "tetra.off"}) {
    const auto path = corpus(name);
    std::vector<CGAL::Epick::Point_3> points;
    std::vector<std::vector<std::size_t>> faces;
    ASSERT_TRUE(CGAL::IO::read_OFF(path.string(), points, faces)) << name;
    const OffPolygons off = read_off_file(path);
    ASSERT_EQ(off.points.size(), points.size()) << name;
    for (std::size_t k = 0; k < points.size(); ++k)
      EXPECT_EQ(off.points[k], Vec<3>(points[k].x(), points[k].y(), points[k].z())) << name << k;
    EXPECT_EQ(off.faces, faces) << name;
  }
  EXPECT_EQ(read_off_file(corpus("cube-quads.off")).faces.size(), 6u);
}

TEST(OffFile, ReadsHeaderVariantsCommentsExtraNumbersAndColours) {
  // Counts on the keyword's line, comments, blank lines, normals after x y z, a colour after a
  // face's indices, signs and exponents.
  const OffPolygons off = parse_off(
      "# a tetrahedron\nCNOFF 4 2 6  # counts here\n\n"
      "0 0 0 0 0 1 0.5 0.5 0.5 1\n+1 0 0  0 0 1\n0 1.5e0 0\n0 0 -2E-1 7\n"
      "3 0 2 1 255 0 0\n4 0 1 2 3 0.1 0.2 0.3 1.0\n");
  ASSERT_EQ(off.points.size(), 4u);
  EXPECT_EQ(off.points[1], Vec<3>(1, 0, 0));
  EXPECT_EQ(off.points[2], Vec<3>(0, 1.5, 0));
  EXPECT_EQ(off.points[3], Vec<3>(0, 0, -0.2));
  EXPECT_EQ(off.faces, (std::vector<std::vector<std::size_t>>{{0, 2, 1}, {0, 1, 2, 3}}));
  for (const char* keyword : {"OFF", "COFF", "NOFF", "CNOFF", "STOFF", "STCNOFF"})
    EXPECT_EQ(
        parse_off(std::string(keyword) + "\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").faces.size(),
        1u)
        << keyword;
}

/// What parse_off refuses the text with ("" if it reads it).
std::string refusal(const std::string& text) {
  try {
    (void)parse_off(text);
  } catch (const OffFormatError& error) {
    return error.what();
  }
  return "";
}

const std::string kPoints = "0 0 0\n1 0 0\n0 1 0\n";

TEST(OffFile, RefusesHeadersItDoesNotRead) {
  EXPECT_EQ(refusal("# nothing\n"), "line 1: the file holds no OFF header");
  EXPECT_EQ(refusal("PLY\n3 1 0\n"),
            "line 1: the file does not start with the OFF keyword (found 'PLY')");
  EXPECT_EQ(refusal("XOFF\n"), "line 1: 'XOFF' is not an OFF header keyword");
  EXPECT_EQ(refusal("OFF\x01\x80\n"),
            "line 1: the file does not start with the OFF keyword (found 'OFF??')");
  EXPECT_EQ(refusal("OFF BINARY\n"),
            "line 1: binary OFF is not read: convert the file to ASCII OFF (or to binary STL or "
            "PLY)");
  EXPECT_NE(refusal("4OFF\n3 1 0\n").find("line 1: '4OFF' holds homogeneous coordinates"),
            std::string::npos);
  EXPECT_NE(refusal("nOFF\n3\n3 1 0\n").find("line 1: 'nOFF' gives its own dimension"),
            std::string::npos);
}

TEST(OffFile, RefusesBadCounts) {
  EXPECT_EQ(refusal("OFF\n"), "line 1: the file ends before the vertex and face counts");
  EXPECT_EQ(refusal("OFF\n3\n"),
            "line 2: the vertex and face counts are missing (expected 'vertices faces edges')");
  EXPECT_EQ(refusal("OFF\n-3 1 0\n" + kPoints), "line 2: the vertex count -3 is negative");
  EXPECT_EQ(refusal("OFF\n3 x 0\n" + kPoints), "line 2: the face count 'x' is not an integer");
  EXPECT_EQ(refusal("OFF\n3 1 1.5\n" + kPoints), "line 2: the edge count '1.5' is not an integer");
  EXPECT_EQ(refusal("OFF\n99999999999999999999 1 0\n"),
            "line 2: the vertex count '99999999999999999999' is too large");
  // A count that the rest of the file cannot hold is refused before anything is allocated.
  EXPECT_EQ(refusal("OFF\n3 1000000000000 0\n" + kPoints + "3 0 1 2\n"),
            "line 2: the header claims 3 vertices and 1000000000000 faces, more than the 26 "
            "bytes after it can hold (truncated?)");
}

TEST(OffFile, RefusesBadVertices) {
  EXPECT_EQ(refusal("OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n"),
            "line 4: vertex 1 has 2 numbers, not the three coordinates x y z");
  EXPECT_EQ(refusal("OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n"),
            "line 4: vertex 1's coordinate 'zero' is not a number");
  EXPECT_EQ(refusal("OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"),
            "line 4: vertex 1's coordinate 'nan' is not finite");
  EXPECT_EQ(refusal("OFF\n3 1 0\n0 0 0\n1 1e999 0\n0 1 0\n3 0 1 2\n"),
            "line 4: vertex 1's coordinate '1e999' is out of the range of a double");
  EXPECT_EQ(refusal("OFF\n3 1 0\n0 0 0\n1 0 0\n# long enough for the counts\n"),
            "line 5: the file ends after 2 of the 3 vertices its header claims (truncated)");
}

TEST(OffFile, RefusesBadFaces) {
  const std::string head = "OFF\n3 2 0\n" + kPoints;
  EXPECT_EQ(refusal(head + "3 0 1 2\n3 0 -1 2\n"), "line 7: face 1's vertex index -1 is negative");
  EXPECT_EQ(refusal(head + "3 0 1 2\n3 0 3 2\n"),
            "line 7: face 1 has vertex index 3, but only 3 vertices");
  EXPECT_EQ(refusal(head + "3 0 1 2\n3 0 1.0 2\n"),
            "line 7: face 1's vertex index '1.0' is not an integer");
  EXPECT_EQ(refusal(head + "3 0 1 2\n-3 0 1 2\n"), "line 7: face 1's corner count -3 is negative");
  EXPECT_EQ(refusal(head + "3 0 1 2\n5 0 1 2\n"),
            "line 7: face 1 lists 5 corners, but its line holds 3 numbers after the count");
  EXPECT_EQ(refusal(head + "3 0 1 2\n"),
            "line 6: the file ends after 1 of the 2 faces its header claims (truncated)");
}

TEST(OffFile, ReadOffFileNamesTheFile) {
  const auto path = std::filesystem::temp_directory_path() / "shard-OffFile-bad.off";
  std::ofstream(path) << "OFF\n3 1 0\n" + kPoints + "3 0 1 -2\n";
  try {
    (void)read_off_file(path);
    ADD_FAILURE() << "not refused";
  } catch (const GeometryError& error) {
    EXPECT_EQ(error.file(), path);
    EXPECT_EQ(error.problem(),
              "cannot read it as OFF: line 6: face 0's vertex index -2 is negative");
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace shard
