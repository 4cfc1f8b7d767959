// Plate of the cad-impact sample: 40 mm x 40 mm, 5 mm thick, its top face at z = 0, in
// millimetres. Written as a closed ASCII STL surface by Gmsh:  gmsh -2 plate.geo -o plate.stl
// (or run ./generate-geometry.sh).
SetFactory("OpenCASCADE");
Box(1) = {-20, -20, -5, 40, 40, 5};
Mesh.MeshSizeMax = 10;  // flat faces: a coarse triangulation is exact
