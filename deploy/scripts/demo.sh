#!/usr/bin/env bash
# The README's main command: installs what is missing (Debian 12), builds, and runs the main job:
# the full simulated PSO search on the project's default map, through swarm-launch, with the
# default launch file (six services over DDS on this host: recorder, localization, gateway, rssi,
# planner, optimizer). Prints the result and where the recording and pictures are.
# Usage: deploy/scripts/demo.sh [swarm-launch options, e.g. --seed 3 or --survey FILE.csv]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
"$root/deploy/scripts/install-deps.sh"
# Only the launcher and the services it starts: the first result comes before tests and benchmarks
# are built (test.sh builds everything).
SWARM_BUILD_TARGETS=swarm-search "$root/deploy/scripts/build.sh"
bin=${SWARM_BUILD_DIR:-$root/build}/bin
exec "$bin/swarm-launch" "$root/deploy/launch/sim.json" --json "$root/out/last-result.json" "$@"
