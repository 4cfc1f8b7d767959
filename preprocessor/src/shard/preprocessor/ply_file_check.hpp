#pragma once
// What CGAL 5.5's PLY reader relies on without checking, checked on the file before it reads it
// (the PLY format: G. Turk, "The PLY Polygon File Format", 1994). CGAL takes a header's element
// counts and each list's length as they come and allocates or loops by them: a property before any
// element, a malformed or too large element count, a binary or ASCII list length the file cannot
// hold made it write through an empty list (a segfault), allocate past 2 GB or loop for seconds
// (found by fuzz_mesh_ply; docs/preprocessor.md, "Reading"). Plain C++, no CGAL.

#include <filesystem>
#include <string>

namespace shard {

/// Checks the PLY file's header ("ply", a format line, element lines "element NAME COUNT" each
/// followed by its property lines "property TYPE NAME" or "property list COUNT_TYPE TYPE NAME",
/// comments, "end_header"; element counts the bytes after the header can hold) and its body: in a
/// binary file each list's length against the bytes left; in an ASCII file, one element a line,
/// each line holding exactly the numbers its properties take, every list length a whole number
/// of its count type that the numbers on its line can hold, and every index of a face's
/// vertex_indices (vertex_index) list in [0, the vertex count). Empty when the file keeps the
/// rules, else what is wrong, naming the header line, the element or the line of the file ("PLY
/// line 14 (face 2 of header line 7) has a list of 4 items, but 3 numbers follow it").
std::string ply_file_problem(const std::filesystem::path& file);

}  // namespace shard
