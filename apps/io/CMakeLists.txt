# SPDX-License-Identifier: MIT
# gouge::io — the files of gouge: scenes (TOML with --set overrides) read into the libraries' parameter structs,
# the JSON records and summaries, atomic output sets. The one layer whose job is files (the libraries read and
# write none); the command line and the Python module read a scene or a params.json through it.
gouge_add_library(io SOURCES
  src/config.cpp
  src/output.cpp
  src/params.cpp
  src/slider_scene.cpp
  src/dem_scene.cpp
  src/step_records.cpp
  src/campaign.cpp
  src/sweep.cpp
  src/fit_inputs.cpp
  src/lammps_export.cpp
  src/lammps_import.cpp
  src/scene_show.cpp
  src/appended_output.cpp
  src/run_progress.cpp
  src/slider_outputs.cpp
  src/slider_velocity_step.cpp
  src/step_run_outputs.cpp
  src/shear_run_outputs.cpp
  src/fit_sweep.cpp
  src/fit_layers.cpp
  src/sweep_run.cpp
  src/campaign_run.cpp
  PUBLIC gouge::experiments gouge::analysis gouge::dem gouge::slider gouge::friction nlohmann_json::nlohmann_json
  PRIVATE toml11::toml11
          gouge::lammps  # the LAMMPS deck directory (lammps_export.hpp)
)
target_include_directories(gouge_io PRIVATE $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>)  # gouge_version.hpp
add_dependencies(gouge_io gouge_version_header)
