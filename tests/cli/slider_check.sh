#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# End-to-end checks of `gouge slider`. Usage: slider_check.sh GOUGE SOURCE_DIR WORK_DIR CASE [ARGS...]
#   ok SCENE                  runs the scene; needs exit 0, trajectory.csv (header t,x,v,mu,mu_ss) and summary.json
#   bad EXPECT_RC WORDS -- ARGS  runs `gouge slider ARGS --out DIR`; needs exit EXPECT_RC, every comma-separated
#                             word of WORDS in the message, and no trajectory.csv / summary.json (nor partial files)
#   no_trajectory SCENE       output.trajectory = false writes summary.json only
#   no_slip                   mu_s = mu_ss(0): the block never starts; exit 0, status no_slip, zero slip
#   help                      `gouge slider --help` names every key
#   plot                      fig4 scene, then examples/plot_fig4.py writes fig4.png (skips if no matplotlib)
set -u
gouge=$1 src=$2 work=$3 case=$4
shift 4
fail() { echo "FAIL: $*" >&2; exit 1; }
out="$work/$case-$$"
rm -rf "$out"

case $case in
ok)
  scene=$1
  "$gouge" slider "$src/$scene" --out "$out" || fail "exit $? for $scene"
  [ -f "$out/trajectory.csv" ] || fail "no trajectory.csv"
  [ -f "$out/summary.json" ] || fail "no summary.json"
  [ "$(head -1 "$out/trajectory.csv")" = "t,x,v,mu,mu_ss" ] || fail "bad header: $(head -1 "$out/trajectory.csv")"
  rows=$(($(wc -l < "$out/trajectory.csv") - 1))
  [ "$rows" -ge 1000 ] || fail "only $rows rows"
  for key in stop_time slip v_max t_v_max mu_stop mu_min steps rhs_evals wall_seconds C mu_s kappa law method rtol atol \
             git_revision gouge_version parameters scene; do
    grep -q "\"$key\":" "$out/summary.json" || fail "summary.json lacks $key"
  done
  ls -A "$out" | grep -q partial && fail "partial files left"
  ;;
bad)
  rc_want=$1 words=$2
  shift 3  # rc, words, --
  msg=$("$gouge" slider "$@" --out "$out" 2>&1)
  rc=$?
  [ "$rc" = "$rc_want" ] || fail "exit $rc, expected $rc_want; message: $msg"
  IFS=, read -ra ws <<< "$words"
  for w in "${ws[@]}"; do
    grep -qF -- "$w" <<< "$msg" || fail "message lacks '$w': $msg"
  done
  [ "$(grep -c . <<< "$msg")" -le 3 ] || fail "more than a short message: $msg"
  if [ -d "$out" ]; then
    [ -z "$(ls -A "$out")" ] || fail "files left behind: $(ls -A "$out")"
  fi
  echo "$msg"
  ;;
no_trajectory)
  "$gouge" slider "$src/$1" --set output.trajectory=false --out "$out" || fail "exit $?"
  [ -f "$out/summary.json" ] || fail "no summary.json"
  [ -e "$out/trajectory.csv" ] && fail "trajectory.csv written although output.trajectory = false"
  [ "$(ls -A "$out")" = "summary.json" ] || fail "unexpected files: $(ls -A "$out")"
  ;;
no_slip)
  "$gouge" slider "$src/examples/scenes/fig4.toml" --set slider.mu_s=0.3 --out "$out" || fail "exit $?"
  grep -q '"status": "no_slip"' "$out/summary.json" || fail "status is not no_slip"
  grep -q '"slip": 0.0' "$out/summary.json" || fail "slip is not 0"
  [ "$(wc -l < "$out/trajectory.csv")" = 2 ] || fail "trajectory should hold the header and the rest state"
  ;;
help)
  h=$("$gouge" slider --help) || fail "--help exit $?"
  for key in slider.C slider.mu_s friction.law friction.mu_d friction.mu0 friction.s friction.phi friction.kappa \
             friction.mu_1 friction.mu_2 friction.I0 solver.method solver.rtol solver.atol solver.max_steps \
             solver.max_time solver.jacobian_I_eps output.trajectory output.summary output.samples block.M \
             block.stiffness block.Omega block.N layer.d layer.m layer.tau layer.H layer.P layer.c --set --out; do
    grep -qF -- "$key" <<< "$h" || fail "--help does not explain $key"
  done
  "$gouge" --help | grep -q slider || fail "gouge --help does not list slider"
  ;;
