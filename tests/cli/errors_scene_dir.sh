#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A directory given as the scene (or sweep, campaign) file: exit 2 naming it, no abort, nothing written.
. "$(dirname "$0")/errors_lib.sh"
mkdir -p adir
check 2 "adir" "$GOUGE" slider adir --out o1
check 2 "adir" "$GOUGE" slider velocity-step adir --out o2
check 2 "adir,is a directory" "$GOUGE" dem run adir --out o3
check 2 "adir,a directory" "$GOUGE" dem step adir --out o4
check 2 "adir,not a file" "$GOUGE" dem sweep adir --out o5
check 2 "adir,not a file" "$GOUGE" dem campaign adir --out o6
check 2 "adir,is a directory" "$GOUGE" dem export-lammps adir --out o7
check 2 "adir,is a directory" "$GOUGE" show adir
printf 'scene = "adir"\n[grid]\n"step.V2" = [5e-3, 1e-2]\n' > dirsweep.toml
check 2 "adir" "$GOUGE" dem sweep dirsweep.toml --out o8
for d in o1 o2 o3 o4 o5 o6 o7; do [ ! -e $d ] || fail "$d was created"; done
finish
