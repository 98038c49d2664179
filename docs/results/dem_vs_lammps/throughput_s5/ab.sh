#!/bin/bash
# Interleaved A/B of dem_bench shear (10 000 steps from the bench's prepared state) at 1 and 2 threads:
# A = the engine at the start of a session (session 5: 1d74e74; session 6: 609df29), B = the session's final engine.
# Each run in its own quiet window.
A=$1; B=$2; C=$3; ROUNDS=${4:-6}
for t in 1 2; do
  for r in $(seq 1 $ROUNDS); do
    for name in A B; do
      bin=$A; [ $name = B ] && bin=$B
      out=$(/work/runs/quiet $bin shear --checkpoint $C --steps 10000 --threads $t 2>/dev/null | tail -1)
      echo "threads=$t round=$r engine=$name $out"
    done
  done
done
