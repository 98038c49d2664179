# SPDX-License-Identifier: MIT
# `gouge bench slider` on bad and unwritable outputs (tests/cli/bench_errors.sh).
add_test(NAME cli.bench.errors
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench_errors.sh $<TARGET_FILE:gouge> ${CMAKE_CURRENT_BINARY_DIR}/bench_errors
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.bench.errors PROPERTIES LABELS "cli;slider" TIMEOUT 120 ENVIRONMENT "CI=1")
