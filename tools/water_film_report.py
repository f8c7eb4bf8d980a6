#!/usr/bin/python3
"""Post-processing of the water-film models (cases/water_film/model_*_2d.toml, issue 16).

  tools/water_film_report.py RUN_DIR [--sections A,B] [--no-png]
  tools/water_film_report.py --compare OUT.png RUN_DIR...   (the top layer's downslope displacement
                                                              at the four sections, one panel per run)

Writes into RUN_DIR:
  sections.csv      vertical effective stress -sigma'_yy on sections A and B, first and last
                    snapshot: its kernel (Shepard) mean over the soil every dp / 2 of depth below the
                    section's lattice column top, with the analytic line: the weight of the layers above, gamma z above the water
                    table and gamma' z below it (unit weights from the case's materials)
  sections.png      the profiles (and the particles' own values within dp / 2 of the section) against
                    the analytic line
  displacement.csv  the top layer's and the sand's mean horizontal displacement at sections A, C, D, B
                    against time (the case's displacement probes), downslope positive
  displacement.png  the same, plotted
and prints, per section and snapshot, the largest and the mean deviation from the analytic line away
from the surface, the layer interfaces and the floor (4 h, twice the kernel support), the largest displacement of any
soil particle in the last snapshot, and (Models 03, 04) the film layer's mean drift and speed along the slope there
with the largest displacement of the soil outside it. Exit status 1 when the run folder is incomplete.
"""
import argparse
import csv
import glob
import os
import sys
import tomllib

try:
    import h5py
    import numpy as np
except ImportError as e:  # Debian: apt-get install python3-h5py (numpy comes with it)
    sys.exit(f"water_film_report.py needs h5py and numpy ({e}): apt-get install python3-h5py")


def read_case(run):
    with open(os.path.join(run, "case.toml"), "rb") as f:
        return tomllib.load(f)


def surface(g, x):
    return g["y0"] + g["slope"] * np.clip(x - g["x0"], 0.0, g["x1"] - g["x0"])


def soil_materials(case):
    """The soil materials' tables in the snapshot's material numbering (soil materials in name
    order, as the case reader numbers them)."""
    mats = case["materials"]
    return [mats[n] for n in sorted(mats) if mats[n].get("model") in ("drucker_prager", "film")]


def soil_densities(case):
    """(dry, buoyant or None) density of each soil material, numbered as soil_materials."""
    mats = case["materials"]
    rho_w = next((m.get("density", 1000.0) for m in mats.values() if m.get("model") == "tait"), 1000.0)
    out = []
    for m in soil_materials(case):
        if "grain_density" in m:
            n, rg = m["porosity"], m["grain_density"]
            out.append(((1 - n) * rg, (1 - n) * (rg - rho_w)))
        else:
            out.append((m.get("density", 1000.0), None))
    return out


def layers_of_column(path, xs, dp, dens):
    """The layers of the section's lattice column at the start, top down: [(thickness, dry, wet)],
    a boundary half way between the last particle of one material and the first of the next."""
    with h5py.File(path, "r") as f:
        x, kind, mat = f["position"][:], f["kind"][:], f["material"][:]
    sel = (kind == 1) & (np.abs(x[:, 0] - xs) <= 0.5 * dp)
    y, m = x[sel, 1], mat[sel]
    order = np.argsort(-y)
    y, m = y[order], m[order]
    top = y[0] + 0.5 * dp
    layers, start = [], top
    for k in range(1, len(y) + 1):
        if k == len(y) or m[k] != m[k - 1]:
            end = y[k - 1] - 0.5 * dp
            layers.append((start - end,) + dens[m[k - 1]])
            start = end
    return layers


