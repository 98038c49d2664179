# SPDX-License-Identifier: MIT
# Benchmarks and peer comparisons. Programs to run by hand; not part of CTest (no timed tests).
if(TARGET gouge_dem)
  # dem_bench: prepares a shared packing (gouge checkpoint + LAMMPS data file) and shears it with gouge,
  # timing the shear loop only. Driven by bench/dem_vs_lammps/run.
  add_executable(dem_bench dem_vs_lammps/dem_bench.cpp)
  target_link_libraries(dem_bench PRIVATE gouge::dem)
  if(TARGET gouge_warnings)
    target_link_libraries(dem_bench PRIVATE gouge_warnings)
  endif()
endif()

# team_wait_stress: the engine's point-to-point waits (dem/src/parallel/team.hpp) under a two-thread ping-pong, with a
# watchdog for lost wake-ups (bench/team_wait/stress.cpp). Standard library only.
add_executable(team_wait_stress team_wait/stress.cpp)
target_link_libraries(team_wait_stress PRIVATE Threads::Threads)
target_compile_features(team_wait_stress PRIVATE cxx_std_20)
if(TARGET gouge_warnings)
  target_link_libraries(team_wait_stress PRIVATE gouge_warnings)
endif()
