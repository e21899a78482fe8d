// A solid cylinder of radius 1 and height 1 (gmsh's OpenCASCADE kernel),
// meshed coarsely into tetrahedra, for the CAD manifold test.
SetFactory("OpenCASCADE");
Cylinder(1) = {0, 0, 0, 0, 0, 1, 1};
Physical Surface(1) = {2};
Physical Surface(2) = {3};
Physical Volume(1) = {1};
Mesh.MeshSizeMax = 0.5;
