# SPDX-License-Identifier: MIT
# End-to-end tests of `gouge dem step`, `gouge dem sweep` and `gouge fit` on tiny layers (seconds each).
if(TARGET gouge_experiments)
  gouge_cli_scripts(experiments NAMES step sweep sweep_bad params campaign LABELS cli experiments)
endif()
