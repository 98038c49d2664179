# Per-block phase timers of dem_bench runs made with phase_timing_s11.patch and GOUGE_PHASES_BLOCKS=1 (every
# --block steps the last thread prints each thread's cumulative rdtsc phase sums; the series CSV has the block's
# wall time): the fastest blocks' phases in us per step.  usage: blkphases.py N_SHOW PREFIX RUNS
import csv, sys
nm = ["drift", "wait_d", "rows", "wait+apply", "end", "walls", "-", "obs"]
show, prefix, runs = int(sys.argv[1]), sys.argv[2], int(sys.argv[3])
res = []
for r in range(1, runs + 1):
    rows = list(csv.DictReader(open(f"{prefix}_{r}.csv")))
    blks = [l.split("|") for l in open(f"{prefix}_{r}.err") if l.startswith("blk")]
    prev = None
    for i, b in enumerate(blks):
        cur = []
        for part in b[1:]:
            f = part.split()
            cur.append((int(f[1][2:]), [float(x) for x in f[2:]]))
        if prev is not None and i < len(rows):
            dk = [cur[u][0] - prev[u][0] for u in range(2)]
            d = [[(cur[u][1][j] - prev[u][1][j]) / max(dk[u], 1) for j in range(8)] for u in range(2)]
            steps = int(rows[i]["step"]) - int(rows[i - 1]["step"]) if i > 0 else int(rows[i]["step"])
            res.append((float(rows[i]["block_seconds"]) / steps * 1e6, r, i, dk, d))
        prev = cur
res.sort()
for bs, r, i, dk, d in res[:show]:
    print(f"block {bs:.1f} us/step (run {r}, block {i}, steps per thread {dk})")
    for u in range(2):
        if dk[u]:
            print(f"   t{u} " + " ".join(f"{nm[j]}={d[u][j]:.2f}" for j in range(8) if j != 6)
                  + f" busy={sum(d[u][j] for j in (0, 2, 4, 5)):.1f}")
