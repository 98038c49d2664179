"""mu(x) split by the measured energy balance, in wall units (per P L^2 V2):
mu_top = dissipation rate + dH/dx + dK/dx + dU/dx.  dH/dx from finite differences of the averaged H over
windows of w uniform samples; dK/dx of the mean flow from profile.csv (N/bins grains per bin); U not recorded.
Prints windows: x, mu, mu_bottom, dH/dx (+- from H_err), dK/dx, mu - dH/dx - dK/dx."""
import csv, json, sys, math
d = sys.argv[1]; edges = [float(e) for e in sys.argv[2].split(",")] if len(sys.argv) > 2 else [0, .05, .1, .2, .3, .5, .75, 1, 1.5, 2, 3, 4, 6, 9.2]
s = list(csv.DictReader(open(d + "/step.csv")))
f = json.load(open(d + "/fit.json"))
x = [float(r["x"]) for r in s]; mu = [float(r["mu"]) for r in s]; H = [float(r["H"]) for r in s]; He = [float(r["H_err"]) for r in s]
mub = [float(r["mu_bottom"]) for r in s]
P = f["P"]; L = 10.0; V2 = f["V2"]
# grains: from the layer volume H L^2 * packing 0.6 / mean grain volume (the scene's rule)
vm = math.pi / 6 * (0.343 + 1.0) / 2; N = round(L * L * 12 * 0.6 / vm)
prof = {}
for r in csv.DictReader(open(d + "/profile.csv")):
    prof.setdefault(float(r["x"]), []).append(float(r["vx_over_V2"]))
px = sorted(prof); nb = len(prof[px[0]])
K = [0.5 * (N / nb) * sum((v * V2) ** 2 for v in prof[k]) / (P * L * L) for k in px]
def at(xs, ys, x0):  # linear interpolation
    for i in range(1, len(xs)):
        if xs[i] >= x0:
            t = (x0 - xs[i - 1]) / (xs[i] - xs[i - 1]); return ys[i - 1] + t * (ys[i] - ys[i - 1])
    return ys[-1]
print(f"N ~ {N}; H_before {f['H_before']:.4f}, mu_before {f['mu_before']:.4f}, mu2 {f['mu2']:.4f}")
print(" x-window      mu    mu_bot   dH/dx (err)      dK/dx   mu-dH/dx-dK/dx  mu_bot-dH/dx")
for a, b in zip(edges[:-1], edges[1:]):
    a1 = max(a, x[0]); b1 = min(b, x[-1])
    sel = [i for i in range(len(x)) if a <= x[i] < b]
    if not sel: continue
    m = sum(mu[i] for i in sel) / len(sel); mb = sum(mub[i] for i in sel) / len(sel)
    Ha, Hb = (at(x, H, a1) if a > 0 else f["H_before"]), at(x, H, b1)
    ea, eb = at(x, He, a1) if a > 0 else 0.0, at(x, He, b1)
    dH = (Hb - Ha) / (b1 - (a1 if a > 0 else 0)); dHe = math.hypot(ea, eb) / (b1 - (a1 if a > 0 else 0))
    dK = (at(px, K, b1) - (at(px, K, a1) if a > 0 else 0.0)) / (b1 - (a1 if a > 0 else 0))
    print(f"{a:5.2f}-{b:5.2f}  {m:6.3f}  {mb:6.3f}  {dH:7.4f} ({dHe:.4f})  {dK:7.4f}   {m - dH - dK:6.3f}        {mb - dH:6.3f}")
