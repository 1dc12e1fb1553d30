# Test suites: tests/core links only the core library; tests/lammps drives LAMMPS in-process with
# the plugin loaded, serially and on 2 MPI ranks.
find_package(GTest REQUIRED)
find_program(GMSH_PROGRAM gmsh REQUIRED)
# Debian's python3 has numpy, matplotlib and vtk (the set-up installs them); prefer it to any other
find_program(CRUSHABLE_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(CRUSHABLE_PYTHON NAMES python3 REQUIRED)

set(TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(TEST_BINARY_DATA ${CMAKE_CURRENT_BINARY_DIR}/data)
file(MAKE_DIRECTORY ${TEST_BINARY_DATA})

# Meshes written by the installed gmsh at test time: proves the reader reads what Gmsh 4 writes.
add_test(NAME gmsh_meshes
         COMMAND ${GMSH_PROGRAM} -3 ${TEST_DATA}/box.geo -o ${TEST_BINARY_DATA}/box.msh -v 2)
add_test(NAME gmsh_bar
         COMMAND ${GMSH_PROGRAM} -3 ${TEST_DATA}/bar.geo -o ${TEST_BINARY_DATA}/bar.msh -v 2)
# contact: the sphere starts 50 um above the plate
add_test(NAME gmsh_sphere_on_plate
         COMMAND ${GMSH_PROGRAM} -3 -setnumber gap 0.00005 ${TEST_DATA}/sphere_on_plate.geo
                 -o ${TEST_BINARY_DATA}/sphere_on_plate.msh -v 2)
add_test(NAME gmsh_projectile_plate
         COMMAND ${GMSH_PROGRAM} -3 ${PROJECT_SOURCE_DIR}/examples/thin_plate/thin_plate.geo
                 -o ${TEST_BINARY_DATA}/projectile_plate.msh -v 2)
add_test(NAME gmsh_cube COMMAND ${GMSH_PROGRAM} -3 ${TEST_DATA}/cube.geo -o ${TEST_BINARY_DATA}/cube.msh -v 2)
add_test(NAME gmsh_cube_coarse COMMAND ${GMSH_PROGRAM} -3 -setnumber h 0.003 ${TEST_DATA}/cube.geo
                                       -o ${TEST_BINARY_DATA}/cube_coarse.msh -v 2)
set_tests_properties(gmsh_meshes gmsh_bar gmsh_sphere_on_plate gmsh_projectile_plate gmsh_cube gmsh_cube_coarse PROPERTIES
                     FIXTURES_SETUP gmsh_meshes)

function(crushable_test_defs target)
  target_compile_definitions(${target} PRIVATE
    CRUSHABLE_TEST_DATA="${TEST_DATA}" CRUSHABLE_TEST_BINARY_DATA="${TEST_BINARY_DATA}"
    CRUSHABLE_POTENTIALS="${PROJECT_SOURCE_DIR}/potentials" CRUSHABLE_DOC="${PROJECT_SOURCE_DIR}/doc")
endfunction()

# ---- core ----
# every test of tests/core/
file(GLOB CRUSHABLE_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_executable(test_core ${CRUSHABLE_CORE_TESTS})
target_link_libraries(test_core PRIVATE crushable_core GTest::gmock GTest::gtest GTest::gtest_main)
crushable_test_defs(test_core)
crushable_sanitize(test_core)
add_test(NAME core COMMAND test_core)
set_tests_properties(core PROPERTIES FIXTURES_REQUIRED gmsh_meshes)

# ---- LAMMPS in-process ----
add_executable(test_lammps
  lammps/lammps_test_main.cpp
  lammps/test_fix_tet.cpp
  lammps/test_fix_tet_plasticity.cpp
  lammps/test_contact_erosion.cpp
  lammps/test_decomposition.cpp
  lammps/test_fragments.cpp
  lammps/test_read_mesh.cpp
  lammps/test_restart_materials.cpp
  ${PROJECT_SOURCE_DIR}/src/PKG-CRUSHABLE/crushable_mesh_arrays.cpp    # to inspect the mesh arrays
)
target_include_directories(test_lammps PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/lammps
                           ${PROJECT_SOURCE_DIR}/src/PKG-CRUSHABLE)
target_link_libraries(test_lammps PRIVATE lammps crushable_core GTest::gmock GTest::gtest MPI::MPI_CXX)
target_compile_definitions(test_lammps PRIVATE CRUSHABLE_PLUGIN_FILE="$<TARGET_FILE:crushableplugin>"
                           CRUSHABLE_POTENTIALS="${PROJECT_SOURCE_DIR}/potentials")
crushable_test_defs(test_lammps)
crushable_sanitize(test_lammps)
add_dependencies(test_lammps crushableplugin)

set(MPI_ROOT_FLAGS "")
execute_process(COMMAND id -u OUTPUT_VARIABLE CRUSHABLE_UID OUTPUT_STRIP_TRAILING_WHITESPACE)
if(CRUSHABLE_UID STREQUAL "0")
  set(MPI_ROOT_FLAGS --allow-run-as-root)    # Open MPI refuses root without it
endif()

add_test(NAME lammps_serial COMMAND test_lammps)
add_test(NAME lammps_mpi2 COMMAND ${MPIEXEC_EXECUTABLE} ${MPI_ROOT_FLAGS} --oversubscribe
         ${MPIEXEC_NUMPROC_FLAG} 2 $<TARGET_FILE:test_lammps>)
# rank boundaries in two and three directions (2 x 2 x 1, 2 x 2 x 2) against one rank
foreach(n 4 8)
  add_test(NAME lammps_mpi${n} COMMAND ${MPIEXEC_EXECUTABLE} ${MPI_ROOT_FLAGS} --oversubscribe
           ${MPIEXEC_NUMPROC_FLAG} ${n} $<TARGET_FILE:test_lammps> --gtest_filter=Decomposition.*)
  set_tests_properties(lammps_mpi${n} PROPERTIES FIXTURES_REQUIRED gmsh_meshes
    ENVIRONMENT "OMP_NUM_THREADS=1;OMPI_MCA_rmaps_base_oversubscribe=1")
endforeach()
# the ParaView files the serial run writes, read back by VTK itself (python3-vtk9)
add_test(NAME vtu_readable_by_vtk
         COMMAND ${CRUSHABLE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_vtu.py
                 ${CMAKE_CURRENT_BINARY_DIR}/vtk_np1_10.vtu 2.0e-6)
set_tests_properties(vtu_readable_by_vtk PROPERTIES FIXTURES_REQUIRED lammps_outputs)
# the fragment post-processing tool against the in-run computes, on the serial run's records
add_test(NAME fragments_tool
         COMMAND ${CRUSHABLE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_fragments_tool.py
                 ${PROJECT_SOURCE_DIR}/scripts/crushable-fragments ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(fragments_tool PROPERTIES FIXTURES_REQUIRED lammps_outputs)
# node-on-face contact against Hertz at two contact meshes: the finer is no farther from Hertz
add_test(NAME contact_hertz_convergence
         COMMAND ${CRUSHABLE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/contact_hertz_convergence.py
                 ${CMAKE_BINARY_DIR}/bin/lmp ${GMSH_PROGRAM} ${TEST_DATA}/sphere_on_plate.geo
                 ${PROJECT_SOURCE_DIR}/bench/contact_hertz/in.hertz ${CMAKE_CURRENT_BINARY_DIR}/contact_hertz)
set_tests_properties(contact_hertz_convergence PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")
set_tests_properties(lammps_serial PROPERTIES FIXTURES_SETUP lammps_outputs)
set_tests_properties(lammps_serial lammps_mpi2 PROPERTIES
  FIXTURES_REQUIRED gmsh_meshes
  ENVIRONMENT "OMP_NUM_THREADS=1;OMPI_MCA_rmaps_base_oversubscribe=1")

# ---- examples through bin/lmp, serially and on 2 ranks: the plugin is found through
# LAMMPS_PLUGIN_PATH alone, and each input's own physics checks must hold ----
set(EXAMPLES ${PROJECT_SOURCE_DIR}/examples)
# crushable_example(NAME GEO INPUT MESH PASS_REGEX [lmp arguments...]): gmsh writes MESH from GEO,
# lmp runs INPUT on it
function(crushable_example name geo input mesh pass)
  add_test(NAME gmsh_${name} COMMAND ${GMSH_PROGRAM} -3 ${EXAMPLES}/${geo} -o ${TEST_BINARY_DATA}/${mesh} -v 2)
  set_tests_properties(gmsh_${name} PROPERTIES FIXTURES_SETUP mesh_${name})
  set(args -in ${EXAMPLES}/${input} -var mesh ${mesh} -log none -echo none ${ARGN})
  add_test(NAME example_${name}_serial COMMAND ${CMAKE_BINARY_DIR}/bin/lmp ${args}
           WORKING_DIRECTORY ${TEST_BINARY_DATA})
  add_test(NAME example_${name}_mpi2
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPI_ROOT_FLAGS} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 2
                   ${CMAKE_BINARY_DIR}/bin/lmp ${args}
           WORKING_DIRECTORY ${TEST_BINARY_DATA})
  set_tests_properties(example_${name}_serial example_${name}_mpi2 PROPERTIES
    FIXTURES_REQUIRED mesh_${name}
    ENVIRONMENT "OMP_NUM_THREADS=1"
    PASS_REGULAR_EXPRESSION "${pass}"
    FAIL_REGULAR_EXPRESSION "CHECK FAILED|ERROR")
endfunction()
crushable_example(perforation_mesh perforation/perforation.geo perforation/in.perforation_mesh
  perforation_small.msh
  "Loaded 1 plugins from.*crushable/read_mesh: [0-9]+ nodes.*target thickness 0.0254 m.*exit face at x = 0.0254 m")
# spall: the spall plane within 15 mm of 1D wave theory, no failure where the reflected tension has
# not arrived, and the energy balance below 1e-3 (in.spall)
crushable_example(spall spall/bar.geo spall/in.spall spall_bar.msh "spall: failed elements [1-9][0-9]*")
crushable_example(thin_plate thin_plate/thin_plate.geo thin_plate/in.thin_plate thin_plate.msh
                  "thin plate: sphere at [0-9]")
# the paper's perforation (Sec. 5.1) on the small mesh, until the sphere is through (45 us): it
# perforates, mass and momentum are conserved, the energy balance holds within 1%, the fragment
# fractions sum to one (in.perforation); the 150 us run is the example, not a test
crushable_example(perforation perforation/perforation.geo perforation/in.perforation perforation_run.msh
  "Table 3: V_R [0-9.]+ m/s.*energetic mass fractions in the bins: by mass 1.0000, by speed 1.0000"
  -var t_end 45 -var tag ci)
# the paper's impact crushing (Sec. 5.2) on the small mesh to 1 ms: the sphere slows down, mass and
# x-momentum are conserved, the energy balance holds within 1% (in.crushing); 5 ms is the example
crushable_example(crushing crushing/crushing.geo crushing/in.crushing crushing_run.msh
  "crushing ci at [0-9]+ us: .*sphere at [-0-9.]+ m/s.*Fig. 13 mass 2.0e-02 - 1.3e\\+00 kg: [0-9.]+"
  -var t_end 1000 -var tag ci)
# the same two scenes with the paper's damage law, eq. (21) (doc/damage_laws.md)
crushable_example(perforation_paper perforation/perforation.geo perforation/in.perforation perforation_run_paper.msh
  "Table 3: V_R [0-9.]+ m/s.*energetic mass fractions in the bins: by mass 1.0000, by speed 1.0000"
  -var t_end 45 -var tag ci -var concrete SAC7.crushable)
crushable_example(crushing_paper crushing/crushing.geo crushing/in.crushing crushing_run_paper.msh
  "crushing ci at [0-9]+ us: .*sphere at [-0-9.]+ m/s.*Fig. 13 mass 2.0e-02 - 1.3e\\+00 kg: [0-9.]+"
  -var t_end 1000 -var tag ci -var concrete SAC7.crushable)
# each damage law gives the small perforation's reference row to its printed digits (one rank,
# 150 us; log.reference.perforation_small.np1 for crack_band with oriented cracks and friction on
# closed cracks, the default),
# and the verdict lines say so: a change that moves any law's numbers shows here
# NAME TAG CONCRETE REGEX: the small perforation on one rank with the material file CONCRETE ("" for
# the input's default), its output matching REGEX
function(perforation_reference_row name tag concrete regex)
  set(material)
  if(concrete)
    set(material -var concrete ${concrete})
  endif()
  add_test(NAME ${name}
           COMMAND ${CMAKE_BINARY_DIR}/bin/lmp -in ${EXAMPLES}/perforation/in.perforation -var mesh perforation_run.msh
                   -var tag ${tag} ${material} -log none -echo none
           WORKING_DIRECTORY ${TEST_BINARY_DATA})
  set_tests_properties(${name} PROPERTIES
    FIXTURES_REQUIRED mesh_perforation
    ENVIRONMENT "OMP_NUM_THREADS=1"
    PASS_REGULAR_EXPRESSION "${regex}"
    FAIL_REGULAR_EXPRESSION "CHECK FAILED|ERROR")
endfunction()
perforation_reference_row(example_perforation_reference_row reference ""
  "Table 3: V_R 633\\.2 m/s \\| hole 22\\.8 mm \\| crater 56\\.5 mm \\| M_L 0\\.1720 kg \\| M 0\\.0455 kg.*result V_R: 633\\.2 m/s \\| experiment 854 \\| -25\\.9% \\| as known for the small mesh with.*\\[damage crack_band, cracks oriented, friction closed_cracks \\(633\\.2\\)\\].*result M_L: 0\\.172 kg .* as known for the small mesh with.*\\[damage crack_band, cracks oriented, friction closed_cracks \\(0\\.172\\)\\]")
perforation_reference_row(example_perforation_oriented_reference_row reference_oriented "SAC7_oriented_cracks.crushable"
  "Table 3: V_R 632\\.4 m/s \\| hole 23\\.7 mm \\| crater 57\\.6 mm \\| M_L 0\\.1748 kg \\| M 0\\.0463 kg.*result V_R: 632\\.4 m/s \\| experiment 854 \\| -26\\.0% \\| as known for the small mesh with.*\\[damage crack_band, cracks oriented \\(632\\.4\\)\\].*result M_L: 0\\.1748 kg .* as known for the small mesh with.*\\[damage crack_band, cracks oriented \\(0\\.175\\)\\]")
perforation_reference_row(example_perforation_isotropic_reference_row reference_isotropic "SAC7_crack_band.crushable"
  "Table 3: V_R 637\\.2 m/s \\| hole 29\\.5 mm \\| crater 90\\.2 mm \\| M_L 0\\.4265 kg \\| M 0\\.0523 kg.*result V_R: 637\\.2 m/s \\| experiment 854 \\| -25\\.4% \\| as known for the small mesh with \\[damage crack_band \\(637\\.2\\)\\].*result M_L: 0\\.4265 kg .* as known for the small mesh with \\[damage crack_band \\(0\\.427\\)\\]")
perforation_reference_row(example_perforation_paper_reference_row reference_paper "SAC7.crushable"
  "Table 3: V_R 625\\.9 m/s \\| hole 27\\.0 mm \\| crater 112\\.1 mm \\| M_L 0\\.6375 kg \\| M 0\\.0410 kg.*result V_R: 625\\.9 m/s \\| experiment 854 \\| -26\\.7% \\| as known for the small mesh with \\[damage paper \\(625\\.9\\)\\].*result M_L: 0\\.6375 kg .* as known for the small mesh with \\[damage paper \\(0\\.637\\)\\]")
# the Holmquist-Johnson-Cook model (doc/hjc_concrete.md) on the same scene
perforation_reference_row(example_perforation_hjc_reference_row reference_hjc "SAC7_hjc.crushable"
  "Table 3: V_R 604\\.1 m/s \\| hole 24\\.9 mm \\| crater 88\\.2 mm \\| M_L 0\\.4906 kg \\| M 0\\.0376 kg.*result V_R: 604\\.1 m/s \\| experiment 854 \\| -29\\.3% \\| as known for the small mesh with \\[model hjc_concrete \\(604\\.1\\)\\].*result M_L: 0\\.4906 kg .* as known for the small mesh with \\[model hjc_concrete \\(0\\.491\\)\\]")
# and the impact crushing with it to 1 ms on one rank: it runs, conserves mass and momentum, and the
# energy balance holds within 1% (in.crushing's checks)
add_test(NAME example_crushing_hjc
         COMMAND ${CMAKE_BINARY_DIR}/bin/lmp -in ${EXAMPLES}/crushing/in.crushing -var mesh crushing_run.msh
                 -var t_end 1000 -var tag ci_hjc -var concrete SAC7_hjc.crushable -log none -echo none
         WORKING_DIRECTORY ${TEST_BINARY_DATA})
set_tests_properties(example_crushing_hjc PROPERTIES
  FIXTURES_REQUIRED mesh_crushing
  ENVIRONMENT "OMP_NUM_THREADS=1"
  PASS_REGULAR_EXPRESSION "crushing ci_hjc at [0-9]+ us: .*sphere at [-0-9.]+ m/s.*Fig. 13 mass 2.0e-02 - 1.3e\\+00 kg: [0-9.]+"
  FAIL_REGULAR_EXPRESSION "CHECK FAILED|ERROR")


# Taylor test of 4340 steel at 208 m/s (Johnson and Cook 1983) on the 0.5 mm mesh: final length within
# 2% and impact-face diameter within 5% of the experiment, the cylinder off the wall, the energy
# balance below 5e-3 (volumetric nodal; in.taylor_bar, doc/taylor_bar.md)
crushable_example(taylor_bar taylor_bar/taylor_bar.geo taylor_bar/in.taylor_bar taylor_bar.msh
  "taylor: differences from the experiment: Lf [-0-9.]+%, Df [-0-9.]+%")
# NAME L0 RUN ARGS...: Johnson and Cook's Taylor test on a cylinder of length L0 (its own mesh), run by
# RUN (the lmp command, with mpirun for 2 ranks) with in.taylor_bar's ARGS: it runs to the end (failed
# elements convert) and the energy balance stays below 2e-3; Lf and Df are reported, not checked
function(taylor_test name length)
  add_test(NAME gmsh_taylor_bar_${name} COMMAND ${GMSH_PROGRAM} -3 ${EXAMPLES}/taylor_bar/taylor_bar.geo
           -setnumber L0 ${length} -o ${TEST_BINARY_DATA}/taylor_bar_${name}.msh -v 2)
  set_tests_properties(gmsh_taylor_bar_${name} PROPERTIES FIXTURES_SETUP mesh_taylor_bar_${name})
  add_test(NAME example_taylor_bar_${name}
           COMMAND ${ARGN} -in ${EXAMPLES}/taylor_bar/in.taylor_bar -var mesh taylor_bar_${name}.msh -var L0 ${length}
                   -var energy_bound 2.0e-3 -log none -echo none
           WORKING_DIRECTORY ${TEST_BINARY_DATA})
  set_tests_properties(example_taylor_bar_${name} PROPERTIES
    FIXTURES_REQUIRED mesh_taylor_bar_${name}
    ENVIRONMENT "OMP_NUM_THREADS=1"
    PASS_REGULAR_EXPRESSION "taylor: elements converted to particles \\(failed, flattened\\) [1-9][0-9]*, .*energy balance error"
    FAIL_REGULAR_EXPRESSION "ERROR|ENERGY CHECK FAILED")
endfunction()
# the third test, 343 m/s on an 8.1 mm cylinder, with fracture, on 2 ranks (its Lf, 13% short:
# doc/taylor_bar.md)
taylor_test(343_mpi2 0.0081
  ${MPIEXEC_EXECUTABLE} ${MPI_ROOT_FLAGS} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 2 ${CMAKE_BINARY_DIR}/bin/lmp
  -var v0 343 -var Lf_exp 6.54 -var Df_exp 12.00 -var Wf_exp 9.50 -var contact no)
# the second test, 282 m/s on a 12.7 mm cylinder, one rank, with the particles in contact with the
# cylinder: its foot's rim folds onto itself, and a particle between the sheets sees its nearest face
# jump across the fold; held at its energy (pair crushable/contact), the balance ends at 1.3e-3,
# without the hold at 0.19 (doc/taylor_bar.md)
taylor_test(282_contact_serial 0.0127 ${CMAKE_BINARY_DIR}/bin/lmp
  -var v0 282 -var Lf_exp 10.71 -var Df_exp 10.40 -var Wf_exp 8.70 -var contact yes)

# the template scene a user copies (examples/template, doc/template_scene.md) with its defaults, on
# 1 and 2 ranks (own file names, as they run side by side), then the post-processing it names, the
# fragment tool on the serial run's records (vtu_readable_by_vtk reads a binary frame with VTK)
add_test(NAME gmsh_template COMMAND ${GMSH_PROGRAM} -3 ${EXAMPLES}/template/scene.geo -o ${TEST_BINARY_DATA}/template_scene.msh -v 2)
set_tests_properties(gmsh_template PROPERTIES FIXTURES_SETUP mesh_template)
foreach(np 1 2)
  set(run ${CMAKE_BINARY_DIR}/bin/lmp)
  if(np EQUAL 2)
    set(run ${MPIEXEC_EXECUTABLE} ${MPI_ROOT_FLAGS} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 2 ${run})
  endif()
  add_test(NAME example_template_np${np}
           COMMAND ${run} -in ${EXAMPLES}/template/in.template -var mesh template_scene.msh -var tag template_np${np}
                   -log none -echo none
           WORKING_DIRECTORY ${TEST_BINARY_DATA})
  set_tests_properties(example_template_np${np} PROPERTIES
    FIXTURES_REQUIRED mesh_template
    ENVIRONMENT "OMP_NUM_THREADS=1"
    PASS_REGULAR_EXPRESSION "template: at 15\\.[0-9]+ us the projectile moves at [0-9.]+ m/s.*energy balance error"
    FAIL_REGULAR_EXPRESSION "CHECK FAILED|ERROR")
endforeach()
set_tests_properties(example_template_np1 PROPERTIES FIXTURES_SETUP template_outputs)
add_test(NAME template_post_processing
         COMMAND ${CRUSHABLE_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/crushable-fragments template_np1_fragments.csv
                 --types 5 --out template_np1 --no-plots
         WORKING_DIRECTORY ${TEST_BINARY_DATA})
set_tests_properties(template_post_processing PROPERTIES FIXTURES_REQUIRED template_outputs)
# the records: one every 2.5 us to 15 us (6), and one at the end of the run (15.06 us: the halt is
# checked every 10 steps, after the 15 us one); a change of the time steps that moves the end onto
# the 15 us record shows here as 6
set_tests_properties(template_post_processing PROPERTIES
  PASS_REGULAR_EXPRESSION "snapshot used: step [0-9]+, time 1\\.5[0-9]*e-05 s, [0-9]+ particle rows.*the last of 7 snapshots")

# ---- the material figures (doc/materials.md): the script runs, and compaction dissipates (27) ----
add_test(NAME material_figures
         COMMAND ${CRUSHABLE_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/plot_material_figures.py
                 $<TARGET_FILE:crushable-material-point> ${PROJECT_SOURCE_DIR}/potentials/SAC7.crushable
                 ${CMAKE_CURRENT_BINARY_DIR}/figures)
set_tests_properties(material_figures PROPERTIES
  PASS_REGULAR_EXPRESSION "smallest compaction dissipation ratio 0\\.[0-9]+")
# the single-point curves of the two damage laws (doc/damage_laws.md); the uniaxial-stress tensile
# strength at 1e-3 /s is T DIF = 4.0 MPa x 1.19 (Malvar and Ross)
add_test(NAME damage_law_figures
         COMMAND ${CRUSHABLE_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/plot_damage_laws.py
                 $<TARGET_FILE:crushable-material-point> ${PROJECT_SOURCE_DIR}/potentials
                 ${CMAKE_CURRENT_BINARY_DIR}/figures)
set_tests_properties(damage_law_figures PROPERTIES
  PASS_REGULAR_EXPRESSION "uniaxial_stress 1e-3/s: peak sigma11 4\\.7[0-9] MPa")

# the single-point curves of the HJC concrete beside Clayton's (doc/hjc_concrete.md); its unconfined
# compressive peak lies within 5% below the intact surface's root, 2.06 f_c = 99 MPa
add_test(NAME hjc_figures
         COMMAND ${CRUSHABLE_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/plot_hjc.py
                 $<TARGET_FILE:crushable-material-point> ${PROJECT_SOURCE_DIR}/potentials
                 ${CMAKE_CURRENT_BINARY_DIR}/figures)
set_tests_properties(hjc_figures PROPERTIES
  PASS_REGULAR_EXPRESSION "HJC unconfined compression 1e-3/s: peak 9[4-9]\\.[0-9] MPa")

# ---- fuzzing of the two readers (libFuzzer, ASan, UBSan), 15 s each; scripts/fuzz.sh N for longer ----
add_test(NAME fuzz_readers COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh 15)
set_tests_properties(fuzz_readers PROPERTIES TIMEOUT 600 ENVIRONMENT "CRUSHABLE_FUZZ_DIR=${CMAKE_BINARY_DIR}/fuzz")

# every keyword a style's parser accepts is on its doc page, and the page names none it does not
add_test(NAME doc_keywords COMMAND ${CRUSHABLE_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/check_doc_keywords.py ${PROJECT_SOURCE_DIR})
# every file of the repository a doc page names exists, and every example input it names runs in a ctest
add_test(NAME doc_inputs COMMAND ${CRUSHABLE_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/check_doc_inputs.py ${PROJECT_SOURCE_DIR})
