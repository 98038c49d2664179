#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The verdict table on the paper's scaling claims, from a campaign's fit (Hatano 2009, eqs. 1-6, 14).

    /usr/bin/python3 examples/campaign_verdict.py docs/results/campaign [--params docs/results/params.json]
                     [--update docs/velocity-step.md | --check docs/velocity-step.md]

Reads DIR/analysis.json (written by `gouge fit DIR`) and the params.json of the same fit, and prints a
Markdown table: each claim, its verdict and the numbers behind it. With --update FILE the table replaces
what stands between the lines `<!-- verdict:begin -->` and `<!-- verdict:end -->` of FILE; with --check FILE
it exits 1 when that block differs from the table (CTest docs.verdict keeps the committed verdict current).

The verdicts follow fixed rules, the same whatever the numbers come out as (errors: jackknife over layers;
"within" means within 2 standard errors; alpha = 0.01 for the chi-square tests of the hypotheses):
  * "D_c ∝ V2" for a measure: holds when hypothesis A (D = c V2 H sqrt(m/(P d))) is not rejected and the
    joint fit's V2 exponent a is within 1; does not hold when A is rejected and a is not within 1; partly
    otherwise. Not measured when the measure has fewer than 3 usable cases or no joint fit.
  * "tau ∝ P^-1/2" and "tau ∝ H" (D = tau V2 at fixed V2): the exponents b and h against -1/2 and 1, per
    measure; holds for the measures where they are within, and the table names which. An exponent whose
    error exceeds 0.25 is "not constrained" and decides nothing.
  * "mu and H relax over the same D_c": k of hypothesis B (D = k H) for mu.1 against H.1; holds when within
    each other, partly when both measures accept B but the k differ, does not hold otherwise.
  * "c = 1.0 +- 0.1": c of hypothesis A per measure against 1 with 0.1 added in quadrature to its error;
    it counts only where A is not rejected (a c of a rejected law is not a measurement) and its error is at most
    0.25 (else "not constrained").
  * "L does not matter": per measure, D of every L != 10 case against the L = 10 case of the same P, target H
    and V2; holds when every such pair is within, does not hold when one is not, not measured without pairs.
  * "mu_ss = mu0 + s I^phi, phi ≈ 0.3": not resolved when s is within 0 (no rate dependence measured);
    otherwise phi against 0.3.
"""
import argparse
import json
import math
import sys
from pathlib import Path

LOOSE = 0.25  # an exponent with a larger error constrains nothing: "not constrained"


def within(x, err, target, sigmas=2.0):
    return err > 0 and math.isfinite(x) and abs(x - target) <= sigmas * err


def exponent(s, key):
    """The joint fit's exponent key ('a', 'b', 'h') with its jackknife error, or None."""
    j = s.get("joint")
    if not j or not j.get(key):
        return None
    err = (j.get("jackknife_err") or {}).get(key)
    if err is None or not math.isfinite(err):
        err = j[key]["err"]
    return j[key]["value"], err


def hypothesis(s, name, param):
    h = s.get("hypotheses")
    if not h:
        return None
    jk = h.get("jackknife_err") or {}
    err = jk.get(f"{param}_{name}", h[name]["values"][param]["err"])
    return {"value": h[name]["values"][param]["value"], "err": err, "p": h[name]["p_value"],
            "rejected": h[name]["rejected"]}


def pm(v, e, digits=2):
    return f"{v:.{digits}g} ± {e:.{digits}g}" if abs(v) < 0.1 or abs(v) >= 100 else f"{v:.{digits + 1}g} ± {e:.2g}"


def exps_text(s):
    parts = []
    for key in ("a", "b", "h"):
        e = exponent(s, key)
        if e:
            parts.append(f"{key} = {e[0]:.2f} ± {e[1]:.2f}")
    return ", ".join(parts) if parts else "no joint fit"


def ab_text(s):
    A, B = hypothesis(s, "A", "c"), hypothesis(s, "B", "k")
    if not A or not B:
        return "no hypothesis fit"
    return (f"A {'rejected' if A['rejected'] else 'not rejected'} (p = {A['p']:.1g}, c = {pm(A['value'], A['err'])}), "
            f"B {'rejected' if B['rejected'] else 'not rejected'} (p = {B['p']:.2g}, k = {pm(B['value'], B['err'])})")


LABEL = {"mu.1": "μ, one mode", "H.1": "H, one mode", "H.half": "H, half-relaxation slip",
         "mu.half": "μ, half-relaxation slip", "v.1": "velocity profile, one mode", "v.half": "velocity profile, x½"}


