#!/bin/bash
# state_hash of dem_bench shear from the bench's prepared state: the session-start engine, the final engine at
# 1, 2, 3 threads, and the final engine built without clones or AVX2 forms (-DGOUGE_DEM_NO_CLONES: plain SSE2).
C=$1; OLD=$2; NEW=$3; PLAIN=$4
for n in 10000 20000; do
  echo "steps=$n start-of-session engine, 1 thread: $($OLD shear --checkpoint $C --steps $n --threads 1 | grep -o '"state_hash": "[0-9a-f]*"')"
  for t in 1 2 3; do echo "steps=$n final engine, $t threads: $($NEW shear --checkpoint $C --steps $n --threads $t | grep -o '"state_hash": "[0-9a-f]*"')"; done
  for t in 1 2; do echo "steps=$n final engine, plain SSE2 build, $t threads: $($PLAIN shear --checkpoint $C --steps $n --threads $t | grep -o '"state_hash": "[0-9a-f]*"')"; done
done
