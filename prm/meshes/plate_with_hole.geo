// A plate with an off-centre hole and a rounded corner, 3 x 2.4 in plan and
// 1.2 thick, meshed with hexahedra (all-quad surface mesh extruded in x3).
// The face x3 = 0 is the contact surface (physical tag 1), x3 = 1.2 the
// fixed base (tag 2), the sides are free (tag 3).
//   gmsh -3 plate_with_hole.geo -o plate_with_hole.msh
lc = 0.3;
Point(1) = {-1.5, -1.2, 0, lc};
Point(2) = { 1.5, -1.2, 0, lc};
Point(3) = { 1.5,  0.6, 0, lc};
Point(4) = { 0.9,  1.2, 0, lc};
Point(5) = {-1.5,  1.2, 0, lc};
Point(6) = { 0.9,  0.6, 0, lc};   // centre of the rounded corner
Line(1) = {1, 2};
Line(2) = {2, 3};
Circle(3) = {3, 6, 4};
Line(4) = {4, 5};
Line(5) = {5, 1};
// the hole
Point(10) = {0.8, -0.4, 0, lc};
Point(11) = {1.15, -0.4, 0, lc};
Point(12) = {0.8, -0.05, 0, lc};
Point(13) = {0.45, -0.4, 0, lc};
Point(14) = {0.8, -0.75, 0, lc};
Circle(11) = {11, 10, 12};
Circle(12) = {12, 10, 13};
Circle(13) = {13, 10, 14};
Circle(14) = {14, 10, 11};
Curve Loop(1) = {1, 2, 3, 4, 5};
Curve Loop(2) = {11, 12, 13, 14};
Plane Surface(1) = {1, 2};
Recombine Surface{1};
out[] = Extrude {0, 0, 1.2} { Surface{1}; Layers{4}; Recombine; };
Physical Surface(1) = {1};
Physical Surface(2) = {out[0]};
Physical Surface(3) = {out[2], out[3], out[4], out[5], out[6], out[7], out[8], out[9], out[10]};
Physical Volume(10) = {out[1]};
Mesh.RecombinationAlgorithm = 1;
Mesh.SubdivisionAlgorithm = 1;
Mesh.MshFileVersion = 2.2;
