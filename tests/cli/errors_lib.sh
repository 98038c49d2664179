# SPDX-License-Identifier: MIT
# Shared helpers of the error-path tests (errors_*.sh): $1 gouge binary, $2 scratch directory, $3 source root.
# Every command of a class is run; each must exit with the class's code, say why (the words given), never abort
# ("terminate called", exit 134/139) and leave no .partial file anywhere in the scratch directory.
set -u
GOUGE=$1
WORK=$2
SRC=$3
TINY=$SRC/examples/scenes/dem_tiny.toml
FIG4=$SRC/examples/scenes/fig4.toml
STEP=$SRC/tests/cli/experiments_tiny.toml
rm -rf "$WORK"
mkdir -p "$WORK"
cd "$WORK" || exit 1
failures=0

fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

# check RC "WORD1,WORD2" CMD...: CMD exits RC, its stderr holds every word, no abort, no .partial left.
check() {
  local want=$1 words=$2
  shift 2
  local err got
  err=$("$@" 2>&1 >/dev/null)
  got=$?
  if [ "$got" -ne "$want" ]; then fail "exit $got, wanted $want: $* :: $err"; return; fi
  case "$err" in *"terminate called"*) fail "aborted: $* :: $err"; return ;; esac
  local IFS=,
  for w in $words; do
    case "$err" in *"$w"*) ;; *) fail "message lacks '$w': $* :: $err" ;; esac
  done
  local left
  left=$(find "$WORK" /tmp -maxdepth 3 -name '.*.partial' -newer "$WORK/.start" 2>/dev/null)
  if [ -n "$left" ]; then fail "left behind: $left after $*"; rm -f $left; fi
  echo "ok ($want): $*"
}

# A sweep and a campaign of the tiny velocity-step layer, and a finished sweep to fit (the committed quick sweep).
cp "$STEP" step.toml
printf 'scene = "step.toml"\n[grid]\n"step.V2" = [5e-3, 1e-2]\n' > sweep.toml
sed '/^\[step\]/,$d' "$STEP" > layer.toml
printf 'scene = "layer.toml"\n[[group]]\nname = "a"\nlayers = 1\n' > campaign.toml
cp -r "$SRC/docs/results/sweep_quick" fitdir
touch "$WORK/.start"

finish() {
  [ "$failures" -eq 0 ] || { echo "$failures failure(s)" >&2; exit 1; }
  echo "all passed"
}
