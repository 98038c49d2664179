# SPDX-License-Identifier: MIT
# --resume checks what it continues: a series truncated, deleted or changed since the checkpoint, and a damaged
# checkpoint, are refused (exit 2, naming the file) and left as they are; never padded. The undamaged copy
# resumes to the uninterrupted run's bytes and ends with a one-line result on stdout.
. "$(dirname "$0")/dem_lib.sh"

args="--threads 1 --set run.steps=60000 --set output.snapshots=false"
expect_rc 0 "$GOUGE" dem run "$TINY" --out A $args > A.stdout
grep -q '^gouge dem run: .* shear steps .* mu = ' A.stdout || { cat A.stdout >&2; fail "no result line on stdout"; }

kill_after 60 K "$GOUGE" dem run "$TINY" --out K $args --checkpoint-every 1000

# Why 2 of the issue: a series truncated below what the checkpoint recorded.
cp -r K short
truncate -s 1000 short/series.csv
expect_rc 2 "$GOUGE" dem run --resume short
stderr_has "short/series.csv"
stderr_has "hole"
[ "$(stat -c %s short/series.csv)" -eq 1000 ] || fail "the refused series was changed"
[ "$(tr -cd '\000' < short/series.csv | wc -c)" -eq 0 ] || fail "NUL bytes in the refused series"
[ ! -e short/summary.json ] || fail "summary.json written for a refused resume"

cp -r K missing
rm missing/series.csv
expect_rc 2 "$GOUGE" dem run --resume missing
stderr_has "missing/series.csv is missing"
[ ! -e missing/series.csv ] || fail "a missing series was recreated"

cp -r K changed
printf 'X' | dd of=changed/series.csv bs=1 seek=200 conv=notrunc 2>/dev/null
expect_rc 2 "$GOUGE" dem run --resume changed
stderr_has "changed/series.csv"
stderr_has "differ"

# Why 1 of the issue: eight bytes flipped in the middle of the checkpoint.
cp -r K flipped
size=$(stat -c %s flipped/checkpoint.bin)
printf '\xde\xad\xbe\xef\xde\xad\xbe\xef' | dd of=flipped/checkpoint.bin bs=1 seek=$((size / 2)) conv=notrunc 2>/dev/null
expect_rc 2 "$GOUGE" dem run --resume flipped
stderr_has "flipped/checkpoint.bin"
stderr_has "CRC-32"

cp -r K cut
truncate -s $((size / 3)) cut/checkpoint.bin
expect_rc 2 "$GOUGE" dem run --resume cut
stderr_has "cut/checkpoint.bin"
stderr_has "truncated"

# The undamaged run directory: series.csv longer than recorded (rows after the checkpoint) is cut back, resumed.
expect_rc 0 "$GOUGE" dem run --resume K > K.stdout
grep -q '^gouge dem run: ' K.stdout || fail "no result line after the resume"
cmp A/series.csv K/series.csv || fail "series.csv after kill -9 + resume differs from the uninterrupted run"
cmp A/profile.csv K/profile.csv || fail "profile.csv after kill -9 + resume differs"
echo OK
