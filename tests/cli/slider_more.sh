#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# End-to-end checks of `gouge slider` (quasi-static mode), `gouge slider scan` and the slider commands' file
# errors. Usage: slider_more.sh GOUGE SOURCE_DIR WORK_DIR CASE [ARGS...]
#   quasi_static              rsfmodel's velocity step from its scene: the published peak at t = 11.29, one result line
#   shs                       the slide-hold-slide scene: exit 0, the header, V_lp = 0 during the holds
#   scan                      a 3 x 2 grid: 6 rows with every summary key, scan.json with solves_per_second
#   scan_bad WORDS ARGS...    `gouge slider scan ARGS --out DIR`: exit 2, every word of WORDS, nothing written
#   out_file CMD...           --out an existing file: exit 2 naming it, for `gouge CMD`
#   out_unwritable CMD...     --out under /proc (and a read-only directory when not root): exit 2 with the reason
#   write_fails CMD...        every write fails (file size limit, EFBIG): exit 3 naming the directory, no partial file
set -u
gouge=$1 src=$2 work=$3 case=$4
shift 4
fail() { echo "FAIL: $*" >&2; exit 1; }
out="$work/more-$case-$$"
rm -rf "$out"
# The arguments of CMD with __SRC__ replaced by the source directory.
args=()
for a in "$@"; do args+=("${a//__SRC__/$src}"); done

no_partial() { ! find "$1" -name '*.partial' 2>/dev/null | grep -q . || fail "partial files left: $(find "$1" -name '*.partial')"; }

case $case in
quasi_static)
  line=$("$gouge" slider "$src/examples/scenes/rsfmodel_velocity_step.toml" --out "$out") || fail "exit $?"
  [ "$(grep -c . <<< "$line")" = 1 ] || fail "not one result line: $line"
  grep -q "quasi-static" <<< "$line" || fail "result line: $line"
  [ "$(head -1 "$out/trajectory.csv")" = "t,V_lp,load_point,slip,mu,v,theta,theta2" ] || fail "header $(head -1 "$out/trajectory.csv")"
  # rsfmodel (tests/rsf_tests.py): max friction 0.60784356 at index 1129 (t = 11.29), min 0.58362349 at 1322.
  awk -F, 'NR > 1 { if ($5 > mx) { mx = $5; imx = NR - 2 } if (mn == "" || $5 < mn) { mn = $5; imn = NR - 2 } }
           END { d1 = mx - 0.60784356; d2 = mn - 0.58362349; if (d1 < 0) d1 = -d1; if (d2 < 0) d2 = -d2;
                 if (imx != 1129 || imn != 1322 || d1 >= 1.5e-8 || d2 >= 1.5e-8) { print imx, mx, imn, mn; exit 1 } }' \
    "$out/trajectory.csv" || fail "not rsfmodel's extremes"
  grep -q '"mode": "quasi-static"' "$out/summary.json" || fail "summary mode"
  no_partial "$out"
  ;;
shs)
  "$gouge" slider "$src/examples/scenes/slide_hold_slide.toml" --set output.t_end=300 --out "$out" > /dev/null || fail "exit $?"
  awk -F, 'NR > 1 && $1 > 100.5 && $1 < 109.5 && $2 != 0 { exit 1 }' "$out/trajectory.csv" || fail "V_lp not 0 in the first hold"
  awk -F, 'NR > 1 && $1 > 111 && $1 < 200 && $2 != 1 { exit 1 }' "$out/trajectory.csv" || fail "V_lp not 1 after the hold"
  ;;
