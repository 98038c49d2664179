#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Every command given an existing file where it writes a directory (or a directory where it writes a file):
# exit 2, the path named, nothing left behind, no abort.
. "$(dirname "$0")/errors_lib.sh"
echo text > afile
check 2 "afile,not a directory" "$GOUGE" slider "$FIG4" --out afile
check 2 "afile,not a directory" "$GOUGE" slider velocity-step --out afile
check 2 "afile,not a directory" "$GOUGE" bench slider --case const-C1 --repeat 1 --no-plot --out afile
check 2 "afile,not a directory" "$GOUGE" dem run "$TINY" --set run.steps=100 --out afile
check 2 "afile" "$GOUGE" dem step step.toml --out afile
check 2 "afile" "$GOUGE" dem sweep sweep.toml --out afile
check 2 "afile" "$GOUGE" dem campaign campaign.toml --out afile
check 2 "afile,not a directory" "$GOUGE" dem export-lammps "$TINY" --out afile
check 2 "" "$GOUGE" dem import-lammps fitdir --out afile  # refused before --out: fitdir holds no export
mkdir -p adir
check 2 "adir,is a directory" "$GOUGE" fit fitdir --tau mu --out adir
[ "$(cat afile)" = text ] || fail "afile was changed"
finish
