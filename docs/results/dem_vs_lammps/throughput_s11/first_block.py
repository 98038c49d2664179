# The first 1000-step block of each repeat against the median of its other blocks (results.json of a throughput
# stage whose runs carry block_seconds, bench revision 614b3b0 or later): a start-up cost shows as a ratio > 1.
import json, statistics as st, sys
t = json.load(open(sys.argv[1]))["throughput"]
for code in ("gouge", "lammps"):
    for n in (1, 2):
        rs = [r for r in t["runs"] if r["code"] == code and r["threads"] == n and len(r.get("block_seconds", [])) > 1]
        first = [r["block_seconds"][0] / r["block_steps"] * 1e6 for r in rs]
        rest = [st.median(r["block_seconds"][1:]) / r["block_steps"] * 1e6 for r in rs]
        print(f"{code} {n}: first block median {st.median(first):.1f} us/step, the others' median {st.median(rest):.1f}, "
              f"median ratio {st.median([a / b for a, b in zip(first, rest)]):.3f} ({len(rs)} runs)")
