# SPDX-License-Identifier: MIT
# Catch2 tests, mirroring the modules.
include(Catch)
add_library(gouge_test_main STATIC test_main.cpp)
target_link_libraries(gouge_test_main PUBLIC Catch2::Catch2)
target_compile_features(gouge_test_main PUBLIC cxx_std_20)

add_subdirectory(friction)
add_subdirectory(analysis)
add_subdirectory(install)
foreach(module slider dem experiments lammps cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
