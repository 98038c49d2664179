# SPDX-License-Identifier: MIT
# Catch2 tests, mirroring the modules.
include(Catch)
# Catch2's implementation (CATCH_CONFIG_MAIN) is compiled here once, without gouge_warnings: its regex code trips
# GCC 12's -Wmaybe-uninitialized under the sanitizers, and it is Catch2's code, not ours. The test files, which
# only include the declarations, keep every warning and -Werror. Every Catch2 test is labelled `fast` (CI runs
# that label under ASan + UBSan).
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
  add_subdirectory(io)  # gouge::io is built with the command line
endif()
if(GOUGE_BUILD_CLI)
  add_subdirectory(cli)  # end-to-end tests of the gouge executable
endif()

# `format`: the C++ sources follow .clang-format (cmake/check_format.cmake). Registered only where clang-format 14
# is found (Debian 12's package clang-format): another version formats some constructs differently.
find_program(GOUGE_CLANG_FORMAT NAMES clang-format-14 clang-format DOC "clang-format 14, for the test format")
if(GOUGE_CLANG_FORMAT)
  execute_process(COMMAND ${GOUGE_CLANG_FORMAT} --version OUTPUT_VARIABLE _gouge_clang_format_version ERROR_QUIET)
  if(_gouge_clang_format_version MATCHES "version 14\\.")
    find_package(Git QUIET)
    add_test(NAME format
             COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${GOUGE_CLANG_FORMAT} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                     -DGIT=${GIT_EXECUTABLE} -P ${PROJECT_SOURCE_DIR}/cmake/check_format.cmake)
    set_tests_properties(format PROPERTIES LABELS "format" TIMEOUT 300)
  endif()
endif()
