// A block 3 x 3 x 1.5 for a ball pressed into its face x3 = 0, meshed by
// gmsh into tetrahedra graded towards the first contact point (the origin).
// dualcontact meshes this file itself (Mesh file = meshes/tet_block.geo);
// `gmsh -3 tet_block.geo` shows the same mesh. The walkthrough is doc/gmsh.md.
SetFactory("OpenCASCADE");
Box(1) = {-1.5, -1.5, 0, 3, 3, 1.5};

// Physical tags: they become the boundary ids the scene names.
eps = 1e-6;
contact() = Surface In BoundingBox{-2, -2, -eps, 2, 2, eps};
fixed()   = Surface In BoundingBox{-2, -2, 1.5 - eps, 2, 2, 1.5 + eps};
Physical Surface(1) = {contact()};  // S_c: Contact boundary id = 1
Physical Surface(2) = {fixed()};    // S_u: Fixed boundary id = 2
Physical Volume(1)  = {1};          // the body: without it there are no cells

// Element size: 0.08 within 0.25 of the origin, growing to 0.5 at 1.5.
Point(100) = {0, 0, 0};
Field[1] = Distance;
Field[1].PointsList = {100};
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = 0.08;
Field[2].SizeMax = 0.5;
Field[2].DistMin = 0.25;
Field[2].DistMax = 1.5;
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
