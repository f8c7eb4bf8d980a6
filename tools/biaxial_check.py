#!/usr/bin/env python3
"""ctest for the biaxial test (issue 14) on cases/dem/biaxial_2d.toml at 3,600 disks (0.5 x 1 m box
before compaction; the case's own 900 disks fluctuate by 3 deg at the critical state): a dense
specimen (compacted frictionless) and a loose one (compacted with friction 1.0) sheared at
sigma_3 = 100 kPa. Checks (the issue's acceptance): the dense one dilates and the loose one
contracts; the dense one peaks higher; both end at the same critical-state friction angle within
2 deg; the servo holds sigma_3 within 1 %; quasi-static: inertial number (axial strain rate)
d sqrt(rho / p) below 1e-3.
Usage: biaxial_check.py --geosph GEOSPH --out DIR
"""
import argparse, math, os, subprocess, sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import biaxial_report  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("--geosph", required=True)
ap.add_argument("--out", required=True)
a = ap.parse_args()
src = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
case = os.path.join(src, "cases", "dem", "biaxial_2d.toml")
res, failures = {}, 0
for tag, prep in (("dense", "0.0"), ("loose", "1.0")):
    out = os.path.join(a.out, tag)
    subprocess.run([a.geosph, "run", case, "--set", f"contacts.grains.preparation_friction={prep}", "--set",
                    "geometry.W=0.5", "--set", "geometry.H=1.0", "--set", "geometry.pack.count=3600", "--out", out,
                    "--quiet"], check=True)
    res[tag] = biaxial_report.main([out, "--label", tag, "--no-band"])


def check(ok, what):
    global failures
    print(("ok   " if ok else "FAIL ") + what)
    failures += 0 if ok else 1


d, l = res["dense"], res["loose"]
check(d["ev_end"] < -0.01, f"dense dilates (volumetric strain {d['ev_end']:+.4f} < -0.01)")
check(l["ev_end"] > 0, f"loose contracts (volumetric strain {l['ev_end']:+.4f} > 0)")
check(d["phi_peak"] > l["phi_peak"] + 2, f"dense peaks higher ({d['phi_peak']:.1f} vs {l['phi_peak']:.1f} deg)")
check(abs(d["phi_cs"] - l["phi_cs"]) < 2, f"same critical state within 2 deg ({d['phi_cs']:.1f} vs {l['phi_cs']:.1f})")
for tag in ("dense", "loose"):
    c = res[tag]["curves"]
    worst = max(abs(s / 1e5 - 1) for s in c["s3"][len(c["s3"]) // 10:])
    check(worst < 0.01, f"{tag}: sigma_3 held within 1 % (worst {worst:.4f})")
    rate = biaxial_report.slope(c["time"], c["e1"])
    p = min(0.5 * (a1 + a3) for a1, a3 in zip(c["s1"], c["s3"]))
    inertial = rate * 0.01 * math.sqrt(2650 / p)
    check(inertial < 1e-3, f"{tag}: inertial number {inertial:.2e} < 1e-3 (rate {rate:.3f}/s, lowest mean stress {p:.0f} Pa)")
print(f"{8 - failures} passed, {failures} failed")
sys.exit(1 if failures else 0)
