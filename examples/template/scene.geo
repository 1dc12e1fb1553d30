// The template scene: a spherical projectile in front of a plate target, both meshed with
// tetrahedra, refined where they meet. Copy this folder for a new problem and change the
// constants below (SI units, metres), e.g.
//   gmsh -3 scene.geo -setnumber r_p 0.004 -setnumber t 0.02 -o scene.msh
// The physical volume names become the LAMMPS groups (and the bodies) that in.template gives
// their materials: keep them, or rename them in both files.
SetFactory("OpenCASCADE");
DefineConstant[
  r_p = 0.0025,      // projectile radius
  gap = 0.0002,      // distance between projectile and target at the start
  t = 0.006,         // target thickness (along x)
  w = 0.03,          // target width and height (along y and z)
  h_impact = 0.0008, // element size near the impact point and in the projectile
  h_far = 0.004      // element size far from the impact
];

Box(1) = {0, -w / 2, -w / 2, t, w, w};
Sphere(2) = {-r_p - gap, 0, 0, r_p};
Physical Volume("target") = {1};
Physical Volume("projectile") = {2};

// element size: h_impact within 2 r_p of the impact point, growing to h_far at w / 2; h_impact in
// the projectile
impact = newp;
Point(impact) = {0, 0, 0};
Field[1] = Distance;
Field[1].PointsList = {impact};
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = h_impact;
Field[2].SizeMax = h_far;
Field[2].DistMin = 2 * r_p;
Field[2].DistMax = w / 2;
Field[3] = Ball;
Field[3].Radius = 1.05 * r_p;
Field[3].XCenter = -r_p - gap;
Field[3].VIn = h_impact;
Field[3].VOut = h_far;
Field[4] = Min;
Field[4].FieldsList = {2, 3};
Background Field = 4;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.Optimize = 1;
Mesh.MshFileVersion = 4.1;
