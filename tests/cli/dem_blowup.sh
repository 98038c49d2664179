# SPDX-License-Identifier: MIT
# A blow-up (overlap beyond numerics.max_overlap) stops with exit 3, names the step and the likely cause,
# and leaves no summary.json (the run is not complete).
. "$(dirname "$0")/dem_lib.sh"

expect_rc 3 "$GOUGE" dem run "$TINY" --out hot --threads 1 --set numerics.dt=0.19 --set loading.P=0.5
stderr_has "step [0-9]"
stderr_has "likely cause"
stderr_has "dt"
[ ! -e hot/summary.json ] || fail "summary.json written for a failed run"

# A soft contact (k tiny) at the top of the allowed dt.
expect_rc 3 "$GOUGE" dem run "$TINY" --out soft --threads 1 --set contact.k=0.001 --set numerics.dt=0.2
stderr_has "step [0-9]"
stderr_has "likely cause"
[ ! -e soft/summary.json ] || fail "summary.json written for a failed run"

# During shear: the wall driven at V = 20 d sqrt(k/m) (1 d per step) rams the grains.
expect_rc 3 "$GOUGE" dem run "$TINY" --out fast --threads 1 --set loading.V=20.0
stderr_has "during shear (shear step [0-9]"
stderr_has "likely cause"
[ -f fast/series.csv ] || fail "the series so far should be kept for diagnosis"
[ ! -e fast/summary.json ] || fail "summary.json written for a failed run"
echo OK
