# SPDX-License-Identifier: MIT
# End-to-end tests of the gouge executable, one CMake fragment per subcommand family.
foreach(part slider dem experiments lammps fit bench errors)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake)
endforeach()
