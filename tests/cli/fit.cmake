# SPDX-License-Identifier: MIT
# `gouge fit` on committed results (tests/cli/fit_refit.sh: every README refit reproduces its file) and on bad
# arguments, bad files and unwritable outputs (tests/cli/fit_errors.sh).
if(TARGET gouge_analysis)
  foreach(name refit errors)
    add_test(NAME cli.fit.${name}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fit_${name}.sh $<TARGET_FILE:gouge> ${CMAKE_CURRENT_BINARY_DIR}/fit_${name}
                     ${PROJECT_SOURCE_DIR})
    set_tests_properties(cli.fit.${name} PROPERTIES LABELS "cli;analysis" TIMEOUT 120 ENVIRONMENT "CI=1")
  endforeach()
endif()