def analytic(depth, layers, water_depth, gmag):
    """sigma'_v at each depth: the integral of the unit weight above, buoyant below the water table."""
    out = np.zeros_like(depth)
    for k, z in enumerate(depth):
        s, top = 0.0, 0.0
        for thick, dry, wet in layers:
            lo, hi = top, min(top + thick, z)
            if hi > lo:
                above = max(0.0, min(hi, water_depth) - lo)  # part of the layer above the water table
                below = (hi - lo) - above
                s += gmag * (dry * above + (wet if wet is not None else dry) * below)
            top += thick
            if top >= z:
                break
        out[k] = s
    return out


def snapshots(run):
    files = sorted(glob.glob(os.path.join(run, "particles_*.h5")))
    if not files:
        sys.exit(f"{run}: no snapshots (particles_*.h5): run the case first")
    return files[0], files[-1]


def wendland(r, h):
    q = r / h
    return np.where(q < 2, 7 / (4 * np.pi * h * h) * (1 - q / 2) ** 4 * (2 * q + 1), 0.0)


def smoothed(path, xs, ys_points, h):
    """Shepard (kernel) mean of -sigma_yy over the soil at points (xs, y): the SPH field value there."""
    with h5py.File(path, "r") as f:
        x, kind, stress = f["position"][:], f["kind"][:], f["stress"][:]
        vol = f["mass"][:] / f["density"][:]
    near = (kind == 1) & (np.abs(x[:, 0] - xs) < 2 * h)
    x, sv, vol = x[near], -stress[near, 3], vol[near]
    out = np.empty_like(ys_points)
    for k, y in enumerate(ys_points):
        w = vol * wendland(np.hypot(x[:, 0] - xs, x[:, 1] - y), h)
        out[k] = (w * sv).sum() / w.sum() if w.sum() > 0 else np.nan
    return out


def column(path, xs, dp):
    with h5py.File(path, "r") as f:
        x, kind, stress = f["position"][:], f["kind"][:], f["stress"][:]
        disp = f["displacement"][:] if "displacement" in f else None
        t = float(f.attrs["time"])
    soil = kind == 1  # Kind: 0 wall, 1 soil, 2 fluid
    sel = soil & (np.abs(x[:, 0] - xs) <= 0.5 * dp)
    fluid = (kind == 2) & (np.abs(x[:, 0] - xs) <= 0.5 * dp)
    water_top = x[fluid, 1].max() + 0.5 * dp if fluid.any() else -1e9
    largest = float(np.sqrt((disp[soil] ** 2).sum(axis=1)).max()) if disp is not None else float("nan")
    soil_top = x[sel, 1].max() + 0.5 * dp
    return t, x[sel, 1], -stress[sel, 3], water_top, largest, soil_top  # Tensor6: xx xy xz yy yz zz


def film_state(path, case):
    """The film layer on the slope (reference x0 < X < x1) in one snapshot: its time, the film's
    mean downslope displacement and velocity (along -x, m and m/s), and the largest displacement of
    any other soil particle; None when the case has no film."""
    films = [k for k, m in enumerate(soil_materials(case)) if m.get("model") == "film"]
    if not films:
        return None
    g = case["geometry"]
    with h5py.File(path, "r") as f:
        x, X, kind, mat, v = (f[k][:] for k in ("position", "reference_position", "kind", "material", "velocity"))
        t = float(f.attrs["time"])
    soil = kind == 1
    film = soil & np.isin(mat, films)
    on_slope = film & (X[:, 0] > g["x0"]) & (X[:, 0] < g["x1"])
    others = soil & ~film
    largest = float(np.hypot(*(x - X)[others, :2].T).max()) if others.any() else float("nan")
    return t, -float((x - X)[on_slope, 0].mean()), -float(v[on_slope, 0].mean()), largest


def read_probes(run):
    with open(os.path.join(run, "probes.csv")) as f:
        rd = csv.DictReader(f)
        probes = {k: [] for k in rd.fieldnames}
        for r in rd:
            for k in rd.fieldnames:
                probes[k].append(float(r[k]))
    return {k: np.array(v) for k, v in probes.items()}


