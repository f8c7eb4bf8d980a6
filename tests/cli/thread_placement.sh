#!/usr/bin/env bash
# Run bare (neither OMP_PROC_BIND nor OMP_PLACES set), the binary supplies the thread placement
# Kokkos asks for (spread, one thread a core), so Kokkos prints no OMP_PROC_BIND warning; a user's
# own setting is kept. libgomp shows what it runs with under OMP_DISPLAY_ENV=true.
# Usage: thread_placement.sh GEOSPH
set -u
geosph=$1
fail=0 passed=0
check() {  # check WHAT REGEX OUTPUT [absent]
  if [ "${4:-}" = absent ]; then ! grep -Eq "$2" <<<"$3"; else grep -Eq "$2" <<<"$3"; fi &&
    { echo "ok   $1"; passed=$((passed + 1)); } || { echo "FAIL $1:"; echo "$3" | head -20; fail=$((fail + 1)); }
}
out=$(env -u OMP_PROC_BIND -u OMP_PLACES OMP_DISPLAY_ENV=true "$geosph" --version 2>&1)
check "bare run: no Kokkos warning" "OMP_PROC_BIND environment variable not set" "$out" absent
check "bare run: bound spread" "OMP_PROC_BIND = 'SPREAD'" "$out"
check "bare run: still prints its version" "^geosph " "$out"
out=$(env -u OMP_PLACES OMP_PROC_BIND=false OMP_DISPLAY_ENV=true "$geosph" --version 2>&1)
check "the user's OMP_PROC_BIND=false kept" "OMP_PROC_BIND = 'FALSE'" "$out"
echo "$passed passed, $fail failed"
[ $fail = 0 ]
