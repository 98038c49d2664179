# SPDX-License-Identifier: MIT
# End-to-end tests of `gouge dem run` (scripts tests/cli/dem_*.sh; tiny scenes, seconds each).
if(TARGET gouge_dem)
  foreach(name run bad_input blowup resume resume_kill resume_corrupt example_default help progress)
    add_test(NAME cli.dem.${name}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/dem_${name}.sh $<TARGET_FILE:gouge>
                     ${CMAKE_CURRENT_BINARY_DIR}/dem_${name} ${PROJECT_SOURCE_DIR})
    set_tests_properties(cli.dem.${name} PROPERTIES LABELS "cli;dem" TIMEOUT 300 ENVIRONMENT "CI=1")
  endforeach()
endif()
