#!/usr/bin/env bash
# Ctrl-C (SIGINT) mid-run writes a final snapshot, says how to restart and exits with 130;
# the printed restart command then continues the run.
# Usage: interrupt.sh GEOSPH SOURCE_DIR WORK_DIR
set -u
geosph=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cd "$src" || exit 1
"$geosph" run cases/still_water_2d.toml --set time.end=100 --out "$work/run" 2>"$work/err" &
pid=$!
sleep 3
kill -INT "$pid"
wait "$pid"
rc=$?
cat "$work/err" | tail -n 2
[ "$rc" -eq 130 ] || { echo "FAIL exit status $rc, want 130"; echo "0 passed, 1 failed"; exit 1; }
cmd=$(sed -n 's/^continue with: geosph //p' "$work/err")
[ -n "$cmd" ] || { echo "FAIL no restart command printed"; echo "1 passed, 1 failed"; exit 1; }
snap=$(sed -n 's/.*--restart //p' <<<"$cmd")
[ -f "$snap" ] || { echo "FAIL snapshot $snap missing"; echo "1 passed, 1 failed"; exit 1; }
t=$(sed -n 's/.*interrupted at t = \([0-9.e+-]*\) s.*/\1/p' "$work/err")
# shellcheck disable=SC2086
"$geosph" $cmd --set "time.end=$t + 0.01" --quiet || { echo "FAIL restart failed"; echo "2 passed, 1 failed"; exit 1; }
grep -q '"status": "finished"' "$work/run/summary.json" || { echo "FAIL restart did not finish"; exit 1; }
echo "3 passed, 0 failed"
