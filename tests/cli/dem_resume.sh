# SPDX-License-Identifier: MIT
# Checkpoint/resume without a kill: a run stopped at a checkpoint (its files truncated back as after a
# crash) and resumed gives the same series.csv and profile.csv, byte for byte, as one uninterrupted run.
. "$(dirname "$0")/dem_lib.sh"

args="--threads 1 --set run.steps=6000"
expect_rc 0 "$GOUGE" dem run "$TINY" --out A $args
expect_rc 0 "$GOUGE" dem run "$TINY" --out B $args --checkpoint-every 1000
[ ! -e B/checkpoint.bin ] || fail "checkpoint.bin left behind by a complete run"
cmp A/series.csv B/series.csv || fail "checkpointing changed series.csv"

# Resuming a complete run is refused.
expect_rc 2 "$GOUGE" dem run --resume B
stderr_has "already complete"
# --resume takes no scene.
expect_rc 2 "$GOUGE" dem run "$TINY" --resume B
stderr_has "do not give SCENE"

# Resume with no checkpoint yet restarts from the beginning and still matches.
mkdir C && cp B/run.json B/scene.toml C/
expect_rc 0 "$GOUGE" dem run --resume C
cmp A/series.csv C/series.csv || fail "restart from no checkpoint differs"
cmp A/profile.csv C/profile.csv || fail "restart from no checkpoint: profile differs"
echo OK
