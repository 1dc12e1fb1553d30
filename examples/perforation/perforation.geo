// Perforation scenario of Clayton's Sec. 5.1, half model (symmetry plane z = 0):
// SAC-7 concrete plate 25.4 x 102 x 102 mm, tungsten-alloy sphere of 7.94 mm diameter moving along +x.
// The plate mesh is graded from h_fine within r_fine of the impact axis (through the plate) to h_coarse at
// the edges (the paper's "reduced gradually with increasing distance from the location of impact").
// Sizes are set from the command line; the three meshes of the example (in.perforation):
//   small  (~6.4k, default):       gmsh -3 perforation.geo
//   coarse (~99k, paper 102 144):  gmsh -3 -setnumber h_fine 0.0009 -setnumber h_coarse 0.005 ...
//   fine   (~240k, paper 244 512): gmsh -3 -setnumber h_fine 0.00065 -setnumber h_coarse 0.004 ...
//   axis   (~27k, fine near the axis only): ... -setnumber h_fine 0.0009 -setnumber r_fine 0.006 -setnumber h_coarse 0.008
// (examples/perforation/make_meshes.sh writes all three).
SetFactory("OpenCASCADE");

DefineConstant[ h_fine = 0.0025, h_coarse = 0.01, h_sphere = 0, r_fine = 0.015, gap = 0.0005 ];
If (h_sphere <= 0)
  h_sphere = h_fine;
EndIf

t = 0.0254;      // plate thickness (m)
w = 0.102;       // plate width and height (m)
r = 0.00794 / 2; // sphere radius (m)

Box(1) = {0, -w / 2, 0, t, w, w / 2};                  // target, z >= 0 half
Sphere(2) = {-r - gap, 0, 0, r};
Box(3) = {-2 * r - gap - 1e-3, -r - 1e-3, 0, 2 * r + 2e-3, 2 * r + 2e-3, r + 1e-3};
BooleanIntersection(4) = { Volume{2}; Delete; }{ Volume{3}; Delete; };   // projectile, z >= 0 half

Physical Volume("target") = {1};
Physical Volume("projectile") = {4};
eps = 1e-6;
impact_point = newp;
Point(impact_point) = {0, 0, 0};
Physical Surface("symmetry") = Surface In BoundingBox{-1, -1, -eps, 1, 1, eps};
Physical Surface("impact_face") = Surface In BoundingBox{-eps, -w, -eps, eps, w, w};
Physical Surface("exit_face") = Surface In BoundingBox{t - eps, -w, -eps, t + eps, w, w};

// graded target mesh: fine near the axis through the plate, coarse at the edges
exit_point = newp;
Point(exit_point) = {t, 0, 0};
axis = newl;
Line(axis) = {impact_point, exit_point};
Field[1] = Distance;
Field[1].CurvesList = {axis};
Field[1].NumPointsPerCurve = 50;
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = h_fine;
Field[2].SizeMax = h_coarse;
Field[2].DistMin = r_fine;
Field[2].DistMax = w / 2;
Field[3] = Ball;                        // the projectile at its own size
Field[3].Radius = r * 1.05;
Field[3].XCenter = -r - gap;
Field[3].YCenter = 0;
Field[3].ZCenter = 0;
Field[3].VIn = h_sphere;
Field[3].VOut = h_coarse;
Field[4] = Min;
Field[4].FieldsList = {2, 3};
Background Field = 4;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.MshFileVersion = 4.1;
