#!/usr/bin/env bash
# Library tests built with AddressSanitizer and UBSan (-DSWARM_SANITIZE=ON) in a folder outside the
# source tree, and run; any sanitizer report fails the run (UBSan does not recover, see
# CMakeLists.txt). test.sh calls it after the normal suite with the DDS-free cores: the algorithms
# (pso, field, sensor, map, planning, codecs, experiment) and the programs' logic that needs no
# generated types or DDS (libs/gateway, fieldinfo). --all adds the tests of every other library's
# pure code (optimizer, planner, rssi, localization, launch, dashboard, recorder); they link the
# generated IDL types, Fast DDS or Beast, and the build takes about 18 minutes on 2 cores against
# about 6 for the cores, too long for every CI run (measured: README.md's Tests section).
# Usage: deploy/scripts/sanitize-cores.sh [--all]  (folder: $SWARM_SANITIZE_BUILD_DIR, else
#        <tree>-asan-build beside the tree; jobs: $SWARM_JOBS, else all cores)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${SWARM_SANITIZE_BUILD_DIR:-$(dirname "$root")/$(basename "$root")-asan-build}
cores=(test_pso test_field test_sensor test_map test_planning test_codecs test_experiment
  test_gateway test_fieldinfo)
if [[ "${1:-}" == "--all" ]]; then
  shift
  cores+=(test_optimizer test_planner test_rssi test_localization test_launch test_dashboard_core
    test_recorder)
fi
start=$(date +%s)
# Only what the cores' tests need: no benchmarks, no fuzzers; file by file (no unity batches),
# so that a file that lacks an include of its own fails here.
mkdir -p "$build"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSWARM_SANITIZE=ON \
  -DSWARM_BUILD_BENCHMARKS=OFF -DSWARM_UNITY_BUILD=OFF \
  -DSWARM_SHARED_DIR="${SWARM_SHARED_DIR:-$root/../shared}" "$@" \
  > "$build/configure.log" 2>&1 || { cat "$build/configure.log"; exit 1; }
# swarm_plan: test_planning runs bin/swarm-plan (its CLI tests) but does not depend on it.
cmake --build "$build" -j "${SWARM_JOBS:-$(nproc)}" --target "${cores[@]}" swarm_plan
built=$(date +%s)
# The same test environment ctest gives every test of a sanitizer build (tests/CMakeLists.txt
# says why new_delete_type_mismatch is off: Fast DDS's own report, which libraries that link it
# (launch, localization, dashboard) would otherwise abort on).
export ASAN_OPTIONS=new_delete_type_mismatch=0
for t in "${cores[@]}"; do
  echo "== sanitizer: $t"
  # From the folder ctest would run it in (gtest_discover_tests: the test directory's build folder).
  folder=${t#test_}
  (cd "$build/tests/${folder%_core}" && "$build/tests/$t" --gtest_brief=1)
done
echo "sanitizer cores: built in $((built - start)) s, tests ran in $(($(date +%s) - built)) s ($build)"