def v2_claim(s):
    n = len(s.get("points", []))
    a = exponent(s, "a")
    A = hypothesis(s, "A", "c")
    if n < 3 or not a or not A:
        return "not measured", f"{n} usable cases"
    a_one = within(a[0], a[1], 1.0)
    if not A["rejected"] and a_one:
        verdict = "holds"
    elif A["rejected"] and not a_one:
        verdict = "does not hold"
    else:
        verdict = "partly"
    return verdict, f"{n} cases: D ∝ V2^a P^b H^h with {exps_text(s)}; {ab_text(s)}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dir", type=Path)
    ap.add_argument("--params", type=Path, default=None, help="the fit's params.json (default DIR/../params.json)")
    ap.add_argument("--update", type=Path, default=None, help="replace the table between the verdict markers of FILE")
    ap.add_argument("--check", type=Path, default=None,
                    help="exit 1 when the table between the verdict markers of FILE is not this one")
    o = ap.parse_args()
    analysis = json.loads((o.dir / "analysis.json").read_text())
    params = json.loads((o.params or (o.dir.parent / "params.json")).read_text())
    S = analysis["scaling"]
    rows = []

    for measure, claim in (("mu.1", "μ relaxes over D_c ∝ V2 (eqs. 1, 3)"), ("H.1", "H relaxes over D_c ∝ V2 (eqs. 2, 3)")):
        verdict, text = v2_claim(S[measure])
        half = measure.split(".")[0] + ".half"
        hv, ht = v2_claim(S[half])
        rows.append((claim, verdict, f"{LABEL[measure]}: {text}. {LABEL[half]} ({hv}): {ht}"))

    kmu, kh = hypothesis(S["mu.1"], "B", "k"), hypothesis(S["H.1"], "B", "k")
    if kmu and kh:
        diff_err = math.hypot(kmu["err"], kh["err"])
        same = within(kmu["value"] - kh["value"], diff_err, 0.0)
        both_b = not kmu["rejected"] and not kh["rejected"]
        verdict = "holds" if same else ("partly: both over a slip ∝ H, with different k" if both_b else "does not hold")
        rows.append(("μ and H relax over the same D_c", verdict,
                     f"k_μ = {pm(kmu['value'], kmu['err'])} (μ.1) against k_H = {pm(kh['value'], kh['err'])} (H.1): "
                     f"ratio {kmu['value'] / kh['value']:.2f}, difference {(kmu['value'] - kh['value']) / diff_err:.1f} σ"))

    for key, target, claim in (("b", -0.5, "τ ∝ P^−1/2 (eq. 4)"), ("h", 1.0, "τ ∝ H (eq. 5)")):
        held, failed, loose, texts = [], [], [], []
        for m in ("mu.1", "H.1", "H.half", "v.1", "v.half"):
            e = exponent(S[m], key)
            if not e:
                continue
            if e[1] > LOOSE:
                loose.append(m)
            else:
                (held if within(e[0], e[1], target) else failed).append(m)
            texts.append(f"{m}: {key} = {e[0]:.2f} ± {e[1]:.2f}")
        if not texts:
            rows.append((claim, "not measured", "no joint fit fitted this exponent"))
            continue
        if not held and not failed:
            verdict = "not constrained"
        elif not failed:
            verdict = "holds" if not loose else f"holds for {', '.join(held)}"
        elif not held:
            verdict = "does not hold" if not loose else f"does not hold for {', '.join(failed)}"
        else:
            verdict = f"holds for {', '.join(held)}, not for {', '.join(failed)}"
        if loose and (held or failed):
            verdict += f"; {', '.join(loose)} not constrained (error > {LOOSE:g})"
        rows.append((claim, verdict, "; ".join(texts) + f" (target {target:g})"))

    texts, ok, bad = [], [], []
    for m in ("mu.1", "H.1", "v.1", "v.half"):
        A = hypothesis(S[m], "A", "c")
        if not A:
            continue
        if A["rejected"]:
            texts.append(f"{m}: A rejected (p = {A['p']:.1g}), its c = {pm(A['value'], A['err'])} is not a measurement")
            continue
        if A["err"] > LOOSE:
            texts.append(f"{m}: c = {pm(A['value'], A['err'])} (not constrained)")
            continue
        (ok if within(A["value"], math.hypot(A["err"], 0.1), 1.0) else bad).append(m)
        texts.append(f"{m}: c = {pm(A['value'], A['err'])}")
    verdict = "not measured" if not ok and not bad else ("holds" if not bad else ("does not hold" if not ok else "partly"))
    if not ok and not bad and texts:
        verdict = ("does not hold (A rejected for every measure)" if all("rejected" in t for t in texts)
                   else "not constrained")
    rows.append(("c = 1.0 ± 0.1 (eq. 6)", verdict, "; ".join(texts)))

    rows.append(length_row(analysis))

    s, s_err, phi, phi_err = params.get("s"), params.get("s_err"), params.get("phi"), params.get("phi_err")
    fit = params.get("mu_ss_fit") or {}
    if s is None and fit.get("points"):
        pts = fit["points"]
        Is, mus = [p["I"] for p in pts], [p["mu"] for p in pts]
        rows.append(("μ_ss = μ0 + s I^φ (eq. 14), φ ≈ 0.3", "not resolved",
                     f"{len(pts)} points over I = {min(Is):.1g} … {max(Is):.1g} with μ = {min(mus):.3f} … "
                     f"{max(mus):.3f}: the fit failed ({fit.get('error', 'no reason given')})"))
    elif s is None:
        rows.append(("μ_ss = μ0 + s I^φ (eq. 14), φ ≈ 0.3", "not measured", "no steady-law fit in params.json"))
    else:
        Is = [p["I"] for p in analysis.get("steady", [])]
        span = f"over I = {min(Is):.1g} … {max(Is):.1g}" if Is else ""
        if within(s, s_err, 0.0):
            verdict = "not resolved"
        else:
            verdict = "holds" if within(phi, phi_err, 0.3) else "does not hold"
        rows.append(("μ_ss = μ0 + s I^φ (eq. 14), φ ≈ 0.3", verdict,
                     f"{span}: μ0 = {params['mu0']:.3f} ± {params['mu0_err']:.3f}, s = {pm(s, s_err)}, φ = {pm(phi, phi_err)}"))

    lines = ["| claim of the paper | verdict | numbers (`scaling.csv`, jackknife errors over layers) |", "|---|---|---|"]
    lines += [f"| {c} | **{v}** | {t} |" for c, v, t in rows]
    table = "\n".join(lines)
    begin, end = "<!-- verdict:begin -->", "<!-- verdict:end -->"
    for path in (o.update, o.check):
        if path and (begin not in path.read_text() or end not in path.read_text()):
            sys.exit(f"campaign_verdict.py: {path} has no '{begin}' ... '{end}' block")
    if o.check:
        committed = o.check.read_text().split(begin, 1)[1].split(end, 1)[0].strip()
        if committed != table:
            print(f"campaign_verdict.py: the verdict table of {o.check} is not the one {o.dir} gives; rerun with "
                  f"--update {o.check}", file=sys.stderr)
            sys.exit(1)
        return
    if o.update:
        head, rest = o.update.read_text().split(begin, 1)
        o.update.write_text(head + begin + "\n" + table + "\n" + end + rest.split(end, 1)[1])
    print(table)


