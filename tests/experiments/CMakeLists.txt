# SPDX-License-Identifier: MIT
add_executable(test_experiments test_velocity_step.cpp test_record_from_steps.cpp test_step_schedule.cpp
                                test_steady_shear.cpp test_observers.cpp test_layer_steps.cpp
                                test_step_run.cpp test_sweep.cpp test_campaign_runner.cpp test_shear_run.cpp
                                test_branch_origins.cpp)
target_link_libraries(test_experiments PRIVATE gouge::experiments gouge::friction gouge_test_main gouge_warnings)
catch_discover_tests(test_experiments TEST_PREFIX "experiments: " PROPERTIES LABELS fast)
# The randomized corruption test of the run checkpoints: its own executable, labelled for the sanitizer stage
# (ctest -L sanitize).
add_executable(test_shear_run_corruption test_shear_run_corruption.cpp)
target_link_libraries(test_shear_run_corruption PRIVATE gouge::experiments gouge_test_main gouge_warnings)
catch_discover_tests(test_shear_run_corruption TEST_PREFIX "experiments: " PROPERTIES LABELS "sanitize")
