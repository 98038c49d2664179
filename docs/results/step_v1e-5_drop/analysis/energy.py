"""Energy and momentum decomposition of a step record (measured columns only), in wall units (per P L^2).
mu_top V2 = dissipation/(P L^2) + dK/dt/(P L^2) + dU/dt/(P L^2) + dH/dt  (the top wall's work; P dH/dt the
work against the pressure).  Integrated over the record in slip x:
  W = int (mu - mu2) dx  (excess work over steady sliding at mu2)
  dH = H(end) - H_before, K_mean = 1/2 m sum_bins n_b (v_b V2)^2 / (P L^2) from profile.csv (mean flow only)."""
import csv, json, sys
d = sys.argv[1]
s = list(csv.DictReader(open(d + "/step.csv")))
f = json.load(open(d + "/fit.json"))
x = [float(r["x"]) for r in s]; mu = [float(r["mu"]) for r in s]; H = [float(r["H"]) for r in s]
mub = [float(r["mu_bottom"]) for r in s] if "mu_bottom" in s[0] else None
P = f["P"]; L = f["scene"]["L"] if "L" in f["scene"] else 10.0
N = f["scene"].get("n_grains") or None
V2 = f["V2"]; mu2 = f["mu2"]; mub2 = f["fit_mu_bottom"]["mu2"] if f.get("fit_mu_bottom") else None
def integ(y, x0=0.0, y0=None, upto=None):
    # trapezoid from x = 0 (value y0 at 0) over the sample midpoints
    tot = 0.0; px, py = x0, (y0 if y0 is not None else y[0])
    for xi, yi in zip(x, y):
        if upto is not None and xi > upto: break
        tot += 0.5 * (yi + py) * (xi - px); px, py = xi, yi
    return tot
for upto in (0.5, 1.0, 2.0, 4.0, None):
    W = integ([m - mu2 for m in mu], y0=f["mu_before"] - mu2, upto=upto)
    Hx = [h for xi, h in zip(x, H) if upto is None or xi <= upto][-1]
    out = f"x<= {upto}: int(mu-mu2)dx = {W:.4f}  dH = {Hx - f['H_before']:.4f}"
    if mub:
        Wb = integ([m - mu2 for m in mub], y0=f["mu_before"] - mu2, upto=upto)
        Wm = integ([a - b for a, b in zip(mu, mub)], y0=0.0, upto=upto)
        out += f"  int(mu_b-mu2)dx = {Wb:.4f}  int(mu-mu_b)dx = {Wm:.4f}"
    print(out)
print("H_before", f["H_before"], "H2", f["H2"], "mu2", mu2, "mu_before", f["mu_before"], "grains", N)
