# SPDX-License-Identifier: MIT
# End-to-end tests of `gouge dem run` (scripts tests/cli/dem_*.sh; tiny scenes, seconds each).
if(TARGET gouge_dem)
  gouge_cli_scripts(dem NAMES run bad_input blowup resume resume_kill resume_corrupt example_default help progress
                    LABELS cli dem)
endif()
