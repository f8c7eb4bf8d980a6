#!/usr/bin/env bash
# The dam break gives bit-identical snapshots and probes with 1 and 2 OpenMP threads, in 2D and in
# 3D (periodic across the slab's depth), and in 2D with free-slip walls (whose normal comes from
# the wall particles around each wall: a pass that read the walls' density while writing it gave
# 1 and 2 threads different results); so does the soil column collapse (stress, plastic strain,
# friction walls and the failure report included), the coupled submerged column, and a settling
# column of grains, the servo-walled compression of disks (the walls' loads feed their speed) and
# landslide case 1 (soil and water, multi-rate).
# Usage: thread_determinism.sh GEOSPH SOURCE_DIR WORK_DIR
set -eu
geosph=$1 src=$2 work=$3
rm -rf "$work"
cd "$src"
n=0
# same_on_1_and_2_threads TAG EXTRA_FILES... -- ARGS...: runs ARGS on 1 and 2 threads and compares
# every snapshot, probes.csv and the extra files bit for bit
same_on_1_and_2_threads() {
  local tag=$1
  shift
  local extra=()
  while [ "$1" != "--" ]; do extra+=("$1"); shift; done
  shift
  "$geosph" "$@" --num-threads 1 --out "$work/$tag-t1"
  "$geosph" "$@" --num-threads 2 --out "$work/$tag-t2"
  grep -q '"threads": 1' "$work/$tag-t1/summary.json"
  grep -q '"threads": 2' "$work/$tag-t2/summary.json"
  for f in "$work/$tag-t1"/particles_*.h5 "$work/$tag-t1/probes.csv" "${extra[@]/#/$work/$tag-t1/}"; do
    cmp "$f" "$work/$tag-t2/$(basename "$f")"
    n=$((n + 1))
  done
}
for dim in 2d 3d 2d-free-slip; do
  case $dim in
    2d) args=(run cases/dam_break_2d.toml --set dp=a/25) ;;
    3d) args=(run cases/dam_break_3d.toml --set dp=a/14) ;;  # the periodic depth needs >= 6.5 dp
    2d-free-slip) args=(run cases/dam_break_2d.toml --set dp=a/25 --set materials.wall.boundary=free_slip) ;;
  esac
  same_on_1_and_2_threads "$dim" -- "${args[@]}" --set "time.end=1.5*sqrt(a/(2*9.81))" --quiet
done
same_on_1_and_2_threads soil profile.csv -- run cases/column_collapse_2d.toml --set dp=width/25 --set time.end=0.2 \
  --set time.output_every=0.1 --quiet
# soil and water coupled: the submerged column mid gravity ramp (porosity, drag and buoyancy)
same_on_1_and_2_threads coupled -- run cases/submerged_column_2d.toml --set dp=soil_height/20 --set time.end=0.05 \
  --set time.output_every=0.025 --quiet
# grains: a settling column (contacts, walls, the neighbour table rebuilt on the way)
same_on_1_and_2_threads grains -- run cases/dem/dem_settle_3d.toml --set 'geometry.lattice.max=[0.0999, 0.0999, 0.1998]' \
  --set time.end=0.012 --set time.output_every=0.006 --quiet
# servo walls: the grains' loads on the walls set their speeds every step (the walls reach the
# grains at 0.05 s; an unordered sum of the loads made 1 and 2 threads differ by 0.2 s)
same_on_1_and_2_threads servo -- run cases/dem/servo_compression_2d.toml --set time.end=0.2 \
  --set time.output_every=0.1 --quiet
# landslide case 1 at 8 mm: the soil block sliding into the flume, multi-rate soil sub-steps
same_on_1_and_2_threads landslide -- run cases/landslide_wave_case1_2d.toml --set dp=0.008 --set time.end=0.06 \
  --set time.output_every=0.03 --quiet
# the pore water's corrected continuity: the falling head's water crossing the plug's faces
same_on_1_and_2_threads corrected-continuity -- run cases/falling_head_2d.toml --set dp=0.005 --set time.end=0.1 \
  --set time.output_every=0.05 --quiet
echo "$n files bit-identical between 1 and 2 threads"
echo "$n passed, 0 failed"
