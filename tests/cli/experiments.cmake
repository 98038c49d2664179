# SPDX-License-Identifier: MIT
# End-to-end tests of `gouge dem step`, `gouge dem sweep` and `gouge fit` on tiny layers (seconds each).
if(TARGET gouge_experiments)
  foreach(name step sweep sweep_bad params campaign)
    add_test(NAME cli.experiments.${name}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/experiments_${name}.sh $<TARGET_FILE:gouge>
                     ${CMAKE_CURRENT_BINARY_DIR}/experiments_${name} ${PROJECT_SOURCE_DIR})
    set_tests_properties(cli.experiments.${name} PROPERTIES LABELS "cli;experiments" TIMEOUT 300 ENVIRONMENT "CI=1")
  endforeach()
endif()
