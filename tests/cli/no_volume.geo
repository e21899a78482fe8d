// A body with physical surfaces but no Physical Volume: gmsh saves only the
// tagged surfaces, so the mesh has no 3d cells.
SetFactory("OpenCASCADE");
Box(1) = {-1, -1, 0, 2, 2, 1};
Physical Surface(1) = {5};
Physical Surface(2) = {6};
