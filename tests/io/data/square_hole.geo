// A square [-2, 2]^2 with a circular hole of radius 0.5 at the origin: the outer boundary is the
// physical curve "farfield", the hole the physical curve "wall" (used by tests/io/test_gmsh.cpp:
// gmsh -1 gives the boundary mesh rebay reads as geometry, gmsh -2 a 2D mesh to read and convert).
h = 0.5;
Point(1) = {-2, -2, 0, h};
Point(2) = {2, -2, 0, h};
Point(3) = {2, 2, 0, h};
Point(4) = {-2, 2, 0, h};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Point(5) = {0, 0, 0, h};
Point(6) = {0.5, 0, 0, h / 4};
Point(7) = {0, 0.5, 0, h / 4};
Point(8) = {-0.5, 0, 0, h / 4};
Point(9) = {0, -0.5, 0, h / 4};
Circle(5) = {6, 5, 7};
Circle(6) = {7, 5, 8};
Circle(7) = {8, 5, 9};
Circle(8) = {9, 5, 6};
Curve Loop(1) = {1, 2, 3, 4};
Curve Loop(2) = {5, 6, 7, 8};
Plane Surface(1) = {1, 2};
Physical Curve("farfield") = {1, 2, 3, 4};
Physical Curve("wall") = {5, 6, 7, 8};
Physical Surface("fluid") = {1};
