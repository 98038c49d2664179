# SPDX-License-Identifier: MIT
add_executable(test_analysis test_fits.cpp test_relaxation.cpp test_jackknife.cpp test_scaling.cpp test_pipeline.cpp
                             test_sweep.cpp test_steady_law.cpp)
target_sources(test_analysis PRIVATE test_fit_outcomes.cpp)
target_link_libraries(test_analysis PRIVATE gouge::analysis gouge_test_main gouge_warnings)
catch_discover_tests(test_analysis TEST_PREFIX "analysis: " PROPERTIES LABELS fast)
