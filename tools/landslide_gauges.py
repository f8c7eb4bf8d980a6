#!/usr/bin/python3
"""Wave gauges of the landslide-wave cases (Viroulet et al. 2014; cases/landslide_wave_case*_2d.toml)
against the laboratory record.

usage: tools/landslide_gauges.py RUN_DIR [RUN_DIR ...] [--record CSV] [--end T] [--png FILE]
                                 [--base RUN_DIR]

Reads each run's probes.csv (columns wg1..wg4: eta in m above the still water; the gauge's own
level at t = 0 is subtracted, since at a dp that does not divide H the water starts below H) and
reports, per gauge:
  crest    the leading crest: the first local maximum that reaches a third of the gauge's largest
           eta (value in cm, time in s);
  trough   the trough after it: the lowest eta between the first down-crossing of zero after the
           crest and the next up-crossing ("open" when the series ends first);
  arrival  the first time eta exceeds 10 % of the crest;
(a figure the record shows after the run's end reads "not reached");
  rms      the RMS of (run - record) over [0, T] on the record's times, over the record's crest.
The record (default: cases/reference/nthmp_bm5_case1_gauges.csv, case 1's four gauges every 0.01 s
to 2.0 s) is compared when a run is case 1 (H = 0.148 m, L = 0.11 m) or when --record is given;
each figure of the run is printed with its error against the record's.
With runs at three or more spacings of one case it prints the observed order of convergence of
every figure (from each three consecutive spacings; "-" where the differences change sign or
vanish; runs of one spacing are not a sweep). --png overlays every run on the record, one panel per
gauge. --base RUN_DIR (one of the runs) prints every other run's crests and troughs against it, in
per cent of the base's: the change a setting makes to the same model (issue 41 item 4: within 1 %).
"""
import csv
import math
import sys
import tomllib
from pathlib import Path

GAUGES = ["wg1", "wg2", "wg3", "wg4"]
ROOT = Path(__file__).resolve().parent.parent
CASE1_RECORD = ROOT / "cases/reference/nthmp_bm5_case1_gauges.csv"
QUANTITIES = [("crest", "cm"), ("t_crest", "s"), ("trough", "cm"), ("t_trough", "s"),
              ("arrival", "s"), ("rms", "")]


def run_series(run):
    """t (s) and eta (cm, above the gauge's level at t = 0) per gauge of a run."""
    rows = list(csv.DictReader(open(Path(run) / "probes.csv")))
    t = [float(r["time"]) for r in rows]
    out = {}
    for g in GAUGES:
        if rows and g in rows[0]:
            eta = [float(r[g]) for r in rows]
            out[g] = [100 * (e - eta[0]) for e in eta]
    return t, out


def record_series(path):
    rows = [l for l in Path(path).read_text().splitlines() if l.strip() and not l.startswith("#")]
    head = rows[0].split(",")
    cols = {g: next(k for k, h in enumerate(head) if h.lower().startswith(g)) for g in GAUGES}
    data = [[float(v) for v in r.split(",")] for r in rows[1:]]
    t = [d[0] for d in data]
    return t, {g: [d[c] for d in data] for g, c in cols.items()}


def interpolate(t, y, s):
    """y(t) at time s (linear; None outside t)."""
    if s < t[0] or s > t[-1]:
        return None
    lo, hi = 0, len(t) - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if t[mid] <= s:
            lo = mid
        else:
            hi = mid
    if t[hi] == t[lo]:
        return y[lo]
    w = (s - t[lo]) / (t[hi] - t[lo])
    return (1 - w) * y[lo] + w * y[hi]


def features(t, eta, end):
    """crest, its time, the trough after it, its time (None when not reached), whether the trough
    is closed, and the arrival time, over t <= end."""
    n = sum(1 for s in t if s <= end + 1e-9)
    t, eta = t[:n], eta[:n]
    nan = float("nan")
    finite = [e for e in eta if math.isfinite(e)]
    if len(finite) < 3:
        return dict(crest=nan, t_crest=nan, trough=nan, t_trough=nan, closed=False, arrival=nan)
    top = max(finite)
    k_c = eta.index(top)
    for k in range(1, len(eta) - 1):
        if eta[k] >= top / 3 and eta[k] >= eta[k - 1] and eta[k] >= eta[k + 1]:
            k_c = k
            break
    crest = eta[k_c]
    arrival = next((t[k] for k in range(len(eta)) if eta[k] > 0.1 * crest), nan)
    down = next((k for k in range(k_c, len(eta)) if eta[k] < 0), None)
    trough, t_trough, closed = nan, nan, False
    if down is not None:
        up = next((k for k in range(down, len(eta)) if eta[k] > 0), None)
        closed = up is not None
        seg = range(down, up if closed else len(eta))
        k_t = min(seg, key=lambda k: eta[k])
        trough, t_trough = eta[k_t], t[k_t]
        closed = closed or k_t < len(eta) - 1 - 2  # a minimum the series has left behind
    return dict(crest=crest, t_crest=t[k_c], trough=trough, t_trough=t_trough, closed=closed,
                arrival=arrival)


