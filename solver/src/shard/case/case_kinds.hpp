#pragma once
// The kinds a case file chooses among that belong to the case itself (the physics' kinds have
// their tables next to their enums: kernels/kernel.hpp, physics/artificial_viscosity.hpp,
// formulations/): shape types, fill methods, velocity profiles, axes and boundary types, each
// with the one table of its names (core/name_table.hpp) that the case reader parses with, that
// messages and `shard fill` print, and that docs/case-file.md lists (tests/solver/case checks).

#include "shard/core/name_table.hpp"

namespace shard {

/// bodies[].discretisation: how a body is discretised (BodySpec, case_spec.hpp).
enum class Discretisation {
  sph,  ///< particles (the default)
  fe,   ///< 8-node hexahedra (fe/hex_solid.hpp); a box only, 3D
};

inline constexpr NameTable<Discretisation, 2> kDiscretisationNames{
    {{{Discretisation::sph, "sph"}, {Discretisation::fe, "fe"}}}};
static_assert(is_complete(kDiscretisationNames, 2));

/// bodies[].shape.type: the region a body fills (ShapeSpec, case_spec.hpp).
enum class ShapeType {
  box,        ///< a segment in 1D, a rectangle in 2D
  plate,      ///< 2D, 3D
  cylinder,   ///< 3D
  sphere,     ///< 3D
  disc,       ///< 2D
  annulus,    ///< 2D
  file,       ///< a geometry file (3D, or a planar shape for plane strain)
  particles,  ///< a particle set file written by `shard fill` (3D)
};

inline constexpr NameTable<ShapeType, 8> kShapeTypeNames{{{
    {ShapeType::box, "box"},
    {ShapeType::plate, "plate"},
    {ShapeType::cylinder, "cylinder"},
    {ShapeType::sphere, "sphere"},
    {ShapeType::disc, "disc"},
    {ShapeType::annulus, "annulus"},
    {ShapeType::file, "file"},
    {ShapeType::particles, "particles"},
}}};
static_assert(is_complete(kShapeTypeNames, 8));

/// bodies[].shape.fill, and `shard fill --method` (lattice, hcp, mesh, relaxed): how a shape is
/// filled.
enum class FillMethod {
  lattice,  ///< simple cubic lattice (square in 2D)
  hcp,      ///< hexagonal close-packed lattice (hexagonal in 2D)
  mesh,     ///< one particle per volume-mesh cell, at its centroid, with its volume (files)
  polar,    ///< rings about the axis (cylinder, disc, annulus; preprocessor/polar_fill.hpp)
  relaxed,  ///< a lattice relaxed to fit the surface (files, sphere, cylinder; relaxed_fill.hpp)
};

inline constexpr NameTable<FillMethod, 5> kFillMethodNames{{{
    {FillMethod::lattice, "lattice"},
    {FillMethod::hcp, "hcp"},
    {FillMethod::mesh, "mesh"},
    {FillMethod::polar, "polar"},
    {FillMethod::relaxed, "relaxed"},
}}};
static_assert(is_complete(kFillMethodNames, 5));

/// bodies[].velocity_profile.type (VelocityProfileSpec, case_spec.hpp).
enum class VelocityProfileType {
  cantilever_mode,  ///< the first bending mode of a clamped beam
  radial,           ///< a uniform outward radial speed
};

inline constexpr NameTable<VelocityProfileType, 2> kVelocityProfileTypeNames{
    {{{VelocityProfileType::cantilever_mode, "cantilever-mode"},
      {VelocityProfileType::radial, "radial"}}}};
static_assert(is_complete(kVelocityProfileTypeNames, 2));

/// A coordinate axis, as the case names it (a profile's axis and direction, a cylinder's axis, a
/// prescribed set's components); its value is the coordinate's index.
enum class Axis { x, y, z };

inline constexpr NameTable<Axis, 3> kAxisNames{{{{Axis::x, "x"}, {Axis::y, "y"}, {Axis::z, "z"}}}};
static_assert(is_complete(kAxisNames, 3));

/// boundaries[].type (BoundarySpec, case_spec.hpp).
enum class BoundaryType {
  rigid_plane,          ///< boundaries/rigid_plane.hpp
  rigid_surface,        ///< boundaries/rigid_surface.hpp
  fixed,                ///< a particle set held at rest (boundaries/prescribed_velocity.hpp)
  prescribed_velocity,  ///< a particle set moved at a given velocity
  symmetry_plane,       ///< boundaries/symmetry_plane.hpp (image particles)
  periodic,             ///< boundaries/periodic_boundary.hpp (image particles)
};

inline constexpr NameTable<BoundaryType, 6> kBoundaryTypeNames{{{
    {BoundaryType::rigid_plane, "rigid-plane"},
    {BoundaryType::rigid_surface, "rigid-surface"},
    {BoundaryType::fixed, "fixed"},
    {BoundaryType::prescribed_velocity, "prescribed-velocity"},
    {BoundaryType::symmetry_plane, "symmetry-plane"},
    {BoundaryType::periodic, "periodic"},
}}};
static_assert(is_complete(kBoundaryTypeNames, 6));

}  // namespace shard
