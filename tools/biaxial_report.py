#!/usr/bin/env python3
"""Biaxial (2D) or triaxial (3D) test report from a GeoSPH output folder (cases/dem/biaxial_2d.toml,
cases/dem/triaxial_3d.toml; probes height, width, [depth], sigma_axial, sigma_lateral, coordination,
fabric_lateral, fabric_axial, porosity).

Writes OUT/biaxial.csv (axial strain, mobilised friction angle, volumetric strain, mechanical
coordination number, fabric anisotropy) and OUT/biaxial.png, and prints the peak and critical-state
friction angles, the dilation angle at the peak and the shear-band inclination, next to
Coulomb's 45 + phi/2, Roscoe's 45 + psi/2 and Arthur's 45 + (phi + psi)/4.

Conventions: compression positive; 2D (plane) Mohr circle sin(phi) = (s1 - s3) / (s1 + s3);
strains from the box walls, e_1 axial, e_v = -dA/A0; dilation sin(psi) = -de_v / d(e_1 - e_3).
The band: grains' displacement increments between two late snapshots, a displacement gradient
fitted over each grain's neighbours, the grains of the largest shear strain, and the direction
along which they line up most sharply.
Usage: biaxial_report.py OUT [--start T] [--label NAME]   (T: when the shear starts, default from
OUT/case.toml [dem] preparation_end)
"""
import argparse, csv, glob, math, os, re, sys

# The curves and angles need only the standard library (the ctest runs on a bare Python); the band
# and the plots need numpy, scipy, h5py and matplotlib (Debian: python3-scipy python3-h5py
# python3-matplotlib).


def read_probes(out):
    rows = list(csv.DictReader(open(os.path.join(out, "probes.csv"))))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def preparation_end(out):
    text = open(os.path.join(out, "case.toml")).read()
    m = re.search(r"\[dem\][^\[]*?preparation_end\s*=\s*([0-9.eE+-]+)", text, re.S)
    return float(m.group(1)) if m else 0.0


def curves(p, t0):
    keep = [k for k, t in enumerate(p["time"]) if t >= t0 - 1e-9]
    col = lambda name: [p[name][k] for k in keep]
    H, W = col("height"), col("width")
    Dp = col("depth") if "depth" in p else [1.0] * len(H)  # 3D: the third edge of the box
    e1 = [-(h - H[0]) / H[0] for h in H]
    e3 = [-(w - W[0]) / W[0] for w in W]
    V0 = H[0] * W[0] * Dp[0]
    ev = [-(h * w * dd - V0) / V0 for h, w, dd in zip(H, W, Dp)]
    s1, s3 = col("sigma_axial"), col("sigma_lateral")
    phi = [math.degrees(math.asin(max(-1.0, min(1.0, (a - b) / (a + b))))) for a, b in zip(s1, s3)]
    lat, axl = ("fabric_lateral", "fabric_axial") if "fabric_axial" in p else ("fabric_xx", "fabric_yy")
    fab = [(y - x) / (y + x) if y + x > 0 else 0.0 for x, y in zip(col(lat), col(axl))]
    return dict(time=col("time"), e1=e1, e3=e3, ev=ev, phi=phi, s1=s1, s3=s3, Z=col("coordination"),
                fabric=fab, porosity=col("porosity"))


def smooth(y, n):  # running mean over n points, edges padded
    if n < 2:
        return list(y)
    h = n // 2
    pad = [y[0]] * h + list(y) + [y[-1]] * (n - 1 - h)
    return [sum(pad[k:k + n]) / n for k in range(len(y))]


def slope(x, y):  # least-squares slope
    mx, my = sum(x) / len(x), sum(y) / len(y)
    sxx = sum((a - mx) ** 2 for a in x)
    return sum((a - mx) * (b - my) for a, b in zip(x, y)) / sxx if sxx > 0 else 0.0


