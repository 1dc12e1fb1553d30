// A tungsten-alloy sphere (radius 2.5 mm) just in front of a thin SAC-7 concrete plate
// (4 x 24 x 24 mm): contact, erosion and particles (examples/thin_plate, tests/lammps).
SetFactory("OpenCASCADE");
DefineConstant[ h_fine = 0.0008, h_coarse = 0.003, h_ball = 0.0008, gap = 0.0002, r = 0.0025, t = 0.004, w = 0.024 ];

Box(1) = {0, -w / 2, -w / 2, t, w, w};
Sphere(2) = {-r - gap, 0, 0, r};
Physical Volume("plate") = {1};
Physical Volume("ball") = {2};

impact = newp;
Point(impact) = {0, 0, 0};
Field[1] = Distance;
Field[1].PointsList = {impact};
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = h_fine;
Field[2].SizeMax = h_coarse;
Field[2].DistMin = 2 * r;
Field[2].DistMax = w / 2;
Field[3] = Ball;
Field[3].Radius = 1.05 * r;
Field[3].XCenter = -r - gap;
Field[3].VIn = h_ball;
Field[3].VOut = h_coarse;
Field[4] = Min;
Field[4].FieldsList = {2, 3};
Background Field = 4;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.MshFileVersion = 4.1;
