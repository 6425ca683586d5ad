#!/usr/bin/env bash
# The README's test command: installs what is missing (Debian 12), builds, and runs every test.
# Usage: deploy/scripts/test.sh        (CI: .ci/run calls exactly this)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
"$root/deploy/scripts/install-deps.sh" --with-extras
# Style first: a file that differs from .clang-format fails the run before the long build.
"$root/deploy/scripts/check-format.sh"
# Warnings are errors here (the build is kept warning-free; a local build only warns).
"$root/deploy/scripts/build.sh" -DSWARM_WERROR=ON
build=${SWARM_BUILD_DIR:-$root/build}
# Parallel ctest is safe: every DDS test runs on a domain of its own (derived from its pid).
ctest --test-dir "$build" --output-on-failure -j 2 --timeout 600
# The pure cores' tests again in a sanitizer build (ASan + UBSan) outside the tree.
echo "== deploy/scripts/sanitize-cores.sh"
"$root/deploy/scripts/sanitize-cores.sh"
# Extra checks that live outside ctest (each script exists once its part of the system does).
for extra in deploy/firmware/build.sh tests/fuzz/run-fuzzers.sh; do
  if [[ -x "$root/$extra" ]]; then
    echo "== $extra"
    "$root/$extra"
  fi
done
# Benchmark figures for the log (they print, they do not pass or fail the run).
echo "== swarm-bench-loop --quick"
timeout 300 "$build/bin/swarm-bench-loop" --quick || echo "swarm-bench-loop did not finish (figures only)"