def rms_error(t, eta, rt, reta, end):
    """RMS of run - record on the record's times within [0, min(end, run's end)], and that span."""
    diffs, last = [], 0.0
    for s, r in zip(rt, reta):
        if s > end + 1e-9:
            break
        y = interpolate(t, eta, s)
        if y is None:
            continue
        diffs.append((y - r) ** 2)
        last = s
    return (math.sqrt(sum(diffs) / len(diffs)) if diffs else float("nan")), last


def observed_order(h, f):
    """order p of f(h) = f0 + C h^p through three (h, f), h decreasing; None where undefined."""
    if not h[0] > h[1] > h[2]:
        return None
    d1, d2 = f[0] - f[1], f[1] - f[2]
    if not (math.isfinite(d1) and math.isfinite(d2)) or d1 == 0 or d2 == 0 or (d1 > 0) != (d2 > 0):
        return None
    ratio = d1 / d2

    def g(p):  # (h0^p - h1^p) / (h1^p - h2^p) - ratio, increasing in p
        return (h[0] ** p - h[1] ** p) / (h[1] ** p - h[2] ** p) - ratio

    lo, hi = 0.05, 12.0
    if g(lo) > 0 or g(hi) < 0:
        return None
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        if g(mid) < 0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def fmt(v, unit):
    if v is None or not math.isfinite(v):
        return "-"
    return f"{v:.3f}" if unit in ("cm", "s") else f"{100 * v:.1f} %"


