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
