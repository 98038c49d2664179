# SPDX-License-Identifier: MIT
# `gouge dem export-lammps` / `import-lammps` (scripts tests/cli/lammps_*.sh). cli.lammps.run and .step need LAMMPS
# (`lmp`, Debian package lammps): without it the test is reported as skipped (exit code 77), not passed.
if(TARGET gouge_dem)
  find_program(GOUGE_LMP NAMES lmp lmp_serial lmp_mpi DOC "LAMMPS executable for cli.lammps.run")
  gouge_cli_scripts(lammps NAMES run step bad_input LABELS cli dem lammps ARGS "${GOUGE_LMP}"
                    PROPERTIES SKIP_RETURN_CODE 77)
endif()
