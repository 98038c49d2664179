# SPDX-License-Identifier: MIT
# The `gouge` executable: thin subcommands over the libraries (one file per subcommand).
include(GNUInstallDirs)
add_executable(gouge
  main.cpp errors.cpp options.cpp show_cmd.cpp
  fit_cmd.cpp
  slider_cmd.cpp slider_scan_cmd.cpp slider_vstep.cpp bench_cmd.cpp
  dem_cmd.cpp dem_output.cpp
  dem_step_cmd.cpp dem_sweep_cmd.cpp dem_campaign_cmd.cpp lammps_cmd.cpp)
target_link_libraries(gouge PRIVATE gouge::io CLI11::CLI11 toml11::toml11 gouge::analysis gouge::slider gouge_bench_slider gouge::dem
                                    gouge::experiments gouge::lammps gouge_warnings)
target_include_directories(gouge PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
add_dependencies(gouge gouge_version_header)
# plotting scripts: PREFIX/DATADIR/gouge/examples beside an installed gouge, else this source tree (scripts.hpp)
target_compile_definitions(gouge PRIVATE GOUGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                         GOUGE_INSTALL_DATADIR="${CMAKE_INSTALL_DATADIR}")
