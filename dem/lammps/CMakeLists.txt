# SPDX-License-Identifier: MIT
# gouge::lammps — a scene as a LAMMPS deck and data file (for layers too large for one machine: LAMMPS
# decomposes the domain over MPI ranks), and LAMMPS's output (tables, log) read back into gouge::experiments'
# records. Reads and writes streams and strings only; gouge::io (lammps_export.hpp) opens the files.
gouge_add_library(lammps SOURCES
  src/data_file.cpp
  src/deck.cpp
  src/table.cpp
  src/log.cpp
  src/import.cpp
  src/readme.cpp
  PUBLIC gouge::experiments gouge::dem
)
