// The bar of constant/solids as a gmsh geometry: its section in the x-y
// plane, extruded across the 2D slab (z from -0.1 to 0.12 covers the mesh's
// 0 to 0.02). Allrun-style use:
//     gmsh -2 bar.geo -format stl -o constant/triSurface/bar.stl
z0 = -0.1;
dz = 0.22;
Point(1) = {0.513, 0, z0};
Point(2) = {1.713, 0.0637, z0};
Point(3) = {2.013, 0.0637, z0};
Point(4) = {2.331, 0, z0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};
Extrude {0, 0, dz} { Surface{1}; }