plot)
  "$gouge" slider "$src/examples/scenes/fig4.toml" --out "$out" || fail "exit $?"
  if ! /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
    echo "matplotlib missing for /usr/bin/python3: skipped"
    exit 77
  fi
  /usr/bin/python3 "$src/examples/plot_fig4.py" "$out" || fail "plot exit $?"
  [ -s "$out/fig4.png" ] || fail "no fig4.png"
  ;;
cycles)
  # constant mu_d, driven: exactly periodic events (same slip, duration, stress drop; constant recurrence)
  "$gouge" slider "$src/examples/scenes/cycles.toml" --out "$out" || fail "exit $?"
  [ "$(head -1 "$out/events.csv")" = "event,t_start,t_end,slip,duration,v_max,stress_drop,mu_min" ] || fail "bad events.csv header"
  [ "$(head -1 "$out/trajectory.csv")" = "t,x,v,mu,mu_ss,slipping" ] || fail "bad trajectory header"
  n=$(($(wc -l < "$out/events.csv") - 1))
  [ "$n" = 5 ] || fail "$n events, expected 5"
  [ "$(tail -n +2 "$out/events.csv" | cut -d, -f4,5,6,7,8 | sort -u | wc -l)" = 1 ] || fail "events differ: $(cat "$out/events.csv")"
  awk -F, 'NR > 1 { if (NR > 2) { d = $2 - p; if (NR > 3 && (d - d0 > 1e-9 * d0 || d0 - d > 1e-9 * d0)) exit 1; d0 = d } p = $2 }' \
    "$out/events.csv" || fail "recurrence not constant"
  # each event is the single-slip closed form with drive (C = 1, mu_s = 0.6, mu_d = 0.3, v0 = 0.01; stop u(s) = 0
  # with u = v_single(s) + v0 (1 - cos s), slip D = dx_single(s) + v0 (s - sin s), stress drop D - v0 s,
  # mu_min = mu_d + (mu_s - mu_d) e^{-s}; 40-digit mpmath): duration 4.0171796408820586, slip 0.55642031761697137,
  # stress drop 0.51624852120815079, mu_min 0.30540110109...; to 1e-8 relative at rtol = 1e-10
  awk -F, 'function off(a, b) { return (a > b ? a - b : b - a) > 1e-8 * b }
    NR > 1 { if (off($5, 4.0171796408820586) || off($4, 0.55642031761697137) || off($7, 0.51624852120815079) ||
                 off($8, 0.3 + 0.3 * exp(-4.0171796408820586))) exit 1 }' "$out/events.csv" ||
    fail "events differ from the closed form: $(cat "$out/events.csv")"
  grep -q '"mode": "cycles"' "$out/summary.json" || fail "summary lacks mode"
  ;;
cycles_no_slip)
  msg=$("$gouge" slider "$src/examples/scenes/cycles.toml" --set slider.mu_s=0.3 --out "$out" 2>&1) || fail "exit $?"
  grep -q "never starts" <<< "$msg" || fail "no clear message: $msg"
  [ "$(wc -l < "$out/events.csv")" = 1 ] || fail "events written although the block never starts"
  ;;
velocity_step)
  "$gouge" slider velocity-step --compare --set step.points=3 --out "$out" || fail "exit $?"
  [ "$(head -1 "$out/velocity_step.csv")" = "evolution,V1,V2,D_fit,D_fit_err,D_expected,D_fit_over_expected,r_squared" ] || fail "bad header"
  # length-free: D_fit = tau V2 (ratio 1); slip law: D_fit = D_c (ratio 1); aging: a constant ratio
  awk -F, '$1 == "length-free" || $1 == "slip" { if ($7 < 0.999 || $7 > 1.001) exit 1 }' "$out/velocity_step.csv" || fail "D_fit off: $(cat "$out/velocity_step.csv")"
  [ "$(awk -F, '$1 == "aging" { printf "%.6f\n", $4 }' "$out/velocity_step.csv" | sort -u | wc -l)" = 1 ] || fail "aging D_fit depends on V2"
  ;;
bench)
  "$gouge" bench slider --case const-C1 --repeat 1 --no-plot --out "$out" || fail "exit $?"
  head -1 "$out/work_precision.csv" | grep -q '^case,method,rtol,atol,error,wall_seconds,steps,rhs_evals,jac_evals,status' || fail "bad header"
  [ "$(($(wc -l < "$out/work_precision.csv") - 1))" = 60 ] || fail "expected 6 methods x 10 tolerances"
  grep -q "cheapest method" "$out/work_precision.md" || fail "no targets table"
  ;;
*) fail "unknown case $case" ;;
esac
rm -rf "$out"
echo "ok"
