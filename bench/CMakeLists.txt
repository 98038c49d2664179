# SPDX-License-Identifier: MIT
# Benchmarks and peer comparisons. Programs to run by hand; not part of CTest (no timed tests).

# The work-precision report of the spring-block solvers: a library (the report as text) that both the bench
# program slider_work_precision and `gouge bench slider` run.
add_library(gouge_bench_slider STATIC slider/work_precision.cpp)  # internal, never installed
target_include_directories(gouge_bench_slider PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/slider
                           PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(gouge_bench_slider PUBLIC gouge::slider PRIVATE gouge_warnings)
add_dependencies(gouge_bench_slider gouge_version_header)
if(NOT GOUGE_BUILD_BENCH)
  return()
endif()

#   cmake --build B --target bench_slider   the full report into B/bench_slider (< 5 min)
add_executable(slider_work_precision slider/main.cpp)
target_link_libraries(slider_work_precision PRIVATE gouge_bench_slider gouge_warnings)
target_compile_definitions(slider_work_precision PRIVATE GOUGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_custom_target(bench_slider COMMAND slider_work_precision --out ${CMAKE_BINARY_DIR}/bench_slider
                  DEPENDS slider_work_precision USES_TERMINAL COMMENT "slider work-precision report")

# dem_bench: prepares a shared packing (gouge checkpoint + LAMMPS data file) and shears it with gouge,
# timing the shear loop only. Driven by bench/dem_vs_lammps/run.
add_executable(dem_bench dem_vs_lammps/dem_bench.cpp)
target_link_libraries(dem_bench PRIVATE gouge::dem gouge::lammps gouge_warnings)

# team_wait_stress: the engine's point-to-point waits (dem/src/parallel/team.hpp) under a two-thread ping-pong, with a
# watchdog for lost wake-ups (bench/team_wait/stress.cpp). Standard library only.
add_executable(team_wait_stress team_wait/stress.cpp)
target_link_libraries(team_wait_stress PRIVATE Threads::Threads gouge_warnings)
target_compile_features(team_wait_stress PRIVATE cxx_std_20)
