// Impact crushing of Clayton's Sec. 5.2: a SAC-7 concrete sphere, 150 mm in diameter, at 55 m/s
// normal to a 4340 steel plate 100 x 750 x 750 mm. Quarter model: the planes y = 0 and z = 0 are
// symmetry planes; the sphere moves along +x and touches the plate's face x = 0 after `gap`.
// The plate is graded from h_plate under the impact to h_edge at its edges.
// Sizes from the command line (make_meshes.sh writes the three meshes: h_sphere 12, 4.3, 3.2 mm
// give about 3.1k, 36k and 80k tetrahedra):
//   small (default), coarse and fine: -setnumber h_sphere ... -setnumber h_plate ...
SetFactory("OpenCASCADE");

DefineConstant[ h_sphere = 0.012, h_plate = 0, h_edge = 0.06, gap = 0.001 ];
If (h_plate <= 0)
  h_plate = 1.5 * h_sphere;
EndIf

t = 0.100;       // plate thickness (m)
w = 0.750;       // plate width and height (m)
R = 0.150 / 2;   // sphere radius (m)

Sphere(1) = {-R - gap, 0, 0, R};
Box(2) = {-2 * R - gap - 1e-3, 0, 0, 2 * R + 2e-3, R + 1e-3, R + 1e-3};
BooleanIntersection(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };    // the sphere's quarter y, z >= 0
Box(4) = {0, 0, 0, t, w / 2, w / 2};                                       // the plate's quarter

Physical Volume("sphere") = {3};
Physical Volume("plate") = {4};
eps = 1e-6;
Physical Surface("symmetry_y") = Surface In BoundingBox{-1, -eps, -1, 1, eps, 1};
Physical Surface("symmetry_z") = Surface In BoundingBox{-1, -1, -eps, 1, 1, eps};
Physical Surface("plate_face") = Surface In BoundingBox{-eps, -eps, -eps, eps, w, w};

// sizes: the sphere uniform; the plate fine within a sphere radius of the impact point
impact = newp;
Point(impact) = {0, 0, 0};
Field[1] = Distance;
Field[1].PointsList = {impact};
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = h_plate;
Field[2].SizeMax = h_edge;
Field[2].DistMin = R;
Field[2].DistMax = w / 2;
Field[3] = Ball;
Field[3].Radius = R * 1.02;
Field[3].XCenter = -R - gap;
Field[3].YCenter = 0;
Field[3].ZCenter = 0;
Field[3].VIn = h_sphere;
Field[3].VOut = h_edge;
Field[4] = Min;
Field[4].FieldsList = {2, 3};
Background Field = 4;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.MshFileVersion = 4.1;
