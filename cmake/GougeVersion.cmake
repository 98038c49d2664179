# SPDX-License-Identifier: MIT
# Git revision, refreshed at every build (not only at configure) into gouge_version.hpp.
# A build from an exported tree (no .git) can name its revision with -DGOUGE_GIT_REVISION=<rev>.
set(GOUGE_GIT_REVISION "" CACHE STRING "Git revision to record when the source tree is not a git checkout")
set(GOUGE_VERSION_HEADER ${CMAKE_BINARY_DIR}/generated/gouge_version.hpp)
add_custom_target(gouge_version_header
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${GOUGE_VERSION_HEADER}
          -DVERSION=${PROJECT_VERSION} -DREV_OVERRIDE=${GOUGE_GIT_REVISION} -P ${CMAKE_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${GOUGE_VERSION_HEADER}
  COMMENT "Recording the git revision")
