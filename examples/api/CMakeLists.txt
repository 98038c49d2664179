# SPDX-License-Identifier: MIT
# API examples: each a main() that checks its own answer (exit 1 on a wrong one), run by CTest in a quick mode.
# They use only the public headers and the exported target names, so this directory also builds on its own
# against an installed gouge:  cmake -S examples/api -B B -DCMAKE_PREFIX_PATH=PREFIX  (install.examples does).
cmake_minimum_required(VERSION 3.25)
if(NOT DEFINED PROJECT_NAME)
  project(gouge_api_examples LANGUAGES CXX)
  find_package(gouge 0.1 REQUIRED)
  enable_testing()
endif()

set(_examples new_law=gouge::slider analytic_vs_cvode=gouge::slider physical_units=gouge::friction
              fit_step=gouge::analysis dc_vs_slip=gouge::slider)
if(TARGET gouge::dem)
  list(APPEND _examples dem_observer=gouge::experiments)
endif()
if(TARGET gouge::lammps)
  list(APPEND _examples lammps_step=gouge::lammps)
endif()
foreach(entry IN LISTS _examples)
  string(REPLACE "=" ";" pair "${entry}")
  list(GET pair 0 name)
  list(GET pair 1 lib)
  add_executable(example_${name} ${name}.cpp)
  target_compile_features(example_${name} PRIVATE cxx_std_20)
  target_link_libraries(example_${name} PRIVATE ${lib} gouge::friction)
  if(TARGET gouge_warnings)
    target_link_libraries(example_${name} PRIVATE gouge_warnings)
  endif()
  add_test(NAME example.api.${name} COMMAND example_${name} --quick)
  set_tests_properties(example.api.${name} PROPERTIES LABELS "examples" TIMEOUT 300
                       FAIL_REGULAR_EXPRESSION "WRONG ANSWER")
endforeach()
