#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# compare_params.py COMMITTED NEW: whether a refit (NEW) reproduces a committed params.json (COMMITTED). Every key
# of COMMITTED must be in NEW with the same value: strings, booleans, nulls and list lengths equal, numbers
# within a relative 1e-9 (the fits are deterministic; this allows for the last digits of another libm). Keys
# the committed file predates may be added. Aside: provenance.date, provenance.git_revision,
# provenance.gouge_version and git_revision (the revision stamps) and provenance.sweep_table (the path the table
# was read from).
# Exit 0 when reproduced, else 1 with every difference listed.
import json
import sys

ASIDE = {"/provenance/date", "/provenance/git_revision", "/provenance/gouge_version", "/provenance/sweep_table",
         "/git_revision"}
REL = 1e-9


def differences(a, b, path=""):
    if path in ASIDE:
        return
    if isinstance(a, dict):
        if not isinstance(b, dict):
            yield f"{path}: an object in the committed file, {json.dumps(b)[:60]} in the refit"
            return
        for k in a:
            if k not in b:
                yield f"{path}/{k}: missing in the refit"
            else:
                yield from differences(a[k], b[k], f"{path}/{k}")
    elif isinstance(a, list):
        if not isinstance(b, list) or len(a) != len(b):
            yield f"{path}: a list of {len(a)} in the committed file, {json.dumps(b)[:60]} in the refit"
            return
        for i, (x, y) in enumerate(zip(a, b)):
            yield from differences(x, y, f"{path}[{i}]")
    elif isinstance(a, bool) or isinstance(b, bool) or a is None or b is None or isinstance(a, str) or isinstance(b, str):
        if a != b:
            yield f"{path}: {json.dumps(a)} committed, {json.dumps(b)} refitted"
    elif abs(a - b) > REL * max(abs(a), abs(b)):
        yield f"{path}: {a!r} committed, {b!r} refitted"


def main():
    committed, refit = (json.load(open(p)) for p in sys.argv[1:3])
    diffs = list(differences(committed, refit))
    for d in diffs:
        print(d)
    if diffs:
        print(f"{sys.argv[2]} does not reproduce {sys.argv[1]}: {len(diffs)} differences")
    return 1 if diffs else 0


if __name__ == "__main__":
    sys.exit(main())
