# SPDX-License-Identifier: MIT
# `gouge bench slider` on bad and unwritable outputs (tests/cli/bench_errors.sh).
gouge_cli_scripts(bench NAMES errors LABELS cli slider TIMEOUT 120)
