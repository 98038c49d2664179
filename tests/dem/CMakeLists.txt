# SPDX-License-Identifier: MIT
# Physics tests of gouge::dem: hand-placed spheres against analytic numbers, then small whole runs.
add_executable(test_dem
  test_main.cpp
  test_contact.cpp
  test_box.cpp
  test_simulation.cpp
)
target_link_libraries(test_dem PRIVATE gouge::dem Catch2::Catch2)
if(TARGET gouge_warnings)
  target_link_libraries(test_dem PRIVATE gouge_warnings)
endif()
include(Catch)
catch_discover_tests(test_dem)
# Same reason as in dem/CMakeLists.txt: the tests instantiate the inline Eigen kernels too, and the linker
# may keep the test's copies for the engine's hot loop, so the tests are compiled with -O1 in Debug as well.
target_compile_options(test_dem PRIVATE $<$<CONFIG:Debug>:-O1>)
