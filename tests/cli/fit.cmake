# SPDX-License-Identifier: MIT
# `gouge fit` on committed results (tests/cli/fit_refit.sh: every README refit reproduces its file) and on bad
# arguments, bad files and unwritable outputs (tests/cli/fit_errors.sh).
if(TARGET gouge_analysis)
  gouge_cli_scripts(fit NAMES refit errors LABELS cli analysis TIMEOUT 120)
endif()
