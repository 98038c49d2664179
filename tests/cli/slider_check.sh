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
#   params MODEL              a params.json of the new schema naming MODEL: exit 0, the law built and the reason
#                             printed, summary.json's evolution_law and law_source as the file says
#   params_legacy             docs/results/params.json (no "relaxation"): time-controlled from the top-level c
#   params_bad WORDS JSON     a params.json with JSON: exit 2, every word of WORDS in the message, nothing written
#   preset                    friction.preset = "paper" gives fig4.toml's law and its slip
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
  # length-free: D_fit = tau V2; slip-controlled: D_c; mixed: D_c + tau V2; slip law: D_c (ratio 1 each);
  # aging: a constant ratio
  for law in length-free slip-controlled mixed slip; do
    [ "$(grep -c "^$law," "$out/velocity_step.csv")" = 3 ] || fail "no rows of $law"
  done
  awk -F, '$1 == "length-free" || $1 == "slip-controlled" || $1 == "mixed" || $1 == "slip" { if ($7 < 0.999 || $7 > 1.001) exit 1 }' \
    "$out/velocity_step.csv" || fail "D_fit off: $(cat "$out/velocity_step.csv")"
  [ "$(awk -F, '$1 == "aging" { printf "%.6f\n", $4 }' "$out/velocity_step.csv" | sort -u | wc -l)" = 1 ] || fail "aging D_fit depends on V2"
  ;;
bench)
  "$gouge" bench slider --case const-C1 --repeat 1 --no-plot --out "$out" || fail "exit $?"
  head -1 "$out/work_precision.csv" | grep -q '^case,method,rtol,atol,error,wall_seconds,steps,rhs_evals,jac_evals,status' || fail "bad header"
  [ "$(($(wc -l < "$out/work_precision.csv") - 1))" = 60 ] || fail "expected 6 methods x 10 tolerances"
  grep -q "cheapest method" "$out/work_precision.md" || fail "no targets table"
  ;;
params)
  model=$1
  mkdir -p "$out"
  pj="$out/params.json"
  printf '{"relaxation": {"model": "%s", "c": 0.9, "c_err": 0.1, "k": 0.05, "k_err": 0.01, "why": "test reason %s"},\n' \
    "$model" "$model" > "$pj"
  printf ' "mu0": 0.3, "mu0_err": 0.01, "s": 0.2, "s_err": 0.02, "phi": 0.3, "phi_err": 0.03}\n' >> "$pj"
  msg=$("$gouge" slider "$src/examples/scenes/from_params.toml" --params "$pj" --out "$out/run") || fail "exit $?"
  grep -qF "$model relaxation" <<< "$msg" || fail "does not say which law: $msg"
  grep -qF "why: test reason $model" <<< "$msg" || fail "does not say why: $msg"
  want=$model; [ "$model" = time-controlled ] && want=length-free
  /usr/bin/python3 - "$out/run/summary.json" "$model" "$want" <<'PY' || fail "summary.json: $(cat "$out/run/summary.json")"
import json, sys
s = json.load(open(sys.argv[1]))
model, want = sys.argv[2], sys.argv[3]
assert s["status"] == "stopped" and s["slip"] > 0, s["status"]
assert s["evolution_law"]["name"] == want, s["evolution_law"]
assert s["law_source"]["model"] == model and s["law_source"]["schema"] == "relaxation", s["law_source"]
assert s["law"] == {"name": "power", "mu0": 0.3, "s": 0.2, "phi": 0.3}, s["law"]
ph = s["physical"]
if model != "slip-controlled":  # tau = c (H/d) sqrt(m/(P d)) with the scene's H = 5 mm, d = 1 mm, m = 1.4 mg, P = 10 kPa
    tau = 0.9 * 5 * (1.4e-6 / (1e4 * 1e-3)) ** 0.5
    Omega = (2e3 / 2.0) ** 0.5  # the scene's spring: 2 kN/m on 2 kg
    assert abs(ph["tau_s"] / tau - 1) < 1e-12 and abs(s["C"] / (tau * Omega) - 1) < 1e-12, (ph, s["C"])
if model != "time-controlled":  # D_c = k H = 0.25 mm, in the unit N/(M Omega^2) = 50 / 2e3 m = 25 mm
    assert abs(ph["D_c_m"] / 2.5e-4 - 1) < 1e-12 and abs(s["evolution_law"]["D_c"] / 0.01 - 1) < 1e-12, ph
PY
  ;;
params_legacy)  # the old sweep's fit, written before params.json had a relaxation object
  msg=$("$gouge" slider "$src/examples/scenes/from_params.toml" --params "$src/docs/results/sweep_full/params.json" --out "$out") ||
    fail "exit $?"
  grep -qF "time-controlled relaxation" <<< "$msg" || fail "does not say which law: $msg"
  grep -qF "legacy" <<< "$msg" || fail "does not say why: $msg"
  grep -q '"schema": "legacy"' "$out/summary.json" || fail "summary.json lacks the legacy schema"
  grep -q '"name": "length-free"' "$out/summary.json" || fail "not the length-free law"
  ;;
params_bad)
  words=$1 json=$2
  mkdir -p "$out"
  printf '%s\n' "$json" > "$out/params.json"
  msg=$("$gouge" slider "$src/examples/scenes/from_params.toml" --params "$out/params.json" --out "$out/run" 2>&1)
  rc=$?
  [ "$rc" = 2 ] || fail "exit $rc, expected 2; message: $msg"
  IFS=, read -ra ws <<< "$words"
  for w in "${ws[@]}"; do
    grep -qF -- "$w" <<< "$msg" || fail "message lacks '$w': $msg"
  done
  [ ! -e "$out/run" ] || [ -z "$(ls -A "$out/run")" ] || fail "files left behind"
  echo "$msg"
  ;;
preset)
  "$gouge" slider "$src/examples/scenes/paper.toml" --out "$out/paper" || fail "exit $?"
  "$gouge" slider "$src/examples/scenes/fig4.toml" --out "$out/fig4" || fail "exit $?"
  /usr/bin/python3 - "$out/paper/summary.json" "$out/fig4/summary.json" <<'PY' || fail "preset differs from fig4.toml"
import json, sys
p, f = (json.load(open(a)) for a in sys.argv[1:3])
assert p["preset"] == "paper" and p["law_source"]["preset"] == "paper", p.get("law_source")
assert p["law"] == f["law"] == {"name": "power", "mu0": 0.3, "s": 0.2, "phi": 0.3}, p["law"]
assert p["evolution_law"] == f["evolution_law"] == {"name": "length-free", "tau": 1.0}, p["evolution_law"]
assert p["slip"] == f["slip"] and p["stop_time"] == f["stop_time"], (p["slip"], f["slip"])
PY
  ;;
*) fail "unknown case $case" ;;
esac
rm -rf "$out"
echo "ok"
