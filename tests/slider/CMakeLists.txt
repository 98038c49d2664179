# SPDX-License-Identifier: MIT
add_executable(test_slider test_analytic.cpp test_methods.cpp test_energy.cpp test_errors.cpp test_spring_block.cpp test_extremes.cpp test_cycles.cpp test_rate_state_block.cpp)
target_link_libraries(test_slider PRIVATE gouge::slider gouge_test_main gouge_warnings)
catch_discover_tests(test_slider TEST_PREFIX "slider: ")

# Prints the figures quoted in docs/slider.md (analytic vs CVODE errors, the Fig. 4 case, the I_eps study).
add_executable(slider_figures slider_figures.cpp)
target_link_libraries(slider_figures PRIVATE gouge::slider gouge_warnings)
