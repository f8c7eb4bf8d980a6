#!/usr/bin/python3
"""Checks tools/landslide_gauges.py against runs built from the case-1 record itself, whose
figures are known by construction:
  - the record as a run: every crest and trough error 0.0 %, crest times +0.000 s, RMS 0.0 %;
  - 0.9 x the record: every crest and trough error -10.0 %, times +0.000 s;
  - the record 0.03 s late: crest and arrival times +0.030 s, crests 0.0 %;
  - three spacings 4 / 3 / 2 mm with eta = record x (1 + 2000 dp^2 / m^2): the crests then differ
    as dp^2: observed crest order 2.00 at every gauge;
  - the record cut at 1.5 s: wg4's trough (measured at 1.90 s) reads "not reached";
  - --base: 0.9 x the record against the record as a run reads -10.0 % for every figure.
usage: landslide_gauges.py OUT_DIR
"""
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
TOOL = ROOT / "tools/landslide_gauges.py"
RECORD = ROOT / "cases/reference/nthmp_bm5_case1_gauges.csv"
GAUGES = ["wg1", "wg2", "wg3", "wg4"]


def record():
    rows = [l for l in RECORD.read_text().splitlines() if l.strip() and not l.startswith("#")]
    data = [[float(v) for v in r.split(",")] for r in rows[1:]]
    return [d[0] for d in data], [[d[1 + k] for k in range(4)] for d in data]


def write_run(folder, dp, scale=1.0, shift=0.0, end=2.0):
    """A run folder: probes.csv (eta in m above the still water) and case.toml (case 1's H, L)."""
    folder.mkdir(parents=True, exist_ok=True)
    t, eta = record()
    # a run's gauges start at the still level (the tool takes its own t = 0 reading as the zero);
    # the record starts at 0.01 s
    lines = ["time," + ",".join(GAUGES), "0.0," + ",".join("0" for _ in GAUGES)]
    for s, e in zip(t, eta):
        if s + shift <= end + 1e-9:
            lines.append(f"{s + shift:.6f}," + ",".join(f"{scale * v / 100:.9g}" for v in e))
    (folder / "probes.csv").write_text("\n".join(lines) + "\n")
    (folder / "case.toml").write_text(f"dp = {dp}\n[geometry]\nH = 0.148\nL = 0.11\n")
    return folder


def tool(*args):
    out = subprocess.run([sys.executable, str(TOOL), *map(str, args)], capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"landslide_gauges failed ({out.returncode}): {out.stderr}")
    return out.stdout


def table(text, name):
    """Per gauge, the numbers of the run's table (crest, record, error, time, record, error, ...)."""
    block = text.split(name + " (", 1)[1]
    rows = {}
    for line in block.splitlines()[2:6]:
        g = line.split()[0]
        rows[g] = (line, [float(x) for x in re.findall(r"[-+]?\d+\.\d+", line)])
    return rows


failures = []


def expect(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


def main(out):
    out = Path(out)
    same = write_run(out / "same", 0.002)
    low = write_run(out / "low", 0.002, scale=0.9)
    late = write_run(out / "late", 0.002, shift=0.03)
    short = write_run(out / "short", 0.002, end=1.5)
    text = tool(same, low, late, short)
    for g, (line, v) in table(text, "same").items():
        # crest, rec, err%, t, rec, err, trough, rec, err%, t, rec, err, arrival, rec, err, rms%
        expect(v[2] == 0 and v[8] == 0 and v[5] == 0 and v[15] == 0,
               f"record as a run, {g}: errors 0 ({line.strip()})")
    for g, (line, v) in table(text, "low").items():
        expect(abs(v[2] + 10) < 0.051 and abs(v[8] + 10) < 0.051 and v[5] == 0,
               f"0.9 x the record, {g}: crest and trough -10.0 %")
    for g, (line, v) in table(text, "late").items():
        expect(abs(v[5] - 0.03) < 1e-3 and abs(v[14] - 0.03) < 1e-3 and abs(v[2]) < 0.051,
               f"0.03 s late, {g}: crest and arrival times +0.030 s")
    wg4 = table(text, "short")["wg4"][0]
    expect("not reached" in wg4, f"cut at 1.5 s: wg4's trough not reached ({wg4.strip()})")
    text = tool(same, low, "--base", same)
    m = re.search(r"  low: (.*)", text)
    cells = re.findall(r"(wg\d) (crest|trough) ([-+]\d+\.\d)", m.group(1)) if m else []
    expect(len(cells) == 8 and all(v == "-10.0" for _, _, v in cells),
           f"--base: 0.9 x against the record as a run reads -10.0 for all 8 ({m.group(1) if m else 'missing'})")
    sweep = [write_run(out / f"dp{d}", d / 1000, scale=1 + 2000 * (d / 1000) ** 2) for d in (4, 3, 2)]
    text = tool(*sweep)
    for g in GAUGES:
        m = re.search(rf"{g}: crest (\S+),", text)
        expect(m is not None and m.group(1) != "-" and abs(float(m.group(1)) - 2) < 0.02,
               f"sweep 4 / 3 / 2 mm, {g}: observed crest order 2 ({m.group(1) if m else 'missing'})")
    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    print("all checks passed")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1]))
