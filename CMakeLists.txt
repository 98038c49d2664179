# SPDX-License-Identifier: MIT
# gouge: friction of granular fault gouge (Hatano 2009) — top level: project, options, dependencies.
cmake_minimum_required(VERSION 3.25)
project(gouge VERSION 0.1.0 DESCRIPTION "Friction of granular fault gouge" LANGUAGES CXX)

option(GOUGE_WERROR "Treat compiler warnings as errors" OFF)
option(GOUGE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GOUGE_BUILD_TESTS "Build the Catch2 test suite (the CLI's tests only with GOUGE_BUILD_CLI)" ON)
option(GOUGE_BUILD_CLI "Build the gouge command line (needs CLI11, toml11 and nlohmann-json); OFF builds the libraries alone" ON)
option(GOUGE_BUILD_PYTHON "Build the Python module gouge (python/) when pybind11, numpy and the Python headers are found" ON)
option(GOUGE_BUILD_BENCH "Build the benchmark programs of bench/ (bench/slider, bench/dem_vs_lammps, bench/team_wait)" ON)
# The DEM pair kernel and the integrator's loops (dem/src/pair/kernel.cpp, dem/src/isa.hpp): with GCC on x86-64 ELF
# they are compiled in one clone per instruction set (AVX-512, AVX2, SSE2) and the widest the CPU has runs; the
# results are identical in every clone.
option(GOUGE_DEM_CLONES "DEM pair kernel in per-instruction-set clones (GCC, x86-64); OFF: the plain SSE2 loop" ON)
# Libraries (gouge::dem, gouge::analysis, gouge::experiments, gouge::lammps, gouge::slider, gouge::io) are static unless BUILD_SHARED_LIBS.

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.4 REQUIRED)
find_package(GSL 2.7 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
if(GOUGE_BUILD_CLI)
  find_package(toml11 3 REQUIRED)
  find_package(CLI11 2 REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
endif()
find_package(Python3 COMPONENTS Interpreter)
if(GOUGE_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
endif()

include(GougeWarnings)
include(GougeLibrary)
include(GougeVersion)

add_subdirectory(friction)
add_subdirectory(slider)
add_subdirectory(dem)
if(GOUGE_BUILD_CLI)
  add_subdirectory(apps/io)
  add_subdirectory(apps/gouge)
endif()
if(GOUGE_BUILD_BENCH OR GOUGE_BUILD_CLI)
  add_subdirectory(bench)  # the slider report's library serves `gouge bench slider` too
endif()

include(GougeInstall)

if(GOUGE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(examples/api)
endif()
if(GOUGE_BUILD_PYTHON)
  add_subdirectory(python)  # off, with the reason in the configure output, when a dependency is missing
endif()
add_subdirectory(docs)
