// A 20 mm cube meshed at size h, for the tests of the particles (pair crushable/sph).
SetFactory("OpenCASCADE");
DefineConstant[ h = 0.0015 ];
Box(1) = {0, 0, 0, 0.02, 0.02, 0.02};
Mesh.MeshSizeMax = h;
Mesh.MeshSizeMin = h;
Mesh.MshFileVersion = 4.1;
Physical Volume("cube") = {1};
