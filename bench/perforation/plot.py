#!/usr/bin/env python3
"""Error against run time for the perforation runs of results.csv (collect.py).

  plot.py results.csv results.png

Left: the relative error against the experiment of V_R, hole diameter and M_L (colours), against the
loop time x ranks (core-seconds), one marker per method (our finite elements, MACHDYN TLSPH, PERI;
bench/peers). Right: the relative difference of V_R and of the hole from the finest run of the same
method (the most elements or particles, then the smallest time step factor), to show convergence
without the experiment.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

TEXT = {"log", "method"}
MARKERS = {"crushable FE": "o", "MACHDYN TLSPH": "s", "PERI": "^"}
COLOURS = {"V_R": "tab:blue", "hole": "tab:orange", "M_L": "tab:green"}


def number(v):
    return float(v) if v not in ("", None) else float("nan")


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with open(sys.argv[1]) as f:
        rows = [{k: (v if k in TEXT else number(v)) for k, v in r.items()} for r in csv.DictReader(f)]
    if not rows:
        sys.exit("no runs in " + sys.argv[1])
    for r in rows:
        r.setdefault("method", "crushable FE")
        r["method"] = r["method"] or "crushable FE"
        r["cost"] = r["loop_s"] * r["ranks"]
    methods = [m for m in MARKERS if any(r["method"] == m for r in rows)]
    methods += sorted({r["method"] for r in rows} - set(methods))
    fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.8))
    for m in methods:
        mine = [r for r in rows if r["method"] == m]
        marker = MARKERS.get(m, "x")
        for key, colour in COLOURS.items():
            a.scatter([r["cost"] for r in mine], [abs(r["err_" + key]) for r in mine], marker=marker,
                      facecolors="none" if marker != "x" else colour, edgecolors=colour, color=colour,
                      label=f"{key}, {m}")
        for r in mine:
            size = f"{r['elements'] / 1000:.0f}k" if r["elements"] >= 1000 else f"{r['elements']:.0f}"
            a.annotate(f"{size}, {r['safety']:g}", (r["cost"], abs(r["err_V_R"])), fontsize=6)
        finest = max(mine, key=lambda r: (r["elements"], -r["safety"]))
        others = [r for r in mine if r is not finest]
        for key, colour in (("V_R", COLOURS["V_R"]), ("hole", COLOURS["hole"])):
            b.scatter([r["cost"] for r in others],
                      [abs(r[key] - finest[key]) / max(abs(finest[key]), 1e-30) for r in others],
                      marker=marker, facecolors="none", edgecolors=colour,
                      label=f"{key}, {m} (finest {finest['elements'] / 1000:.0f}k)")
    a.axhline(0.1, color="grey", lw=0.5, ls=":")
    a.set_xscale("log")
    a.set_yscale("log")
    a.set_xlabel("loop time x ranks (core-s)")
    a.set_ylabel("|relative error| against the experiment")
    a.set_title("against experiment (Table 3); labels: elements or particles, dt factor", fontsize=9)
    a.legend(fontsize=6, ncol=len(methods))
    if len(rows) > len(methods):    # some method has more than its finest run: log axes have data
        b.set_xscale("log")
        b.set_yscale("log")
    else:
        b.text(0.5, 0.5, "one run per method: nothing to compare", ha="center", transform=b.transAxes)
    b.set_xlabel("loop time x ranks (core-s)")
    b.set_ylabel("|relative difference| from the method's finest run")
    b.set_title("against each method's finest run", fontsize=9)
    if len(rows) > len(methods):
        b.legend(fontsize=6)
    fig.tight_layout()
    fig.savefig(sys.argv[2], dpi=120)


if __name__ == "__main__":
    main()
