#!/usr/bin/env bash
# The README's main command: installs what is missing (Debian 12), builds, and runs the main job.
# For now the main job is the foundation slice: simulated localization for 5 robots, recorded into
# SQLite, watched by the monitor. (It becomes the full simulated PSO search once swarm-launch lands.)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
"$root/deploy/scripts/install-deps.sh"
"$root/deploy/scripts/build.sh"
bin=${SWARM_BUILD_DIR:-$root/build}/bin
export SWARM_DOMAIN=${SWARM_DOMAIN:-42}
out=$root/out
mkdir -p "$out"
rec=$out/demo-$(date +%Y%m%d-%H%M%S).sqlite
echo "== recording to $rec (domain $SWARM_DOMAIN)"
"$bin/swarm-recorder" --output "$rec" --duration 5 --run-id demo &
rec_pid=$!
sleep 0.5
"$bin/swarm-localization" --config "$root/services/localization/localization.example.json" --duration 3 --run-id demo &
loc_pid=$!
sleep 1
echo "== two samples seen by swarm-monitor echo poses:"
"$bin/swarm-monitor" echo poses --count 2 --duration 2
wait $loc_pid
wait $rec_pid
echo "== poses per robot in the recording:"
sqlite3 "$rec" "SELECT robot_id, COUNT(*) FROM messages JOIN topics USING(topic_id) WHERE name='rt/swarm/poses' GROUP BY robot_id"
echo "recording: $rec"
