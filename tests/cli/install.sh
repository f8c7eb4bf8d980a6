#!/usr/bin/env bash
# `cmake --install` puts the binary, the tools and the cases under a prefix, and the installed
# binary runs an installed case. Usage: install.sh BUILD_DIR WORK_DIR
set -eu
build=$1 prefix=$2/prefix
rm -rf "$2"
cmake --install "$build" --prefix "$prefix" >/dev/null
for f in bin/geosph bin/snapshot_drift share/geosph/tools/landslide_gauges.py \
         share/geosph/cases/dam_break_2d.toml share/geosph/cases/reference/martin_moyce_1952.csv; do
  [ -e "$prefix/$f" ] || { echo "FAIL $f was not installed"; echo "0 passed, 1 failed"; exit 1; }
done
cd "$2"
"$prefix/bin/geosph" check "$prefix/share/geosph/cases/dam_break_2d.toml" | grep -q "^particles: "
"$prefix/bin/geosph" run "$prefix/share/geosph/cases/dam_break_2d.toml" --set time.end=0.002 \
  --out "$2/run" --quiet
[ -f "$2/run/summary.json" ] || { echo "FAIL the installed binary wrote no summary"; exit 1; }
echo "ok   installed under $prefix: binary, tools, cases; an installed case runs"
echo "1 passed, 0 failed"
