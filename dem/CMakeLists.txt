# SPDX-License-Identifier: MIT
# The DEM module: the engine gouge::dem (Eigen and OpenMP; zlib privately for the checkpoints' checksum), and beside it what measures with it:
# gouge::analysis (fits, GSL) and gouge::experiments (velocity steps driven on the engine, fitted by analysis).
add_subdirectory(analysis)
add_subdirectory(experiments)
add_subdirectory(lammps)

gouge_add_library(dem SOURCES
  src/scene.cpp
  src/simulation.cpp
  src/step.cpp
  src/checkpoint.cpp
  src/particles.cpp
  src/insertion.cpp
  src/walls.cpp
  src/neighbour_list.cpp
  src/contact_store.cpp
  src/integrator.cpp
  src/pair/kernel.cpp
  src/parallel/schedule.cpp
  PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX
  PRIVATE ZLIB::ZLIB  # zlib's crc32: the checkpoints' checksum (src/checkpoint.cpp), never in a public header
)
target_include_directories(gouge_dem PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# GOUGE_DEM_CLONES (top level) selects the pair kernel's instruction-set clones (dem/src/isa.hpp).
target_compile_definitions(gouge_dem PRIVATE $<$<NOT:$<BOOL:${GOUGE_DEM_CLONES}>>:GOUGE_DEM_NO_CLONES>)
# Eigen at -O0 is ~100x slower than optimised code, which makes Debug runs of the physics tests take
# minutes. The engine's own sources are therefore compiled with -O1 in Debug (still -g, assertions on).
target_compile_options(gouge_dem PRIVATE $<$<CONFIG:Debug>:-O1>)
# sqrt without the errno branch (the engine never reads errno; results are bit-identical): -3 % instructions.
target_compile_options(gouge_dem PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-fno-math-errno>)
# No FMA contraction: the results must not depend on the instruction set a kernel clone is compiled for
# (src/pair/kernel.cpp; plain x86-64 has no FMA, so this changes nothing there).
target_compile_options(gouge_dem PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>)
# The engine never unmasks floating-point exceptions, so FP operations cannot trap. Telling GCC lets it turn the
# kernels' selects (`stick ? a * b : c / d`) into vector blends on AVX2 and SSE2 (with -ftrapping-math it
# vectorises them only with AVX-512 masks). Value-safe: no reassociation or other change of results.
target_compile_options(gouge_dem PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-fno-trapping-math>)