def main(argv):
    png, record_path, end, base = None, None, 2.0, None
    for flag in ("--png", "--record", "--end", "--base"):
        if flag in argv:
            k = argv.index(flag)
            if k + 1 >= len(argv):
                print(f"landslide_gauges: {flag} needs a value", file=sys.stderr)
                return 2
            val = argv[k + 1]
            argv = argv[:k] + argv[k + 2:]
            if flag == "--png":
                png = val
            elif flag == "--record":
                record_path = val
            elif flag == "--base":
                base = val
                if val not in argv:
                    argv.append(val)
            else:
                end = float(val)
    if not argv:
        print(__doc__)
        return 2
    status = 0
    runs = []
    for run in argv:
        for need in ("probes.csv", "case.toml"):
            if not (Path(run) / need).is_file():
                print(f"landslide_gauges: {run}: no {need} (not a run folder?)", file=sys.stderr)
                return 2
        case = tomllib.loads((Path(run) / "case.toml").read_text())
        geo = case.get("geometry", {})
        is_case1 = abs(geo.get("H", 0) - 0.148) < 1e-9 and abs(geo.get("L", 0) - 0.11) < 1e-9
        path = record_path or (CASE1_RECORD if is_case1 else None)
        record = record_series(path) if path else None
        t, gs = run_series(run)
        runs.append(dict(run=run, dp=case["dp"], key=(geo.get("H"), geo.get("L")), t=t, gs=gs,
                         record=record))
        name = f"{Path(run).name} (dp = {case['dp'] * 1000:g} mm, to t = {t[-1]:.3f} s)"
        print(name + (f", against {Path(path).name}" if record else ", no record"))
        cols = ["crest (cm)", "at (s)", "trough (cm)", "at (s)", "arrival (s)"]
        if record:
            print("  " + " " * 5 + "".join(f"{c + ': run, record, error':>33}" for c in cols)
                  + f"{'rms / crest':>12}")
        else:
            print("  " + " " * 5 + "".join(f"{c:>14}" for c in cols))
        res = {}
        for g, eta in gs.items():
            f = features(t, eta, end)
            line = f"  {g:5} "
            if record:
                rt, reta = record[0], record[1][g]
                m = features(rt, reta, end)
                # a feature the record shows after the run's end was not reached by the run
                # (the arrival is measured against the crest, so it needs the crest)
                for qs, tq in ((("crest", "t_crest", "arrival"), "t_crest"),
                               (("trough", "t_trough"), "t_trough")):
                    if not (m[tq] <= t[-1]):
                        for q in qs:
                            f[q] = float("nan")
                rms, span = rms_error(t, eta, rt, reta, end)
                f["rms"] = rms / m["crest"]
                f["rms_span"] = span

                def both(q, rel, note=""):
                    a, b = f[q], m[q]
                    run = f"{a:.3f}{note}" if math.isfinite(a) else "not reached"
                    err = "" if not math.isfinite(a) else (
                        f"{100 * (a / b - 1):+.1f} %" if rel else f"{a - b:+.3f}")
                    return f"{run:>12} {b:9.3f} {err:>10}"

                line += (both("crest", True) + both("t_crest", False)
                         + both("trough", True, "" if f["closed"] else " open")
                         + both("t_trough", False) + both("arrival", False)
                         + f"{100 * f['rms']:10.1f} %")
                f["err_crest"] = f["crest"] / m["crest"] - 1
                f["err_trough"] = f["trough"] / m["trough"] - 1
            else:
                f["rms"] = float("nan")
                tr = f"{f['trough']:.3f}" + ("" if f["closed"] else " open")
                line += (f"{f['crest']:14.3f}{f['t_crest']:14.3f}{tr:>14}"
                         f"{f['t_trough']:14.3f}{f['arrival']:14.3f}")
            print(line)
            res[g] = f
        runs[-1]["res"] = res
        if record:
            worst = max((abs(res[g][q]), g, q) for g in res for q in ("err_crest", "err_trough")
                        if math.isfinite(res[g][q]))
            print(f"  worst crest or trough: {worst[1]} {worst[2][4:]} {100 * worst[0]:.1f} % "
                  f"(issue 41's aim: 10 %); rms over 0-{min(end, t[-1]):.2f} s")
    # observed orders per case, from each three consecutive spacings
    by_case = {}
    for r in runs:
        by_case.setdefault(r["key"], []).append(r)
    for key, rs in by_case.items():
        rs = sorted(rs, key=lambda r: -r["dp"])
        distinct = []
        for r in rs:  # one run per spacing (the first given) makes the sweep
            if not distinct or r["dp"] < distinct[-1]["dp"]:
                distinct.append(r)
        rs = distinct
        if len(rs) < 3:
            continue
        print(f"observed orders (H, L = {key[0]}, {key[1]} m), spacings "
              + ", ".join(f"{r['dp'] * 1000:g}" for r in rs) + " mm")
        for k in range(len(rs) - 2):
            trio = rs[k:k + 3]
            h = [r["dp"] for r in trio]
            print(f"  from {', '.join(f'{x * 1000:g}' for x in h)} mm:")
            for g in GAUGES:
                if not all(g in r["res"] for r in trio):
                    continue
                cells = []
                for q, unit in QUANTITIES:
                    p = observed_order(h, [r["res"][g].get(q, float("nan")) for r in trio])
                    cells.append(f"{q} {'-' if p is None else f'{p:.2f}'}")
                print(f"    {g}: " + ", ".join(cells))
    if base is not None:
        b = next(r for r in runs if r["run"] == base)
        print(f"against {Path(base).name} (run / base - 1, per cent: a deeper trough is +)")
        for r in runs:
            if r is b:
                continue
            cells = []
            for g in GAUGES:
                if g in r["res"] and g in b["res"]:
                    for q in ("crest", "trough"):
                        x, y = r["res"][g].get(q, float("nan")), b["res"][g].get(q, float("nan"))
                        d = 100 * (x / y - 1) if math.isfinite(x) and math.isfinite(y) and y else float("nan")
                        cells.append(f"{g} {q} {d:+.1f}")
            print(f"  {Path(r['run']).name}: " + ", ".join(cells))
    if png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(len(GAUGES), 1, figsize=(7, 9), sharex=True)
        record = next((r["record"] for r in runs if r["record"]), None)
        for ax, g in zip(axes, GAUGES):
            if record:
                ax.plot(record[0], record[1][g], "k-", lw=1.5, label="measured (Viroulet et al. 2014)")
            for r in runs:
                if g in r["gs"]:
                    ax.plot(r["t"], r["gs"][g], lw=1, label=f"{Path(r['run']).name}, dp {r['dp'] * 1000:g} mm")
            ax.set_ylabel(f"{g}: eta (cm)")
            ax.set_xlim(0, end)
            ax.grid(alpha=0.3)
        axes[0].legend(fontsize=7)
        axes[-1].set_xlabel("t (s) after the gate starts to lift")
        fig.tight_layout()
        fig.savefig(png, dpi=120)
        print(f"wrote {png}")
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
