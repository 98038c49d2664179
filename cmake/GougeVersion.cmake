# SPDX-License-Identifier: MIT
# Git revision, refreshed at every build (not only at configure) into gouge_version.hpp.
set(GOUGE_VERSION_HEADER ${CMAKE_BINARY_DIR}/generated/gouge_version.hpp)
add_custom_target(gouge_version_header
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${GOUGE_VERSION_HEADER}
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${GOUGE_VERSION_HEADER}
  COMMENT "Recording the git revision")