def length_row(analysis):
    claim = "L does not matter"
    cases = analysis["cases"]
    pairs = []
    for c in cases:
        if abs(c["L"] - 10.0) < 1e-9:
            continue
        for ref in cases:
            if (abs(ref["L"] - 10.0) < 1e-9 and ref["P"] == c["P"] and ref["H_target"] == c["H_target"]
                    and abs(ref["V2"] / c["V2"] - 1.0) < 1e-9):
                pairs.append((c, ref))
    if not pairs:
        return claim, "not measured", "no case at L ≠ 10 with an L = 10 partner"
    texts, same, differ = [], 0, 0
    for c, ref in pairs:
        for m in ("H.1", "mu.1", "v.1", "H.half", "v.half"):
            a, b = c["measures"].get(m), ref["measures"].get(m)
            if not a or not b or not a["usable"] or not b["usable"]:
                continue
            ea, eb = a["D_err_jackknife"], b["D_err_jackknife"]
            if ea is None or eb is None or not (math.isfinite(ea) and math.isfinite(eb)):  # fewer than 3 layers
                continue
            err = math.hypot(ea, eb)
            ok = within(a["D"] - b["D"], err, 0.0)
            same += ok
            differ += not ok
            texts.append(f"{m}: D = {pm(a['D'], ea)} at L = {c['L']:g} against {pm(b['D'], eb)} at L = 10 "
                         f"({(a['D'] - b['D']) / err:+.1f} σ)")
    if not texts:
        return claim, "not measured", "the L ≠ 10 cases have no usable measure with an error"
    verdict = "holds" if differ == 0 else ("does not hold" if same == 0 else "partly")
    head = f"P = {pairs[0][0]['P']:g}, H ≈ {pairs[0][0]['H_target']:g}, V2 = {pairs[0][0]['V2']:g}: "
    return claim, verdict, head + "; ".join(texts)


if __name__ == "__main__":
    main()
