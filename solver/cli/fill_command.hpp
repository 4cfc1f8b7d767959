#pragma once
// `shard fill GEOMETRY --spacing S [--method lattice|hcp|mesh|relaxed] [--scale F] [--repair]
// [--symmetry-plane PX,PY,PZ,NX,NY,NZ ...] -o particles.h5`: fills a geometry file with particles
// (docs/preprocessor.md), writes them as a particle set and prints the particle count, the filled
// volume, its error against the shape's volume and the time the fill took. With symmetry planes a
// relaxed fill fills and relaxes only their modelled side, with the planes as mirrors, as the case
// builder does for a file on a case's symmetry planes (relaxed_fill.hpp).

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace shard::cli {

struct FillOptions {
  std::filesystem::path geometry;
  std::filesystem::path output;
  double spacing = 0.0;            ///< m (lattice spacing; the default mesh size of a mesh fill)
  std::string method = "lattice";  ///< "lattice" | "hcp" | "mesh" | "relaxed"
  double scale = 1.0;              ///< m per file unit
  double mesh_size = 0.0;          ///< m; 0: from the spacing (gmsh_import.hpp)
  bool overwrite = false;
  bool no_memory_check = false;  ///< fill even when the estimate exceeds the available memory
  bool repair = false;  ///< repair an STL/OBJ/OFF/PLY mesh that fails a check, saying what changed
  /// "PX,PY,PZ,NX,NY,NZ" each: the planes a relaxed fill keeps the modelled side of
  std::vector<std::string> symmetry_planes;
};

/// Adds the `fill` subcommand to app, reading its arguments into options.
CLI::App* add_fill_command(CLI::App& app, FillOptions& options);

/// Fills and writes; returns the process exit code. Throws GeometryError for an unusable file.
int fill_geometry(const FillOptions& options, std::ostream& out);

}  // namespace shard::cli
