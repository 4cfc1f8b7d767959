// The Taylor bar of case D1 (docs/validation.md) as a Gmsh script: a cylinder of radius 3.2 mm and length 32.4 mm,
// axis z, base on z = 0, in metres. taylor-bar-mesh.toml fills it with one particle per
// tetrahedron of Gmsh's volume mesh (fill = "mesh"): an unstructured arrangement with no rows or
// rings of particles for the foot's rim to finger along (README.md).
SetFactory("OpenCASCADE");
Cylinder(1) = {0, 0, 0, 0, 0, 0.0324, 0.0032};
