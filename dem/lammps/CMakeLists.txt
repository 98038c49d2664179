# SPDX-License-Identifier: MIT
# gouge::lammps — a scene as a LAMMPS deck and data file (for layers too large for one machine: LAMMPS
# decomposes the domain over MPI ranks), and LAMMPS's output (tables, log) read back into gouge::experiments'
# records. Reads and writes streams and strings only; gouge::io (lammps_export.hpp) opens the files.
add_library(gouge_lammps
  src/data_file.cpp
  src/deck.cpp
  src/table.cpp
  src/log.cpp
  src/import.cpp
  src/readme.cpp
)
add_library(gouge::lammps ALIAS gouge_lammps)
target_compile_features(gouge_lammps PUBLIC cxx_std_20)
target_include_directories(gouge_lammps PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(gouge_lammps PUBLIC gouge::experiments gouge::dem PRIVATE $<BUILD_INTERFACE:gouge_warnings>)
