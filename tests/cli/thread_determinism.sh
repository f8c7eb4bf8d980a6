#!/usr/bin/env bash
# The dam break gives bit-identical snapshots and probes with 1 and 2 OpenMP threads.
# Usage: thread_determinism.sh GEOSPH SOURCE_DIR WORK_DIR
set -eu
geosph=$1 src=$2 work=$3
rm -rf "$work"
cd "$src"
args=(run cases/dam_break_2d.toml --set dp=a/25 --set "time.end=1.5*sqrt(a/(2*9.81))" --quiet)
"$geosph" "${args[@]}" --num-threads 1 --out "$work/t1"
"$geosph" "${args[@]}" --num-threads 2 --out "$work/t2"
grep -q '"threads": 1' "$work/t1/summary.json"
grep -q '"threads": 2' "$work/t2/summary.json"
n=0
for f in "$work"/t1/particles_*.h5 "$work/t1/probes.csv"; do
  cmp "$f" "$work/t2/$(basename "$f")"
  n=$((n + 1))
done
echo "$n files bit-identical between 1 and 2 threads"
echo "$n passed, 0 failed"
