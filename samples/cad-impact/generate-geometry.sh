#!/bin/sh
# Writes the geometry of the cad-impact sample with the gmsh binary (Gmsh 4.8, Debian's `gmsh`):
#   projectile.step  the ogive-nosed cylinder, by Gmsh's OpenCASCADE STEP writer (projectile.geo)
#   plate.stl        the plate's closed surface, triangulated by Gmsh (plate.geo)
# Usage: ./generate-geometry.sh [OUTPUT_DIRECTORY]   (default: this directory)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
out=${1:-$here}
gmsh=${GMSH:-gmsh}
mkdir -p "$out"
# -0: read the script and write its geometry; OpenCASCADE prints a banner while writing STEP.
"$gmsh" -0 "$here/projectile.geo" -o "$out/projectile.step" > "$out/projectile.log" 2>&1
# -2: mesh the surfaces and write them; an ASCII STL of the plate's 12 or so triangles.
"$gmsh" -2 "$here/plate.geo" -o "$out/plate.stl" > "$out/plate.log" 2>&1
echo "wrote $out/projectile.step and $out/plate.stl"
