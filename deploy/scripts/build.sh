#!/usr/bin/env bash
# Configures and builds the project into build/ (or $SWARM_BUILD_DIR): everything, or only the
# targets named in $SWARM_BUILD_TARGETS (demo.sh builds `swarm-search`, what the main job needs).
# Usage: deploy/scripts/build.sh [extra cmake -D options]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${SWARM_BUILD_DIR:-$root/build}
shared=${SWARM_SHARED_DIR:-$root/../shared}
jobs=${SWARM_JOBS:-$(nproc)}
mkdir -p "$build"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DSWARM_SHARED_DIR="$shared" "$@" > "$build/configure.log" 2>&1 || {
  cat "$build/configure.log"; exit 1; }
targets=()
for target in ${SWARM_BUILD_TARGETS:-}; do targets+=(--target "$target"); done
cmake --build "$build" -j "$jobs" "${targets[@]}"
