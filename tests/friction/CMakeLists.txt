# SPDX-License-Identifier: MIT
add_executable(test_friction test_steady.cpp test_granular.cpp test_rate_state.cpp test_evolution.cpp)
target_link_libraries(test_friction PRIVATE gouge::friction gouge_test_main gouge_warnings)
catch_discover_tests(test_friction TEST_PREFIX "friction: " PROPERTIES LABELS fast)
