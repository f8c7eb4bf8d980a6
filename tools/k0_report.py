#!/usr/bin/env python3
"""K0 from a one-dimensional compression (cases/dem/k0_box_3d.toml) against Jaky's 1 - sin(phi_cs),
phi_cs from a triaxial run (cases/dem/triaxial_3d.toml, read with tools/biaxial_report.py) or given.
Prints the secant K0 = sigma_h / sigma_v at a few vertical stresses and the tangent
d sigma_h / d sigma_v between 100 and 300 kPa (the isotropic preparation's memory removed).
Usage: k0_report.py K0_OUT (--triaxial TRI_OUT | --phi DEG)
"""
import argparse, csv, math, os, sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

ap = argparse.ArgumentParser()
ap.add_argument("out")
ap.add_argument("--triaxial")
ap.add_argument("--phi", type=float)
a = ap.parse_args()
if a.triaxial:
    import biaxial_report
    phi = biaxial_report.main([a.triaxial, "--no-band", "--label", "triaxial"])["phi_cs"]
elif a.phi is not None:
    phi = a.phi
else:
    sys.exit("give --triaxial OUT or --phi DEG")
jaky = 1 - math.sin(math.radians(phi))
rows = list(csv.DictReader(open(os.path.join(a.out, "probes.csv"))))
sv = [float(r["sigma_v"]) for r in rows]
sh = [0.5 * (float(r["sigma_x"]) + float(r["sigma_y"])) for r in rows]
print(f"Jaky 1 - sin({phi:.1f} deg) = {jaky:.3f}")
for level in (1e5, 2e5, 3e5, 5e5):
    ks = [k for k in range(1, len(sv)) if sv[k - 1] < level <= sv[k]]
    if ks:
        k = ks[0]
        K = sh[k] / sv[k]
        print(f"secant K0 at sigma_v = {level / 1e3:.0f} kPa: {K:.3f} ({100 * (K / jaky - 1):+.1f} % of Jaky)")
band = [k for k in range(len(sv)) if 1e5 <= sv[k] <= 3e5]
if len(band) > 2:
    x, y = [sv[k] for k in band], [sh[k] for k in band]
    mx, my = sum(x) / len(x), sum(y) / len(y)
    Kt = sum((p - mx) * (q - my) for p, q in zip(x, y)) / sum((p - mx) ** 2 for p in x)
    print(f"tangent K0 over sigma_v = 100-300 kPa: {Kt:.3f} ({100 * (Kt / jaky - 1):+.1f} % of Jaky)")
