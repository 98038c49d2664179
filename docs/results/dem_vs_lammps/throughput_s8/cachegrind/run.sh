#!/bin/bash
# cachegrind of dem_bench shear, 1 thread, D1 48 KiB 12-way, LL = the 2 MiB L2 (16-way); equal grain-steps
# start: a build of 69d9ab3 (the session's start); final: the clean export build of db2c4b9c4092
cg() { valgrind --tool=cachegrind --cache-sim=yes --I1=32768,8,64 --D1=49152,12,64 --LL=2097152,16,64 --cachegrind-out-file=$1.out $2 shear --checkpoint $3 --steps $4 --threads 1 > $1.log 2>&1; }
B0=${B0:-/tmp/bm/bench/dem_bench}; B1=${B1:-/tmp/b-db2c4b9c4092/bench/dem_bench}
H12=/tmp/inner-prep/prepared.chk; L20=/tmp/dvl-work-s5d/L20_H12/prepared.chk; H48=/tmp/dvl-work-s5d/L10_H48/prepared.chk
cg start_H12 $B0 $H12 1600 & cg final_H12 $B1 $H12 1600 & wait
cg start_L20 $B0 $L20 400 & cg final_L20 $B1 $L20 400 & wait
cg start_H48 $B0 $H48 400 & cg final_H48 $B1 $H48 400 & wait
python3 /tmp/s8/cgloop.py start_H12.out > /dev/null || true
for f in start_H12 final_H12 start_L20 final_L20 start_H48 final_H48; do
  echo "$f $(grep -o '"state_hash": "[0-9a-f]*"' $f.log) $(grep -E 'I   refs' $f.log | awk '{print "instructions", $4}') $(grep -E 'D1  misses' $f.log | awk '{print "D1_misses", $4}') $(grep -E 'LLd misses' $f.log | awk '{print "L2_misses", $4}')"
done > summary.txt
