# SPDX-License-Identifier: MIT
# End-to-end tests of the gouge executable, one CMake fragment per subcommand family.

# gouge_cli_scripts(<family> NAMES name... LABELS label... [TIMEOUT s] [ARGS arg...] [PROPERTIES prop value...]):
# for each name the test cli.<family>.<name>, `bash <family>_<name>.sh GOUGE WORK SOURCE [arg...]` with WORK the
# folder <family>_<name> of this build directory, CI=1 in its environment, the labels and a timeout (300 s unless
# given).
function(gouge_cli_scripts family)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "TIMEOUT" "NAMES;LABELS;ARGS;PROPERTIES")
  if(NOT arg_TIMEOUT)
    set(arg_TIMEOUT 300)
  endif()
  foreach(name IN LISTS arg_NAMES)
    add_test(NAME cli.${family}.${name}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${family}_${name}.sh $<TARGET_FILE:gouge>
                     ${CMAKE_CURRENT_BINARY_DIR}/${family}_${name} ${PROJECT_SOURCE_DIR} ${arg_ARGS})
    set_tests_properties(cli.${family}.${name} PROPERTIES LABELS "${arg_LABELS}" TIMEOUT ${arg_TIMEOUT}
                         ENVIRONMENT "CI=1" ${arg_PROPERTIES})
  endforeach()
endfunction()

foreach(part slider dem experiments lammps fit bench errors)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake)
endforeach()
