# Benchmarks (never run by ctest): speed of the material-point updates.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "Google Benchmark not found: bench/ is skipped (Debian: libbenchmark-dev)")
  return()
endif()
add_executable(bench_material_point bench_material_point.cpp)
target_link_libraries(bench_material_point PRIVATE crushable_core benchmark::benchmark)
target_compile_definitions(bench_material_point PRIVATE CRUSHABLE_POTENTIALS="${PROJECT_SOURCE_DIR}/potentials")
set_target_properties(bench_material_point PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
crushable_sanitize(bench_material_point)    # links the core, sanitized or not
