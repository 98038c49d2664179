# SPDX-License-Identifier: MIT
add_executable(test_slider test_analytic.cpp test_methods.cpp test_energy.cpp test_errors.cpp test_spring_block.cpp test_extremes.cpp test_cycles.cpp test_rate_state_block.cpp test_evolution_laws.cpp test_quasi_static.cpp test_scan.cpp)
target_link_libraries(test_slider PRIVATE gouge::slider gouge_test_main gouge_warnings)
catch_discover_tests(test_slider TEST_PREFIX "slider: " PROPERTIES LABELS fast)

# Prints the figures quoted in docs/slider.md (analytic vs CVODE errors, the Fig. 4 case, the I_eps study).
add_executable(slider_figures slider_figures.cpp)
target_link_libraries(slider_figures PRIVATE gouge::slider gouge_warnings)

# A steady law without validate_law must be a compile error that says so (spring_block.hpp's static_assert):
# the test builds a file that must not compile and looks for the message.
add_library(slider_law_without_validate OBJECT EXCLUDE_FROM_ALL law_without_validate.cpp)
target_link_libraries(slider_law_without_validate PRIVATE gouge::slider)
add_test(NAME "slider: a law without validate_law is a compile error naming it"
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target slider_law_without_validate)
set_tests_properties("slider: a law without validate_law is a compile error naming it" PROPERTIES
                     PASS_REGULAR_EXPRESSION "no validate_law\\(const Law&\\) found")
target_sources(test_slider PRIVATE test_any_block.cpp)
