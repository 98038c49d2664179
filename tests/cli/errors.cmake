# SPDX-License-Identifier: MIT
# The error path of every command, one script per class (tests/cli/errors_*.sh, each looping over the
# subcommands), and `gouge show` (tests/cli/show_roundtrip.sh). Seconds each; run under the sanitizers too.
foreach(name out_file out_unwritable full_disk scene_dir messages)
  add_test(NAME cli.errors.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/errors_${name}.sh $<TARGET_FILE:gouge>
                   ${CMAKE_CURRENT_BINARY_DIR}/errors_${name} ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.errors.${name} PROPERTIES LABELS "cli;fast" TIMEOUT 300 ENVIRONMENT "CI=1")
endforeach()
add_test(NAME cli.show.roundtrip
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/show_roundtrip.sh $<TARGET_FILE:gouge>
                 ${CMAKE_CURRENT_BINARY_DIR}/show_roundtrip ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.show.roundtrip PROPERTIES LABELS "cli;fast" TIMEOUT 300 ENVIRONMENT "CI=1")