def band_angle(out, t_a, t_b):
    import h5py
    import numpy as np
    snaps = sorted(glob.glob(os.path.join(out, "particles_*.h5")))
    times = []
    for f in snaps:
        with h5py.File(f, "r") as h:
            times.append(float(h.attrs["time"]))
    ia = int(np.argmin(np.abs(np.array(times) - t_a)))
    ib = int(np.argmin(np.abs(np.array(times) - t_b)))
    def load(f):
        with h5py.File(f, "r") as h:
            ids = np.array(h["id"][:]).ravel()
            x = np.array(h["position"][:])[:, :2]
            r = np.array(h["radius"][:]).ravel()
        order = np.argsort(ids)
        return x[order], r[order]
    xa, r = load(snaps[ia])
    xb, _ = load(snaps[ib])
    u = xb - xa
    d = 2 * r.mean()
    # displacement gradient per grain, least squares over neighbours within 3 d
    from scipy.spatial import cKDTree
    tree = cKDTree(xa)
    gam = np.zeros(len(xa))
    for i, nb in enumerate(tree.query_ball_point(xa, 3 * d)):
        nb = [j for j in nb if j != i]
        if len(nb) < 4:
            continue
        X = xa[nb] - xa[i]
        U = u[nb] - u[i]
        G, *_ = np.linalg.lstsq(X, U, rcond=None)  # U = X G: G[k, l] = d u_l / d x_k
        g = G.T
        e = 0.5 * (g + g.T)
        gam[i] = math.sqrt(((e[0, 0] - e[1, 1]) / 2) ** 2 + e[0, 1] ** 2)  # max shear strain / 2 ... radius
    # inner grains only (walls disturb the fit)
    lo, hi = xa.min(axis=0) + 3 * d, xa.max(axis=0) - 3 * d
    inner = np.all((xa > lo) & (xa < hi), axis=1)
    cut = np.quantile(gam[inner], 0.85)
    pts = xa[inner & (gam >= cut)]
    best, best_score = None, -1
    for th in np.arange(1.0, 180.0, 0.5):
        t = math.radians(th)
        normal = np.array([-math.sin(t), math.cos(t)])
        proj = pts @ normal
        hist, _ = np.histogram(proj, bins=np.arange(proj.min(), proj.max() + 2 * d, 2 * d))
        score = hist.max() / len(pts)
        if score > best_score:
            best, best_score = th, score
    angle = best if best <= 90 else 180 - best
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(4, 7))
        sc = ax.scatter(xa[:, 0], xa[:, 1], c=gam, s=4, cmap="magma", vmax=np.quantile(gam, 0.98))
        t = math.radians(best)
        c0 = pts.mean(axis=0)
        L = xa[:, 1].max() - xa[:, 1].min()
        ax.plot([c0[0] - L * math.cos(t), c0[0] + L * math.cos(t)], [c0[1] - L * math.sin(t), c0[1] + L * math.sin(t)],
                "c--", lw=1)
        ax.set_xlim(xa[:, 0].min(), xa[:, 0].max())
        ax.set_ylim(xa[:, 1].min(), xa[:, 1].max())
        ax.set_aspect("equal")
        fig.colorbar(sc, label="shear strain increment")
        ax.set_title(f"band {angle:.1f} deg")
        fig.tight_layout()
        fig.savefig(os.path.join(out, "band.png"), dpi=110)
    except ImportError:
        pass
    return angle, best_score, times[ia], times[ib]


