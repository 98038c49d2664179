# SPDX-License-Identifier: MIT
add_executable(test_experiments test_velocity_step.cpp test_record_from_steps.cpp test_step_schedule.cpp
                                test_steady_shear.cpp test_observers.cpp test_layer_steps.cpp)
target_link_libraries(test_experiments PRIVATE gouge::experiments gouge::friction gouge_test_main gouge_warnings)
catch_discover_tests(test_experiments TEST_PREFIX "experiments: " PROPERTIES LABELS fast)
