# The crushable package: a LAMMPS-free core library and the plugin of thin LAMMPS styles over it.

# ---- core: physics and mesh reading, C++17 + Eigen, no LAMMPS, no MPI ----
# every source of core/ (a new material model's files join without an edit here, doc/materials.md)
file(GLOB CRUSHABLE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_library(crushable_core STATIC ${CRUSHABLE_CORE_SOURCES})
target_include_directories(crushable_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(ZLIB REQUIRED)    # compressed ParaView frames (core/vtu_writer.cpp)
target_link_libraries(crushable_core PUBLIC Eigen3::Eigen PRIVATE ZLIB::ZLIB)
set_target_properties(crushable_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(crushable_core PRIVATE -Wall -Wextra -Wpedantic)
crushable_sanitize(crushable_core)
# The vector lanes of the batched material updates (core/vector_lanes.h) are xsimd code; on x86-64
# each model's *_avx2.cpp copy is built with AVX2+FMA beside the baseline one and chosen at run
# time on CPUs that have those instructions (headers only: Debian's CMake target of xsimd also asks
# to link xtl, which the lanes do not use)
find_path(XSIMD_INCLUDE_DIR xsimd/xsimd.hpp)
if(NOT XSIMD_INCLUDE_DIR)
  message(FATAL_ERROR "xsimd headers not found: install Debian's libxsimd-dev (scripts/crushable setup does)")
endif()
target_include_directories(crushable_core PRIVATE ${XSIMD_INCLUDE_DIR})
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag("-mavx2 -mfma" CRUSHABLE_COMPILER_HAS_AVX2)
if(CRUSHABLE_COMPILER_HAS_AVX2 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  file(GLOB CRUSHABLE_AVX2_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*_avx2.cpp)
  set_source_files_properties(${CRUSHABLE_AVX2_SOURCES} PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma;-ffp-contract=off")
  target_compile_definitions(crushable_core PRIVATE CRUSHABLE_LANES_AVX2)
endif()

# ---- the material-point driver (doc/materials.md) ----
add_executable(crushable-material-point tools/crushable_material_point.cpp)
target_link_libraries(crushable-material-point PRIVATE crushable_core)
set_target_properties(crushable-material-point PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
crushable_sanitize(crushable-material-point)

# ---- plugin: LAMMPS styles, loaded by 'plugin load' or from LAMMPS_PLUGIN_PATH ----
# The plugin links the liblammps target only for its include paths, defines (LAMMPS_SMALLBIG ...),
# MPI and OpenMP flags; at run time the symbols come from the host lmp, which is that same library.
add_library(crushableplugin MODULE
  crushable_plugin.cpp
  compute_crushable_crater.cpp
  compute_crushable_energy.cpp
  compute_crushable_fragments.cpp
  compute_crushable_fragments_atom.cpp
  crushable_mesh_arrays.cpp
  crushable_neighbour_lists.cpp
  crushable_surface_lists.cpp
  crushable_read_mesh.cpp
  fix_crushable_fragments_output.cpp
  fix_crushable_tet.cpp
  fix_crushable_tet_elements.cpp
  fix_crushable_tet_energy_guard.cpp
  fix_crushable_tet_erosion.cpp
  fix_crushable_tet_particles.cpp
  fix_crushable_vtk.cpp
  pair_crushable_contact.cpp
  pair_crushable_sph.cpp
)
target_link_libraries(crushableplugin PRIVATE crushable_core lammps)
target_compile_options(crushableplugin PRIVATE -Wall -Wextra)
crushable_sanitize(crushableplugin)
set_target_properties(crushableplugin PROPERTIES
  PREFIX ""
  SUFFIX ".so"
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins)