def main(argv=None):
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--start", type=float, default=None)
    ap.add_argument("--label", default=None)
    ap.add_argument("--no-band", action="store_true")
    ap.add_argument("--band-strain", type=float, nargs=2, default=None,
                    help="axial strains between which the band is read (default: the softening, from the peak to "
                         "where the friction angle first comes within 1 deg of the critical state's)")
    a = ap.parse_args(argv)
    t0 = a.start if a.start is not None else preparation_end(a.out)
    c = curves(read_probes(a.out), t0)
    n = max(1, len(c["e1"]) // 40)
    phi_s = smooth(c["phi"], n)
    k_peak = max(range(len(phi_s)), key=lambda k: phi_s[k])
    last = [f for f, e in zip(c["phi"], c["e1"]) if e >= 0.75 * c["e1"][-1]]
    phi_peak, phi_cs = phi_s[k_peak], sum(last) / len(last)
    gamma = [a - b for a, b in zip(c["e1"], c["e3"])]
    lo, hi = max(0, k_peak - 2 * n), min(len(gamma) - 1, k_peak + 2 * n)
    dev = slope(gamma[lo:hi + 1], c["ev"][lo:hi + 1])
    psi = math.degrees(math.asin(max(-1.0, min(1.0, -dev))))
    ev_end = c["ev"][-1]
    with open(os.path.join(a.out, "biaxial.csv"), "w") as f:
        w = csv.writer(f)
        w.writerow(["axial_strain", "friction_angle_deg", "volumetric_strain", "coordination", "fabric_anisotropy",
                    "sigma_axial", "sigma_lateral", "porosity"])
        for k in range(len(c["e1"])):
            w.writerow([f"{c['e1'][k]:.6f}", f"{c['phi'][k]:.4f}", f"{c['ev'][k]:.6f}", f"{c['Z'][k]:.4f}",
                        f"{c['fabric'][k]:.5f}", f"{c['s1'][k]:.1f}", f"{c['s3'][k]:.1f}", f"{c['porosity'][k]:.5f}"])
    label = a.label or os.path.basename(os.path.normpath(a.out))
    print(f"{label}: porosity at the start of shear {c['porosity'][0]:.4f}; peak friction angle {phi_peak:.1f} deg "
          f"at axial strain {c['e1'][k_peak]:.3f}; critical state (last quarter) {phi_cs:.1f} deg; dilation angle at "
          f"the peak {psi:.1f} deg; volumetric strain at the end {ev_end:+.4f} ({'dilated' if ev_end < 0 else 'contracted'})")
    res = dict(phi_peak=phi_peak, phi_cs=phi_cs, psi=psi, ev_end=ev_end, e_peak=c["e1"][k_peak], curves=c)
    if not a.no_band:
        import numpy as np
        if a.band_strain:
            ea, eb = a.band_strain
        else:
            after = [k for k in range(k_peak + 1, len(phi_s)) if phi_s[k] <= phi_cs + 1.0]
            ea = c["e1"][k_peak]
            eb = c["e1"][after[0]] if after else c["e1"][-1]
            eb = max(eb, ea + 0.04)  # a band needs some strain to show
        t_a = float(np.interp(ea, c["e1"], c["time"]))
        t_b = float(np.interp(eb, c["e1"], c["time"]))
        ang, score, ta, tb = band_angle(a.out, t_a, t_b)
        coulomb, roscoe, arthur = 45 + phi_peak / 2, 45 + psi / 2, 45 + (phi_peak + psi) / 4
        print(f"{label}: shear band at {ang:.1f} deg from the horizontal (axial strain {ea:.3f} .. {eb:.3f}, snapshots t = {ta:.3f} .. {tb:.3f} s, "
              f"{100 * score:.0f} % of the most sheared grains in one 2 d strip); Coulomb 45 + phi/2 = {coulomb:.1f}, "
              f"Arthur {arthur:.1f}, Roscoe 45 + psi/2 = {roscoe:.1f}")
        res.update(band=ang, coulomb=coulomb, roscoe=roscoe)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(2, 2, figsize=(9, 7))
        ax[0, 0].plot(c["e1"], c["phi"], lw=0.6, alpha=0.5)
        ax[0, 0].plot(c["e1"], phi_s)
        ax[0, 0].set_ylabel("mobilised friction angle (deg)")
        ax[0, 1].plot(c["e1"], c["ev"])
        ax[0, 1].set_ylabel("volumetric strain (compression +)")
        ax[1, 0].plot(c["e1"], c["Z"])
        ax[1, 0].set_ylabel("mechanical coordination number")
        ax[1, 1].plot(c["e1"], c["fabric"])
        ax[1, 1].set_ylabel("fabric anisotropy (F_axial - F_lat)/(F_axial + F_lat)")
        for x in ax.flat:
            x.set_xlabel("axial strain")
            x.grid(alpha=0.3)
        fig.suptitle(f"biaxial {label}")
        fig.tight_layout()
        fig.savefig(os.path.join(a.out, "biaxial.png"), dpi=110)
    except ImportError:
        pass
    return res


if __name__ == "__main__":
    main()
