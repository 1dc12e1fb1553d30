# crushable: Clayton's crushable-solid model as a LAMMPS plugin package.
#
# This top-level project builds, in one tree:
#   - LAMMPS 4 Feb 2025 itself, through its own cmake/ directory (source fetched and checksummed by
#     scripts/fetch_lammps.sh, never committed), with the packages the project relies on;
#   - crushable_core: the physics (materials, element kinematics, fragment theory, mesh reading),
#     plain C++17 + Eigen, no LAMMPS;
#   - crushableplugin.so: the LAMMPS plugin registering every crushable style;
#   - the GoogleTest suites under tests/.
cmake_minimum_required(VERSION 3.20)
project(crushable VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

set(LAMMPS_SOURCE_DIR "" CACHE PATH "Unpacked LAMMPS 4 Feb 2025 source tree (scripts/fetch_lammps.sh prints one)")
if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/cmake/CMakeLists.txt")
  message(FATAL_ERROR "LAMMPS_SOURCE_DIR='${LAMMPS_SOURCE_DIR}' is not a LAMMPS source tree. "
                      "Run scripts/crushable setup, or pass -DLAMMPS_SOURCE_DIR=$(scripts/fetch_lammps.sh)")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(MPI REQUIRED COMPONENTS CXX)

# ---- LAMMPS, configured the way the package needs it ------------------------------------------
function(crushable_force_option name value)
  set(${name} ${value} CACHE BOOL "set by crushable" FORCE)
endfunction()
crushable_force_option(BUILD_MPI ON)
crushable_force_option(BUILD_OMP ON)
crushable_force_option(BUILD_SHARED_LIBS ON)
crushable_force_option(PKG_PLUGIN ON)
crushable_force_option(PKG_MACHDYN ON)   # peer method (TLSPH) for the benchmarks
crushable_force_option(PKG_PERI ON)      # peer method (peridynamics) for the benchmarks
crushable_force_option(WITH_PNG ON)      # dump image
crushable_force_option(WITH_JPEG ON)
crushable_force_option(DOWNLOAD_EIGEN3 OFF)      # the machine has no network: use Debian's Eigen
crushable_force_option(DOWNLOAD_POTENTIALS OFF)
crushable_force_option(ENABLE_TESTING OFF)       # LAMMPS's own unit tests are not ours to run
set(LAMMPS_SIZES smallbig CACHE STRING "LAMMPS integer sizes" FORCE)
add_subdirectory(${LAMMPS_SOURCE_DIR}/cmake ${CMAKE_BINARY_DIR}/lammps-build)

# ---- sanitizers for the project's own code (scripts/sanitize.sh): LAMMPS itself stays as built ----
set(CRUSHABLE_SANITIZE "" CACHE STRING "Sanitizers for the core, plugin and tests, e.g. address,undefined")
function(crushable_sanitize target)
  if(CRUSHABLE_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=${CRUSHABLE_SANITIZE} -fno-sanitize-recover=all
                                             -fno-omit-frame-pointer -g)
    target_link_options(${target} PRIVATE -fsanitize=${CRUSHABLE_SANITIZE})
  endif()
endfunction()
# bin/lmp is not sanitized: with a sanitized plugin it loads the sanitizers' runtimes first
set(CRUSHABLE_LMP_ENV "")
if(CRUSHABLE_SANITIZE)
  set(runtimes "")
  foreach(lib asan ubsan)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=lib${lib}.so
                    OUTPUT_VARIABLE path OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND runtimes ${path})
  endforeach()
  list(JOIN runtimes ":" runtimes)
  set(CRUSHABLE_LMP_ENV "LD_PRELOAD=\"${runtimes}\"; export LD_PRELOAD")
endif()

# ---- the package --------------------------------------------------------------------------------
add_subdirectory(src/PKG-CRUSHABLE)

# ---- a ready lmp: bin/lmp finds the plugin (LAMMPS_PLUGIN_PATH) and the material files ----
set(CRUSHABLE_PLUGIN_DIR ${CMAKE_BINARY_DIR}/plugins)
set(CRUSHABLE_POTENTIALS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/potentials)
set(CRUSHABLE_LMP ${CMAKE_BINARY_DIR}/lmp)
configure_file(cmake/lmp-wrapper.sh.in ${CMAKE_BINARY_DIR}/bin/lmp @ONLY
               FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                                WORLD_READ WORLD_EXECUTE)

# ---- benchmarks (not run by ctest) ----
add_subdirectory(bench)

# ---- tests --------------------------------------------------------------------------------------
option(CRUSHABLE_TESTS "Build the crushable test suites" ON)
if(CRUSHABLE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
