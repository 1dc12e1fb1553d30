// A 40 mm SAC-7 cube of about 50k tetrahedra for the particle benchmark (bench/particles/run.sh).
SetFactory("OpenCASCADE");
DefineConstant[ h = 0.0019 ];
Box(1) = {0, 0, 0, 0.04, 0.04, 0.04};
Mesh.MeshSizeMax = h;
Mesh.MeshSizeMin = h;
Mesh.MshFileVersion = 4.1;
Physical Volume("cube") = {1};
