// Beji & Battjes (1993) bar in the x-z plane: 1:20 up from x = 6 m to the
// crest 0.3 m high at 12 m, crest to 14 m, 1:10 down to 17 m. The section
// reaches 1 cm below the floor (no face of the bar on the mesh's wall), its
// slopes carried on down to it (toes 0.2 m before 6 m and 0.1 m beyond
// 17 m, so that they cross the floor at 6 and 17 m), and is extruded in y
// across the 2D mesh's slab (0 to 0.02 m).
//     gmsh -2 bar.geo -format vtk -o constant/triSurface/bar.vtk
y0 = -0.1;
dy = 0.22;
Point(1) = {5.8, y0, -0.01};
Point(2) = {12, y0, 0.3};
Point(3) = {14, y0, 0.3};
Point(4) = {17.1, y0, -0.01};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Extrude {0, dy, 0} { Surface{1}; }
