# SPDX-License-Identifier: MIT
# gouge::io: scene reading (types, ranges, overrides, unknown keys), atomic outputs, the scene readers and codecs.
add_executable(test_io test_config.cpp test_output.cpp test_slider_scene.cpp test_dem_scene.cpp test_campaign.cpp test_sweep.cpp test_fit_inputs.cpp)
target_link_libraries(test_io PRIVATE gouge::io gouge_test_main gouge_warnings)
catch_discover_tests(test_io TEST_PREFIX "io: " PROPERTIES LABELS fast)
target_sources(test_io PRIVATE test_slider_outputs.cpp test_run_outputs.cpp)
