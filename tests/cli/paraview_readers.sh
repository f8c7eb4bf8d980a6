#!/usr/bin/env bash
# particles.xdmf opens in every ParaView XDMF reader: the legacy XDMFReader and the Xdmf3ReaderS /
# Xdmf3ReaderT show, at the first and last time, every particle of the snapshot as a drawn point
# (one cell each: the Xdmf3 readers draw nothing of a Polyvertex without connectivity) and every
# array the index names with the snapshot's values and component count, for tiny runs of water
# (2D, 3D), soil, soil and water leaving the domain (the count falls; then a restart rewrites the
# index), and grains (2D, 3D; radius, for sphere glyphs). tools/paraview_open_check.py checks.
# Needs pvpython with h5py (Debian: apt-get install paraview python3-paraview python3-h5py).
# Usage: paraview_readers.sh GEOSPH SOURCE_DIR WORK_DIR
set -u
geosph=$(cd "$(dirname "$1")" && pwd)/$(basename "$1") src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cd "$src" || exit 1
fail() { echo "FAIL $*"; exit 1; }

# Missing pvpython skips (exit 77, ctest's SKIP_RETURN_CODE) on a user's machine; CI (.ci/run
# installs the packages) fails instead, so the check never silently skips there.
if ! command -v pvpython >/dev/null; then
  echo "pvpython not found: apt-get install paraview python3-paraview python3-h5py"
  [ "${CI:-}" = true ] && fail "CI must run this test"
  exit 77
fi
export PVPYTHON=$(command -v pvpython)
"$PVPYTHON" -c "import h5py" >/dev/null 2>&1 ||
  fail "pvpython has no h5py: apt-get install python3-h5py (pvpython uses the system python3)"

run() {  # run OUT CASE ARGS...: a 1-thread run, quiet
  local out=$1 case_file=$2
  shift 2
  "$geosph" run "$case_file" --out "$work/$out" --num-threads 1 --quiet "$@" ||
    fail "geosph run $case_file $* exited $?"
}

water="velocity,acceleration,mass,density,pressure,material,kind"
soil="$water,stress,plastic_strain,reference_position,displacement"
grains="velocity,angular_velocity,force,torque,radius,mass,material,id"

run dam cases/dam_break_2d.toml --set dp=a/20 --set time.end=0.05 --set time.output_every=0.025
run soil cases/column_collapse_2d.toml --set dp=width/20 --set time.end=0.02 \
  --set time.output_every=0.01
run dam3 cases/dam_break_3d.toml --set dp=a/8 --set geometry.depth=a \
  --set 'domain.min=["-a", 0.0, "-a"]' --set 'domain.max=["5 * a", "depth", "6 * a"]' \
  --set time.end=0.01 --set time.output_every=0.005
run servo cases/dem/servo_compression_2d.toml --set geometry.pack.count=60 --set time.end=0.002 \
  --set time.output_every=0.001
run settle cases/dem/dem_settle_3d.toml --set geometry.L=0.05 \
  --set 'geometry.lattice.max=["L", "L", "4 * a"]' --set time.end=2e-3 --set time.output_every=1e-3

# Soil and water falling up out of the domain's top (tests/regression/test_escaped.cpp): 150, 150,
# 120, 20 particles; then a restart from the second snapshot into the same folder.
cat >"$work/escape.toml" <<'EOF'
dimension = 2
dp = 0.01
gravity = [0.0, 9.81]
[geometry.soil]
type = "box"
kind = "soil"
material = "sand"
min = [0.0, 0.0]
max = [0.1, 0.1]
[geometry.water]
type = "box"
kind = "fluid"
material = "water"
min = [0.2, 0.0]
max = [0.3, 0.05]
[materials.sand]
model = "drucker_prager"
grain_density = 2500.0
porosity = 0.4
grain_diameter = 1.0e-3
E = 1.0e6
nu = 0.3
phi = 30.0
c = 0.0
[materials.water]
model = "tait"
density = 1000.0
c0 = 20.0
[initial_stress]
method = "none"
[time]
end = 0.15
output_every = 0.05
[domain]
min = [-0.1, -0.1]
max = [0.4, 0.12]
escaped = "remove"
max_escaped_fraction = 1.0
EOF
run escape "$work/escape.toml"
cp -r "$work/escape" "$work/escape_restart"
run escape_restart "$work/escape.toml" --restart "$work/escape_restart/particles_000001.h5"
first=$(grep -o 'NumberOfElements="[0-9]*"' "$work/escape/particles.xdmf" | head -n 1)
last=$(grep -o 'NumberOfElements="[0-9]*"' "$work/escape/particles.xdmf" | tail -n 1)
[ "$first" != "$last" ] || fail "the escape run kept its count ($first): no count change checked"

timeout 150 "$PVPYTHON" tools/paraview_open_check.py \
  "$work/dam/particles.xdmf:$water" "$work/soil/particles.xdmf:$soil" \
  "$work/dam3/particles.xdmf:$water" "$work/escape/particles.xdmf:$soil,porosity" \
  "$work/escape_restart/particles.xdmf:$soil,porosity" \
  "$work/servo/particles.xdmf:$grains" "$work/settle/particles.xdmf:$grains" ||
  fail "a ParaView reader does not show the runs' particles (lines above)"
echo "PASS every ParaView XDMF reader shows every particle and array of 7 runs"
