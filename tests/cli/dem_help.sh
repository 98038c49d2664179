# SPDX-License-Identifier: MIT
# `gouge dem run --help` lists the scene keys, the outputs and the completion rule.
. "$(dirname "$0")/dem_lib.sh"

"$GOUGE" dem run --help > help.txt || fail "--help failed"
for k in geometry.L geometry.H loading.P loading.V contact.mu_e numerics.dt numerics.max_overlap run.strain \
         run.sample_every run.transient_strain output.profile output.snapshots summary.json --resume \
         --checkpoint-every --threads; do
  grep -q -- "$k" help.txt || fail "--help does not mention $k"
done
echo OK
