#!/bin/bash
# interleaved rounds: gouge dem step SCENE --set step.realizations=2 at 1 and 2 threads, two binaries;
# prints round, binary, threads, wall seconds, and a hash of records.json without its timing fields
SC=$1; R=$2; OLD=$3; NEW=$4
for r in $(seq 1 $R); do for T in 1 2; do for b in old:$OLD new:$NEW; do L=${b%%:*}; B=${b#*:}; D=/tmp/s8/stt_${L}_$T
  rm -rf $D; /usr/bin/time -o /tmp/s8/stt.time -f "%e" $B dem step $SC --set step.realizations=2 --threads $T --out $D > /dev/null 2>&1
  h=$(python3 -c "
import json,hashlib
def strip(r):
    if isinstance(r,dict): return {k:strip(v) for k,v in r.items() if k not in ('wall_seconds','git_revision')}
    if isinstance(r,list): return [strip(x) for x in r]
    return r
print(hashlib.md5(json.dumps(strip(json.load(open('$D/records.json'))),sort_keys=True).encode()).hexdigest()[:12])")
  echo "$r $L $T $(cat /tmp/s8/stt.time) $h"
done; done; done
