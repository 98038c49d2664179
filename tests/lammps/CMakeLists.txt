# SPDX-License-Identifier: MIT
# gouge::lammps: deck and data-file round trips on a tiny scene, the step deck's schedule against
# gouge::experiments', the table and log readers and the import. None needs LAMMPS (tests/cli/lammps_*.sh run it).
add_executable(test_lammps test_data_file.cpp test_deck.cpp test_readers.cpp)
target_include_directories(test_lammps PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../experiments)  # tiny_layer.hpp
target_link_libraries(test_lammps PRIVATE gouge::lammps gouge::friction gouge_test_main gouge_warnings)
catch_discover_tests(test_lammps TEST_PREFIX "lammps: " PROPERTIES LABELS fast)
target_sources(test_lammps PRIVATE test_readme.cpp)  # the README of a deck directory
