#!/usr/bin/env bash
# The dam break gives bit-identical snapshots and probes with 1 and 2 OpenMP threads, in 2D and in
# 3D (periodic across the slab's depth), and in 2D with free-slip walls (whose normal comes from
# the wall particles around each wall: a pass that read the walls' density while writing it gave
# 1 and 2 threads different results); so does the soil column collapse (stress, plastic strain,
# friction walls and the failure report included), the coupled submerged column, and a settling
# column of grains.
# Usage: thread_determinism.sh GEOSPH SOURCE_DIR WORK_DIR
set -eu
geosph=$1 src=$2 work=$3
rm -rf "$work"
cd "$src"
n=0
for dim in 2d 3d 2d-free-slip; do
  case $dim in
    2d) args=(run cases/dam_break_2d.toml --set dp=a/25) ;;
    3d) args=(run cases/dam_break_3d.toml --set dp=a/14) ;;  # the periodic depth needs >= 6.5 dp
    2d-free-slip) args=(run cases/dam_break_2d.toml --set dp=a/25 --set materials.wall.boundary=free_slip) ;;
  esac
  args+=(--set "time.end=1.5*sqrt(a/(2*9.81))" --quiet)
  "$geosph" "${args[@]}" --num-threads 1 --out "$work/$dim-t1"
  "$geosph" "${args[@]}" --num-threads 2 --out "$work/$dim-t2"
  grep -q '"threads": 1' "$work/$dim-t1/summary.json"
  grep -q '"threads": 2' "$work/$dim-t2/summary.json"
  for f in "$work/$dim-t1"/particles_*.h5 "$work/$dim-t1/probes.csv"; do
    cmp "$f" "$work/$dim-t2/$(basename "$f")"
    n=$((n + 1))
  done
done
args=(run cases/column_collapse_2d.toml --set dp=width/25 --set time.end=0.2 --set time.output_every=0.1 --quiet)
"$geosph" "${args[@]}" --num-threads 1 --out "$work/soil-t1"
"$geosph" "${args[@]}" --num-threads 2 --out "$work/soil-t2"
for f in "$work/soil-t1"/particles_*.h5 "$work/soil-t1/probes.csv" "$work/soil-t1/profile.csv"; do
  cmp "$f" "$work/soil-t2/$(basename "$f")"
  n=$((n + 1))
done
# soil and water coupled: the submerged column mid gravity ramp (porosity, drag and buoyancy)
args=(run cases/submerged_column_2d.toml --set dp=soil_height/20 --set time.end=0.05 --set time.output_every=0.025 --quiet)
"$geosph" "${args[@]}" --num-threads 1 --out "$work/coupled-t1"
"$geosph" "${args[@]}" --num-threads 2 --out "$work/coupled-t2"
for f in "$work/coupled-t1"/particles_*.h5 "$work/coupled-t1/probes.csv"; do
  cmp "$f" "$work/coupled-t2/$(basename "$f")"
  n=$((n + 1))
done
# grains: a settling column (contacts, walls, the neighbour table rebuilt on the way)
args=(run cases/dem/dem_settle_3d.toml --set 'geometry.lattice.max=[0.0999, 0.0999, 0.1998]' --set time.end=0.012
      --set time.output_every=0.006 --quiet)
"$geosph" "${args[@]}" --num-threads 1 --out "$work/grains-t1"
"$geosph" "${args[@]}" --num-threads 2 --out "$work/grains-t2"
for f in "$work/grains-t1"/particles_*.h5 "$work/grains-t1/probes.csv"; do
  cmp "$f" "$work/grains-t2/$(basename "$f")"
  n=$((n + 1))
done
echo "$n files bit-identical between 1 and 2 threads"
echo "$n passed, 0 failed"
