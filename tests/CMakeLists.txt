# SPDX-License-Identifier: MIT
# Catch2 tests, mirroring the modules.
include(Catch)
add_library(gouge_test_main STATIC test_main.cpp)
target_link_libraries(gouge_test_main PUBLIC Catch2::Catch2)
target_compile_features(gouge_test_main PUBLIC cxx_std_20)

add_subdirectory(friction)
add_subdirectory(analysis)
add_subdirectory(install)
add_subdirectory(slider)
add_subdirectory(dem)
add_subdirectory(experiments)
add_subdirectory(lammps)
if(GOUGE_BUILD_CLI)
  add_subdirectory(cli)  # end-to-end tests of the gouge executable
endif()
