#pragma once
// Shard's own reader of ASCII OFF files (Geomview's Object File Format: a header keyword, the
// vertex, face and edge counts, one vertex per line, one face per line), in place of CGAL 5.5's
// OFF scanner, which converts a negative index to an unsigned one (undefined behaviour) and reads
// a face's colour past its buffer (found by fuzz_mesh_off, docs/testing.md "Fuzzing"). Every
// count, index and number is checked before it is used, and a refusal names the line.
//
// The header keyword is OFF with Geomview's optional prefixes, in this order: ST (texture
// coordinates), C (colours), N (normals), each adding numbers after x y z, which are ignored;
// 4 (homogeneous coordinates) and n (a dimension on its own line) are refused, and so is a binary
// file ("OFF BINARY"). A face line is "k i1 ... ik" followed by an optional colour, also ignored.
// '#' starts a comment up to the end of its line; blank lines are skipped.

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "shard/core/tensor_types.hpp"

namespace shard {

/// The vertices and faces of an OFF file, indices checked against the vertex count.
struct OffPolygons {
  std::vector<Vec<3>> points;
  std::vector<std::vector<std::size_t>> faces;
};

/// What is wrong with OFF text: what() is "line 7: face 2 has vertex index -1: negative", ...
class OffFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses OFF text (the whole file). Throws OffFormatError, naming the line, for a missing or
/// unknown header keyword, a binary, 4OFF or nOFF file, a count that is missing, negative, not an
/// integer or more than the text can hold, a vertex with fewer than three numbers or a number that
/// is not one or not finite, a face whose corner count or index is missing, negative, not an
/// integer or out of range, and text that ends before the counted vertices and faces.
OffPolygons parse_off(std::string_view text);

/// Reads an OFF file with parse_off. Throws GeometryError naming the file ("cannot read it as OFF:
/// line 7: ...") when it cannot be opened or parse_off refuses it.
OffPolygons read_off_file(const std::filesystem::path& file);

}  // namespace shard
