// Projectile of the cad-impact sample: a cylinder with a tangent-ogive nose, in millimetres.
// Written as STEP by Gmsh's OpenCASCADE kernel:  gmsh -0 projectile.geo -o projectile.step
// (or run ./generate-geometry.sh). The axis is z, the base at z = 0, the nose tip at z = L + Ln.
SetFactory("OpenCASCADE");

R = 5;    // body radius (mm): a 10 mm calibre
L = 20;   // length of the cylindrical body (mm)
Ln = 10;  // length of the nose (mm): 1 calibre
// Tangent ogive (e.g. Carlucci and Jacobson, Ballistics, 3rd ed., section 2.4): the nose is an arc
// of radius rho whose centre lies in the base plane of the nose, tangent to the body there.
rho = (R^2 + Ln^2) / (2 * R);

Point(1) = {0, 0, 0};
Point(2) = {R, 0, 0};
Point(3) = {R, 0, L};
Point(4) = {0, 0, L + Ln};
Point(5) = {R - rho, 0, L};  // centre of the ogive arc
Line(1) = {1, 2};
Line(2) = {2, 3};
Circle(3) = {3, 5, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
// The half profile revolved about the z axis, in two halves fused into one solid: a single 2 Pi
// revolution leaves a seam through the pointed tip that Gmsh 4.8 cannot mesh once the shape has
// gone through STEP.
a[] = Extrude {{0, 0, 1}, {0, 0, 0}, Pi} { Surface{1}; };
b[] = Extrude {{0, 0, 1}, {0, 0, 0}, -Pi} { Surface{1}; };
BooleanUnion{ Volume{a[1]}; Delete; }{ Volume{b[1]}; Delete; }