def pyplot():
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit("water_film_report.py: the PNGs need matplotlib (apt-get install python3-matplotlib); "
                 "--no-png writes the CSV files only")
    return plt


def compare(png, runs):
    plt = pyplot()
    fig, axes = plt.subplots(1, len(runs), figsize=(3.6 * len(runs), 3.6), sharey=True)
    for ax, run in zip(np.atleast_1d(axes), runs):
        if not os.path.isfile(os.path.join(run, "probes.csv")):
            sys.exit(f"{run}: no probes.csv (run the case first)")
        p = read_probes(run)
        for s, colour in zip("ACDB", ("tab:blue", "tab:orange", "tab:green", "tab:red")):
            ax.plot(p["time"], -1e3 * p[f"top_{s}"], color=colour, label=f"{s} top layer")
            ax.plot(p["time"], -1e3 * p[f"below_{s}"], ":", color=colour, label=f"{s} sand below")
        ax.set_title(os.path.basename(os.path.normpath(run)), fontsize=9)
        ax.set_xlabel("time (s)")
        ax.grid(alpha=0.3)
    np.atleast_1d(axes)[0].set_ylabel("downslope displacement (mm)")
    np.atleast_1d(axes)[0].legend(fontsize=6, ncol=2)
    fig.tight_layout()
    fig.savefig(png, dpi=110)


