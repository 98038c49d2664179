"""The pre-step state: per-realization mu_before, H_before, mu_bottom_before, v_mean_before (/V1) of runs,
mean +- standard error over realizations, and differences with their combined errors.
python3 state.py NAME=RUN[:i-j] ...   (i-j: realizations i..j, 1-based)"""
import json, sys, statistics as st, math
keys = ["mu_before", "H_before", "mu_bottom_before", "v_mean_before"]
res = {}
for a in sys.argv[1:]:
    name, spec = a.split("=", 1)
    path, _, rng = spec.partition(":")
    R = json.load(open(path + "/records.json"))["records"]
    if rng: i, j = map(int, rng.split("-")); R = R[i - 1:j]
    res[name] = {}
    line = f"{name:>14} (n={len(R):2d})"
    for k in keys:
        v = [r[k] for r in R if k in r]
        m, e = st.mean(v), st.stdev(v) / len(v) ** 0.5
        res[name][k] = (m, e, st.stdev(v)); line += f"  {k} {m:.4f} +- {e:.4f} (sd {st.stdev(v):.4f})"
    print(line)
names = list(res)
for b in names[1:]:
    line = f"{names[0]} - {b}:"
    for k in keys:
        (m1, e1, _), (m2, e2, _) = res[names[0]][k], res[b][k]
        line += f"  {k} {m1 - m2:+.4f} +- {math.hypot(e1, e2):.4f} ({(m1 - m2) / math.hypot(e1, e2):+.1f} sigma)"
    print(line)
