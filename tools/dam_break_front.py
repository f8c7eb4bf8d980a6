#!/usr/bin/python3
"""Dam-break surge front against Martin & Moyce (1952).

usage: tools/dam_break_front.py RUN_DIR [RUN_DIR ...] [--png FILE]

Reads probes.csv ('front' column) of each run, prints Z = x/a at the measured times
T = t sqrt(2g/a) with the relative error, and optionally plots all runs with the experiment.
The column width a is read from each run's case.toml ([geometry] a).
"""
import csv
import math
import sys
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def reference():
    rows = [l for l in (ROOT / "cases/reference/martin_moyce_1952.csv").read_text().splitlines()
            if l and not l.startswith("#") and not l.startswith("T")]
    return [tuple(map(float, r.split(","))) for r in rows]


def front_curve(run):
    case = tomllib.loads((Path(run) / "case.toml").read_text())
    a, dp = case["geometry"]["a"], case["dp"]
    s = math.sqrt(2 * 9.81 / a)
    rows = list(csv.DictReader(open(Path(run) / "probes.csv")))
    return a / dp, [float(r["time"]) * s for r in rows], [float(r["front"]) / a for r in rows]


def at(T, Ts, Zs):
    for k in range(1, len(Ts)):
        if Ts[k - 1] <= T <= Ts[k]:
            w = (T - Ts[k - 1]) / (Ts[k] - Ts[k - 1])
            return (1 - w) * Zs[k - 1] + w * Zs[k]
    return float("nan")


def main(argv):
    png = None
    if "--png" in argv:
        png = argv[argv.index("--png") + 1]
        argv = argv[:argv.index("--png")] + argv[argv.index("--png") + 2:]
    ref = reference()
    curves = [front_curve(r) for r in argv]
    print("T      M&M Z  " + "  ".join(f"a/dp={n:.0f} (err)" for n, _, _ in curves))
    for T, Z in ref:
        if T > 3.2:
            break
        cells = [f"{at(T, Ts, Zs):6.3f} ({100 * (at(T, Ts, Zs) - Z) / Z:+5.1f}%)" for _, Ts, Zs in curves]
        print(f"{T:5.3f}  {Z:5.3f}  " + "  ".join(cells))
    if png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(5, 3.6))
        ax.plot(*zip(*ref), "ko", label="Martin & Moyce (1952)")
        for n, Ts, Zs in curves:
            ax.plot(Ts, Zs, label=f"GeoSPH a/dp = {n:.0f}")
        ax.set_xlabel("T = t sqrt(2g/a)")
        ax.set_ylabel("Z = x/a")
        ax.set_xlim(0, 3.5)
        ax.set_ylim(1, 4.2)
        ax.legend()
        fig.tight_layout()
        fig.savefig(png, dpi=120)
        print("wrote", png)


if __name__ == "__main__":
    main(sys.argv[1:])