def main():
    if len(sys.argv) > 2 and sys.argv[1] == "--compare":
        compare(sys.argv[2], sys.argv[3:])
        return
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--sections", default="A,B")
    ap.add_argument("--no-png", action="store_true")
    a = ap.parse_args()
    if not os.path.isfile(os.path.join(a.run, "case.toml")):
        sys.exit(f"{a.run}: no case.toml (not a GeoSPH run folder)")
    case = read_case(a.run)
    g, dp = case["geometry"], float(case["dp"])
    gmag = abs(case["gravity"][1])
    h = case["derived"]["smoothing_length"]
    dens = soil_densities(case)
    first, last = snapshots(a.run)
    rows, plots = [], {}
    for sec in a.sections.split(","):
        xs = g["x" + sec]
        # depth below the soil's top in the section's lattice column at the start (within dp / 2 of
        # the sloping surface of the case's geometry)
        ys = column(first, xs, dp)[5]
        layers = layers_of_column(first, xs, dp, dens)
        interfaces = [0.0]
        for thick, _, _ in layers[:-1]:
            interfaces.append(interfaces[-1] + thick)
        for label, path in (("start", first), ("end", last)):
            t, y, sv, water_top, largest, _ = column(path, xs, dp)
            water_depth = ys - water_top if water_top > -1e8 else 1e9
            # the kernel-smoothed profile every dp / 2 (compared), and the particles' own values
            zs = np.arange(0.25 * dp, ys, 0.5 * dp)
            sm = smoothed(path, xs, ys - zs, h)
            ref = analytic(zs, layers, water_depth, gmag)
            keep = np.ones_like(zs, dtype=bool)
            for z in interfaces + [ys]:  # the surface, the interfaces and the floor (depth ys)
                keep &= np.abs(zs - z) > 4 * h
            err = (sm - ref)[keep] / ref[keep]
            if err.size == 0:  # a coarse spacing: every depth lies within 4 h of a boundary
                print(f"{a.run}: section {sec} (x = {xs} m), {label} (t = {t:.2f} s): no depth lies "
                      f"4 h = {4 * h:.2f} m away from the surface, the interfaces and the floor: nothing compared")
            else:
                worst = err[np.argmax(np.abs(err))]
                print(f"{a.run}: section {sec} (x = {xs} m), {label} (t = {t:.2f} s): smoothed sigma'_v "
                      f"within {100 * worst:+.1f} % (mean {100 * err.mean():+.1f} %) of the analytic line at "
                      f"{keep.sum()} depths away from the surface, the interfaces and the floor")
            if label == "end":
                print(f"{a.run}: largest soil displacement at t = {t:.2f} s: {1e3 * largest:.1f} mm")
            plots[(sec, label)] = (ys - y, sv, zs, sm, ref, t, interfaces)
            for d, s, r, k in zip(zs, sm, ref, keep):
                rows.append([sec, label, f"{t:.4f}", f"{d:.4f}", f"{s:.6g}", f"{r:.6g}", int(k)])
    fs = film_state(last, case)
    if fs is not None:
        t, drift, speed, others = fs
        print(f"{a.run}: the film layer on the slope at t = {t:.2f} s: {1e3 * drift:.1f} mm downslope on average, "
              f"moving at {1e3 * speed:.1f} mm/s; largest displacement of the other soil {1e3 * others:.1f} mm")
    with open(os.path.join(a.run, "sections.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["section", "snapshot", "time", "depth_m", "sigma_v_eff_smoothed_Pa", "analytic_Pa", "compared"])
        w.writerows(rows)
    # displacement against time from the probes
    probes = read_probes(a.run)
    secs = [s for s in "ACDB" if f"top_{s}" in probes]
    with open(os.path.join(a.run, "displacement.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["time"] + [f"{p}_{s}_downslope_m" for s in secs for p in ("top", "below")])
        for k, t in enumerate(probes["time"]):
            w.writerow([f"{t:.4f}"] + [f"{-probes[f'{p}_{s}'][k]:.6g}" for s in secs for p in ("top", "below")])
    for s in secs:
        top, below = -np.array(probes[f"top_{s}"]), -np.array(probes[f"below_{s}"])
        print(f"{a.run}: section {s}: top layer moved {1e3 * top[-1]:.1f} mm downslope (largest "
              f"{1e3 * top.max():.1f} mm), the sand below {1e3 * below[-1]:.1f} mm (largest {1e3 * np.abs(below).max():.1f} mm)")
    if a.no_png:
        return
    plt = pyplot()
    sec_list = a.sections.split(",")
    fig, axes = plt.subplots(1, len(sec_list), figsize=(4.5 * len(sec_list), 5), sharey=True)
    for ax, sec in zip(np.atleast_1d(axes), sec_list):
        for label, colour in (("start", "tab:blue"), ("end", "tab:orange")):
            depth, sv, zs, sm, ref, t, interfaces = plots[(sec, label)]
            ax.plot(sv / 1e3, depth, ".", color=colour, ms=3, alpha=0.6, label=f"particles t = {t:.1f} s")
            ax.plot(sm / 1e3, zs, "-", color=colour, lw=1.2, label=f"kernel mean t = {t:.1f} s")
        ax.plot(ref / 1e3, zs, "k--", lw=1, label="analytic")
        for z in interfaces[1:]:
            ax.axhline(z, color="grey", lw=0.5)
        ax.set_title(f"section {sec} (x = {g['x' + sec]} m)")
        ax.set_xlabel("vertical effective stress (kPa)")
        ax.grid(alpha=0.3)
    np.atleast_1d(axes)[0].set_ylabel("depth below the surface (m)")
    np.atleast_1d(axes)[0].invert_yaxis()
    np.atleast_1d(axes)[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.run, "sections.png"), dpi=120)
    fig, ax = plt.subplots(figsize=(7, 4))
    t = np.array(probes["time"])
    for s, colour in zip(secs, ("tab:blue", "tab:orange", "tab:green", "tab:red")):
        ax.plot(t, -1e3 * np.array(probes[f"top_{s}"]), color=colour, label=f"{s}: top layer")
        ax.plot(t, -1e3 * np.array(probes[f"below_{s}"]), "--", color=colour, label=f"{s}: sand below")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("downslope displacement (mm)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(os.path.join(a.run, "displacement.png"), dpi=120)


if __name__ == "__main__":
    main()
