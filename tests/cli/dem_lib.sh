# SPDX-License-Identifier: MIT
# Shared helpers of the `gouge dem run` test scripts: $1 gouge binary, $2 scratch directory, $3 source root.
set -u
GOUGE=$1
WORK=$2
SRC=$3
TINY=$SRC/examples/scenes/dem_tiny.toml
rm -rf "$WORK"
mkdir -p "$WORK"
cd "$WORK" || exit 1

fail() { echo "FAIL: $*" >&2; exit 1; }

# expect_rc RC CMD...: run CMD, require exit code RC, keep stderr in $WORK/stderr.
expect_rc() {
  want=$1; shift
  "$@" 2>"$WORK/stderr"
  got=$?
  [ "$got" -eq "$want" ] || { cat "$WORK/stderr" >&2; fail "exit $got, wanted $want: $*"; }
}

# stderr_has TEXT: the last command's stderr contains TEXT.
stderr_has() { grep -q -- "$1" "$WORK/stderr" || { cat "$WORK/stderr" >&2; fail "stderr lacks '$1'"; }; }

# json_key FILE KEY: FILE has a top-level key KEY with a non-null value.
json_key() {
  grep -q "^  \"$2\": [^n]" "$1" || fail "$1 lacks key '$2' (or it is null)"
}