scan)
  line=$("$gouge" slider scan "$src/examples/scenes/fig4.toml" --grid slider.C=0.1,1,10 --grid slider.mu_s=0.5,0.6 --out "$out") ||
    fail "exit $?"
  grep -q "6 solves (0 failed)" <<< "$line" || fail "result line: $line"
  grep -q "solves/s" <<< "$line" || fail "no solves/s: $line"
  [ "$(wc -l < "$out/scan.csv")" = 7 ] || fail "rows: $(cat "$out/scan.csv")"
  header=$(head -1 "$out/scan.csv")
  for key in slider.C slider.mu_s status stop_time slip v_max t_v_max mu_stop mu_min t_mu_min x0 x_stop work energy_released \
             steps failed_steps rhs_evals jac_evals newton_iters wall_seconds failure; do
    grep -q "\(^\|,\)$key\(,\|$\)" <<< "$header" || fail "scan.csv lacks $key: $header"
  done
  # the row C = 1, mu_s = 0.6 is Fig. 4's slip, as `gouge slider` gives it
  "$gouge" slider "$src/examples/scenes/fig4.toml" --set output.trajectory=false --out "$out/one" > /dev/null || fail "single exit"
  one=$(grep -o '"slip": [^,]*' "$out/one/summary.json" | head -1 | awk '{print $2}')
  row=$(awk -F, '$1 == 1 && $2 == 0.6 { print $5 }' "$out/scan.csv")
  [ "$one" = "$row" ] || fail "scan slip $row, gouge slider $one"
  grep -q '"solves_per_second":' "$out/scan.json" || fail "scan.json lacks solves_per_second"
  no_partial "$out"
  ;;
scan_bad)
  words=$1
  msg=$("$gouge" slider scan "${args[@]:1}" --out "$out" 2>&1)
  rc=$?
  [ "$rc" = 2 ] || fail "exit $rc: $msg"
  IFS=, read -ra ws <<< "$words"
  for w in "${ws[@]}"; do grep -qF -- "$w" <<< "$msg" || fail "message lacks '$w': $msg"; done
  [ -e "$out" ] && fail "output written: $(ls -A "$out")"
  echo "$msg"
  ;;
out_file)
  mkdir -p "$work" && echo x > "$out"
  msg=$("$gouge" "${args[@]}" --out "$out" 2>&1)
  rc=$?
  [ "$rc" = 2 ] || fail "exit $rc: $msg"
  grep -qF "$out" <<< "$msg" || fail "message does not name $out: $msg"
  grep -q "not a directory" <<< "$msg" || fail "no reason: $msg"
  [ "$(cat "$out")" = x ] || fail "the file was changed"
  msg=$("$gouge" "${args[@]}" --out /dev/full 2>&1)
  [ $? = 2 ] || fail "--out /dev/full: $msg"
  echo "$msg"
  ;;
out_unwritable)
  msg=$("$gouge" "${args[@]}" --out /proc/gouge-test/x 2>&1)
  rc=$?
  [ "$rc" = 2 ] || fail "exit $rc: $msg"
  grep -qF "/proc/gouge-test/x" <<< "$msg" || fail "message does not name the path: $msg"
  if [ "$(id -u)" != 0 ]; then
    mkdir -p "$out/ro" && chmod 555 "$out/ro"
    msg=$("$gouge" "${args[@]}" --out "$out/ro/x" 2>&1)
    rc=$?
    chmod 755 "$out/ro"
    [ "$rc" = 2 ] || fail "read-only: exit $rc: $msg"
    grep -q "Permission denied" <<< "$msg" || fail "no reason: $msg"
  fi
  echo "$msg"
  ;;
write_fails)
  # A file size limit of 1 KiB with SIGXFSZ ignored: every write beyond it fails with EFBIG, as on a full disk.
  msg=$(trap '' XFSZ; ulimit -f 1; "$gouge" "${args[@]}" --out "$out" 2>&1)
  rc=$?
  [ "$rc" = 3 ] || fail "exit $rc: $msg"
  grep -qF "$out" <<< "$msg" || fail "message does not name $out: $msg"
  grep -q "failed" <<< "$msg" || fail "no reason: $msg"
  no_partial "$out"
  echo "$msg"
  ;;
*)
  fail "unknown case $case"
  ;;
esac
echo "ok: $case"
