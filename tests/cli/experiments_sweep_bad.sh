#!/usr/bin/env bash
# gouge dem sweep refuses a bad sweep whole, before anything is written: every case's scene is checked first
# (unknown key, V2 = V1, V2 < 0 in any case, a directory as scene), a key both varied and fixed is an error;
# exit 2, one message (not nested), and no cases/ or sweep.request.json left behind.
set -u
gouge=$1 work=$2 src=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
cp "$src/tests/cli/experiments_tiny.toml" scene.toml
mkdir adir
check_bad() {  # name, expected substring, sweep file text
  local name=$1 want=$2 text=$3
  printf '%s\n' "$text" > "$name.toml"
  "$gouge" dem sweep "$name.toml" --out "out_$name" > "$name.log" 2>&1
  local rc=$?
  [ $rc -eq 2 ] || { cat "$name.log"; fail "$name: exit $rc, want 2"; }
  grep -q -- "$want" "$name.log" || { cat "$name.log"; fail "$name: message lacks '$want'"; }
  [ "$(grep -c 'gouge: ' "$name.log")" -eq 1 ] && [ "$(grep -o 'gouge: error' "$name.log" | wc -l)" -eq 1 ] ||
    { cat "$name.log"; fail "$name: want one message with one 'gouge: error'"; }
  [ ! -e "out_$name" ] || fail "$name: left $(find "out_$name")"
}
check_bad unknown "step.bogus" 'scene = "scene.toml"
[grid]
"step.V2" = [5e-3]
"step.bogus" = [1]'
check_bad v2_is_v1 "step.V2" 'scene = "scene.toml"
[grid]
"step.V2" = [5e-3, 1e-4]'
check_bad v2_negative "step.V2" 'scene = "scene.toml"
[grid]
"loading.P" = [1e-2, 2e-2]
"step.V2" = [5e-3, -1.0]'
grep -q "sweep case c000[0-3]_.*V2=-1.0.*: key 'step.V2' = -1.0" v2_negative.log || { cat v2_negative.log; fail "v2_negative: the message must name the bad case and the key"; }
check_bad bad_in_set "step.realizations" 'scene = "scene.toml"
[set]
"step.realizations" = 0
[grid]
"step.V2" = [5e-3]'
check_bad both "step.V2" 'scene = "scene.toml"
[set]
"step.V2" = 5e-3
[grid]
"step.V2" = [5e-3, 1e-2]'
grep -q "not in both" both.log || { cat both.log; fail "both: the message must say a key is in [grid] or [set]"; }
check_bad scene_dir "not a file" 'scene = "adir"
[grid]
"step.V2" = [5e-3]'
check_bad scene_missing "does not exist" 'scene = "nowhere.toml"
[grid]
"step.V2" = [5e-3]'
# A directory as the sweep file, and --out where a file is in the way.
"$gouge" dem sweep adir --out out_adir > adir.log 2>&1; [ $? -eq 2 ] || { cat adir.log; fail "a directory as sweep file must be exit 2"; }
[ ! -e out_adir ] || fail "a directory as sweep file left out_adir"
printf 'scene = "scene.toml"\n[grid]\n"step.V2" = [5e-3]\n' > good.toml
touch afile
"$gouge" dem sweep good.toml --out afile/x > file.log 2>&1; [ $? -eq 2 ] || { cat file.log; fail "--out under a file must be exit 2"; }
grep -q -- "afile/x" file.log || { cat file.log; fail "--out message must name the path"; }
echo "experiments_sweep_bad: all checks passed"
