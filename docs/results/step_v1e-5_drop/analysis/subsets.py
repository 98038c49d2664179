"""Refit subsets of a finished step run's realizations with `gouge dem step --refit` (the tool's own fits):
python3 subsets.py RUN OUT GOUGE  -> OUT/r01 ... (one realization each), OUT/first, OUT/second (halves);
then prints per-seed D_c's and their mean +- standard error."""
import json, os, shutil, subprocess, sys, statistics as st
run, out, gouge = sys.argv[1:4]
rj = json.load(open(run + "/records.json")); req = json.load(open(run + "/request.json"))
R = rj["records"]; n = len(R)
def make(name, idx):
    d = os.path.join(out, name)
    shutil.rmtree(d, ignore_errors=True); os.makedirs(d)
    shutil.copy(run + "/scene.toml", d + "/scene.toml"); shutil.copy(run + "/fit.json", d + "/fit.json")
    j = dict(rj); j["records"] = [R[i] for i in idx]
    json.dump(j, open(d + "/records.json", "w"))
    json.dump({"scene": req["scene"], "overrides": req["overrides"] + [f"step.realizations={len(idx)}"]}, open(d + "/request.json", "w"))
    r = subprocess.run([gouge, "dem", "step", "--refit", d], capture_output=True, text=True)
    if r.returncode != 0: print(name, "refit failed:", r.stderr.strip()[:300]); return None
    return json.load(open(d + "/fit.json"))
keys = ["Dc_H", "Dc_mu", "Dc_mu_peak", "Dc_mu_slow", "Dc_v", "Dc_mu_bottom", "mu_before", "H_before", "mu2", "H2"]
rows = []
for i in range(n):
    f = make(f"r{i + 1:02d}", [i])
    if f: rows.append(f)
    if f: print(f"r{i + 1:02d}", " ".join(f"{k}={f.get(k) if f.get(k) is None else round(f[k], 4)}" for k in keys),
                f"slow_resolved={(f.get('fit_mu_two') or {}).get('slow_resolved')}", f"chi2H={f['fit_H']['chi2']:.0f}")
with open(os.path.join(out, "per_seed.csv"), "w") as pc:  # one row per realization (its own unweighted fits)
    pc.write("realization," + ",".join(keys) + ",Dc_H_err,Dc_mu_slow_err,chi2_H,chi2_mu_two\n")
    for i, r in enumerate(rows):
        vals = [r.get(k) for k in keys] + [r.get("Dc_H_err"), r.get("Dc_mu_slow_err"), r["fit_H"]["chi2"], (r.get("fit_mu_two") or {}).get("chi2")]
        pc.write(f"{i + 1}," + ",".join("" if v is None else f"{v:.6g}" for v in vals) + "\n")
print("per-seed mean +- standard error (n = %d):" % len(rows))
for k in keys:
    v = [r[k] for r in rows if r.get(k) is not None]
    if len(v) > 1: print(f"  {k}: {st.mean(v):.4f} +- {st.stdev(v) / len(v) ** 0.5:.4f} (sd {st.stdev(v):.4f}, n {len(v)}, median {st.median(v):.4f})")
h = n // 2
for name, idx in (("first", range(h)), ("second", range(h, n))):
    f = make(name, list(idx))
    if f: print(name, " ".join(f"{k}={f.get(k) if f.get(k) is None else round(f[k], 4)}" + (f"+-{f[k + '_err']:.3f}" if k + "_err" in f and f.get(k + '_err') is not None else "") for k in keys))
# Delete-one jackknife over realizations (independent layers): an error that includes the correlation of
# each layer's deviations along x, which the per-sample weights of the ensemble fit ignore.
if len(sys.argv) > 4 and sys.argv[4] == "--jackknife":
    full = json.load(open(run + "/fit.json"))
    jk = {k: [] for k in keys}
    for i in range(n):
        f = make(f"jk{i + 1:02d}", [j for j in range(n) if j != i])
        for k in keys:
            if f and f.get(k) is not None: jk[k].append(f[k])
    print("delete-one jackknife (n = %d): value of the full ensemble fit, jackknife standard error, fit's own error" % n)
    for k in keys:
        v = jk[k]
        if len(v) == n:
            m = st.mean(v); se = ((n - 1) / n * sum((t - m) ** 2 for t in v)) ** 0.5
            print(f"  {k}: {full[k]:.4f} +- {se:.4f} (jackknife)  +- {full.get(k + '_err') if full.get(k + '_err') is None else round(full[k + '_err'], 4)} (fit); jackknife values {min(v):.3f}-{max(v):.3f}")
