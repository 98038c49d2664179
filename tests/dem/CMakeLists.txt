# SPDX-License-Identifier: MIT
# Physics tests of gouge::dem: hand-placed spheres against analytic numbers, then small whole runs.
add_executable(test_dem
  test_contact.cpp
  test_pair_kernels.cpp
  test_integrator.cpp
  test_checkpoint.cpp
  test_box.cpp
  test_simulation.cpp
)
target_link_libraries(test_dem PRIVATE gouge::dem gouge::experiments gouge_test_main ZLIB::ZLIB)
# test_pair_kernels and test_integrator call the engine's internal kernel variants and block passes (dem/src/);
# the references are compiled as the engine is (no FMA contraction), so that the comparison is bit for bit.
target_include_directories(test_dem PRIVATE ${PROJECT_SOURCE_DIR}/dem/src)
target_compile_options(test_dem PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>)
if(TARGET gouge_warnings)
  target_link_libraries(test_dem PRIVATE gouge_warnings)
endif()
include(Catch)
catch_discover_tests(test_dem PROPERTIES LABELS fast)
# Same reason as in dem/CMakeLists.txt: the tests instantiate the inline Eigen kernels too, and the linker
# may keep the test's copies for the engine's hot loop, so the tests are compiled with -O1 in Debug as well.
target_compile_options(test_dem PRIVATE $<$<CONFIG:Debug>:-O1>)
