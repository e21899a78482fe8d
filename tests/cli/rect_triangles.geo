// A rectangle 4 x 2 in plane strain, S_c the side x2 = 0 (the depth axis is
// x2 in 2d), fixed at x2 = 2, meshed by gmsh into triangles graded towards
// the origin.
SetFactory("OpenCASCADE");
Rectangle(1) = {-2, 0, 0, 4, 2};
eps = 1e-6;
c() = Curve In BoundingBox{-3, -eps, -1, 3, eps, 1};
f() = Curve In BoundingBox{-3, 2-eps, -1, 3, 2+eps, 1};
Physical Curve(1) = {c()};
Physical Curve(2) = {f()};
Physical Surface(1) = {1};
Point(100) = {0, 0, 0};
Field[1] = Distance;
Field[1].PointsList = {100};
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = 0.02;
Field[2].SizeMax = 0.3;
Field[2].DistMin = 0.2;
Field[2].DistMax = 1.5;
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
