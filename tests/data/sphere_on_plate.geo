// A steel sphere (radius 5 mm) a gap above a steel plate (30 x 30 x 8 mm), for the contact tests:
// meshed h_fine within fine_radius of the contact point, growing to h_coarse at 2 r.
// gmsh -3 -setnumber h_fine 0.0005 sphere_on_plate.geo
SetFactory("OpenCASCADE");
DefineConstant[ h_fine = 0.0006, h_coarse = 0.003, gap = 0.0003, r = 0.005, t = 0.008, w = 0.03,
                fine_radius = 0.002 ];

Box(1) = {-w / 2, -w / 2, -t, w, w, t};
Sphere(2) = {0, 0, r + gap, r};
Physical Volume("plate") = {1};
Physical Volume("ball") = {2};
eps = 1e-6;
Physical Surface("plate_bottom") = Surface In BoundingBox{-w, -w, -t - eps, w, w, -t + eps};

contact = newp;
Point(contact) = {0, 0, 0};
Field[1] = Distance;
Field[1].PointsList = {contact};
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = h_fine;
Field[2].SizeMax = h_coarse;
Field[2].DistMin = fine_radius;
Field[2].DistMax = 2 * r;
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.MshFileVersion = 4.1;
