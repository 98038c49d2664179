# SPDX-License-Identifier: MIT
# The `gouge` executable: thin subcommands over the libraries (one file per subcommand).
include(GNUInstallDirs)
add_library(gouge_cli_support STATIC config.cpp output.cpp)  # internal to the executable, never installed
target_compile_features(gouge_cli_support PUBLIC cxx_std_20)
target_include_directories(gouge_cli_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(gouge_cli_support PUBLIC toml11::toml11 nlohmann_json::nlohmann_json CLI11::CLI11 PRIVATE gouge_warnings)
add_dependencies(gouge_cli_support gouge_version_header)

add_executable(gouge
  main.cpp show_cmd.cpp
  fit_cmd.cpp
  slider_cmd.cpp slider_scene.cpp slider_scan_cmd.cpp slider_params.cpp slider_vstep.cpp bench_cmd.cpp
  dem_cmd.cpp dem_scene.cpp dem_output.cpp
  dem_step_cmd.cpp dem_sweep_cmd.cpp dem_campaign_cmd.cpp fit_campaign.cpp lammps_cmd.cpp)
target_link_libraries(gouge PRIVATE gouge_cli_support gouge::analysis gouge::slider gouge_bench_slider gouge::dem
                                    gouge::experiments gouge::lammps gouge_warnings)
# plotting scripts: PREFIX/DATADIR/gouge/examples beside an installed gouge, else this source tree (scripts.hpp)
target_compile_definitions(gouge PRIVATE GOUGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                         GOUGE_INSTALL_DATADIR="${CMAKE_INSTALL_DATADIR}")
