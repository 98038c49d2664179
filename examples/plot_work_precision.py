#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Work-precision panels from `gouge bench slider`: one panel per case, log error against log wall time,
one line per method (points: rtol 1e-3 ... 1e-12; failed runs left out).

Usage: /usr/bin/python3 examples/plot_work_precision.py DIR   (reads DIR/work_precision.csv, writes
DIR/work_precision.png). Needs Debian's python3-matplotlib, hence /usr/bin/python3.
"""
import math
import sys

from plotting import plt, read_csv, run, save_png


def main(out):
    rows = read_csv(out / "work_precision.csv")
    cases = list(dict.fromkeys(r["case"] for r in rows))
    methods = list(dict.fromkeys(r["method"] for r in rows))
    ncol = 3
    nrow = math.ceil(len(cases) / ncol)
    fig, axes = plt.subplots(nrow, ncol, figsize=(5 * ncol, 4 * nrow), squeeze=False)
    markers = "os^vDx*"
    handles = {}
    for ax, case in zip(axes.flat, cases):
        for k, m in enumerate(methods):
            pts = [(float(r["wall_seconds"]), float(r["error"])) for r in rows
                   if r["case"] == case and r["method"] == m and r["status"] == "ok"
                   and float(r["error"]) > 0 and math.isfinite(float(r["error"]))]
            if not pts:
                continue
            t, e = zip(*pts)
            (line,) = ax.loglog([x * 1e6 for x in t], [max(y, 1e-16) for y in e], marker=markers[k % len(markers)],
                                ms=4, lw=1, color=f"C{k}", label=m)
            handles.setdefault(m, line)
        ax.axhline(1e-6, color="grey", lw=0.5, ls=":")
        ax.set_title(case)
        ax.set_xlabel("wall time per slip [us] (median)")
        ax.set_ylabel("error")
        ax.grid(True, which="major", lw=0.3)
    for ax in list(axes.flat)[len(cases):]:
        ax.axis("off")
    fig.legend(list(handles.values()), list(handles.keys()), loc="lower center", ncol=len(handles), fontsize=8)
    fig.suptitle("gouge bench slider: work-precision (error = max of stop-time, slip and trajectory errors)")
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    save_png(fig, out / "work_precision.png", dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(run("plot_work_precision", main, sys.argv, __doc__))
