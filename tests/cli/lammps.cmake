# SPDX-License-Identifier: MIT
# `gouge dem export-lammps` / `import-lammps` (scripts tests/cli/lammps_*.sh). cli.lammps.run and .step need LAMMPS
# (`lmp`, Debian package lammps): without it the test is reported as skipped (exit code 77), not passed.
if(TARGET gouge_dem)
  find_program(GOUGE_LMP NAMES lmp lmp_serial lmp_mpi DOC "LAMMPS executable for cli.lammps.run")
  foreach(name run step bad_input)
    add_test(NAME cli.lammps.${name}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lammps_${name}.sh $<TARGET_FILE:gouge>
                     ${CMAKE_CURRENT_BINARY_DIR}/lammps_${name} ${PROJECT_SOURCE_DIR} "${GOUGE_LMP}")
    set_tests_properties(cli.lammps.${name} PROPERTIES LABELS "cli;dem;lammps" TIMEOUT 300 ENVIRONMENT "CI=1"
                         SKIP_RETURN_CODE 77)
  endforeach()
endif()
