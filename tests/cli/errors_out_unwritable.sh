#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Every command given an output path that cannot be created (under /proc, which refuses new entries even to
# root): exit 2 for an output directory, exit 3 for an output file that cannot be written (gouge fit --out), the
# path and the OS's reason named, no abort.
. "$(dirname "$0")/errors_lib.sh"
bad=/proc/gouge_no/out
check 2 "$bad" "$GOUGE" slider "$FIG4" --out $bad
check 2 "$bad" "$GOUGE" slider velocity-step --out $bad
check 2 "$bad" "$GOUGE" bench slider --case const-C1 --repeat 1 --no-plot --out $bad
check 2 "$bad" "$GOUGE" dem run "$TINY" --set run.steps=100 --out $bad
check 2 "$bad" "$GOUGE" dem step step.toml --out $bad
check 2 "$bad" "$GOUGE" dem sweep sweep.toml --out $bad
check 2 "$bad" "$GOUGE" dem campaign campaign.toml --out $bad
check 2 "$bad" "$GOUGE" dem export-lammps "$TINY" --set contact.sliding_rule=linear_history --out $bad
check 3 "/proc/gouge_no" "$GOUGE" fit fitdir --tau mu --out $bad/params.json  # a file output: failed while writing
check 3 "/proc/x" "$GOUGE" fit fitdir --tau mu --out /proc/x
finish
