#!/usr/bin/env bash
# Builds the libFuzzer targets in a separate clang build dir and runs each for SECONDS (default 20)
# from a seed corpus made of the test vectors of /work/shared/guides/protocols.md.
# Exits non-zero if a fuzzer finds a crash, a leak, undefined behaviour or a timeout.
# Usage: tests/fuzz/run-fuzzers.sh [SECONDS]
#   SWARM_FUZZ_BUILD_DIR  build dir (default <repo>/build-fuzz)
#   SWARM_FUZZ_JOBS       parallel build jobs (default 2)
set -euo pipefail

seconds="${1:-20}"
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [[ "$seconds" -lt 1 ]]; then
  echo "run-fuzzers: SECONDS must be a positive integer (got '$seconds')" >&2
  exit 2
fi
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${SWARM_FUZZ_BUILD_DIR:-$repo/build-fuzz}"
jobs="${SWARM_FUZZ_JOBS:-2}"

mkdir -p "$build"
command -v clang++ >/dev/null || { echo "run-fuzzers: clang++ not found" >&2; exit 2; }
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)

CC=clang CXX=clang++ cmake -S "$repo" -B "$build" "${generator[@]}" \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSWARM_BUILD_FUZZERS=ON -DSWARM_BUILD_BENCHMARKS=OFF \
  ${SWARM_SHARED_DIR:+-DSWARM_SHARED_DIR="$SWARM_SHARED_DIR"} >"$build/configure.log" 2>&1 ||
  { cat "$build/configure.log" >&2; exit 1; }
cmake --build "$build" -j"$jobs" --target swarm_fuzzers

# Seed corpus: hex strings -> files. xbee inputs start with a control byte: bit 0 = API mode 2,
# the rest = chunk size - 1 for feeding the stream reader.
seed() {  # seed <target> <name> <hex>
  local dir="$build/fuzz-corpus/$1"
  mkdir -p "$dir"
  printf '%b' "$(sed 's/../\\x&/g' <<<"$3")" >"$dir/$2"
}
rm -rf "$build/fuzz-corpus"
vicon_robot1=d204000001004800726f626f74310000000000000000000000000000000000000000000000408f400000000000409f400000000000000000000000000000000000000000000000000000000000000000
seed vicon_datagram robot1-1234 "$vicon_robot1"
seed vicon_datagram empty-frame 0700000000
seed xbee_frame db-query "007e00040801444270"
seed xbee_frame db-reply-40 "047e0006880144420028c8"
seed xbee_frame tx-status "007e00078b017d8400000171"
seed xbee_frame tx-status-ap2 "017e00078b017d5d8400000171"
seed xbee_frame hi "007e001010010013a20040ad142efffe000048695c"
seed xbee_frame hi-ap2 "037e001010010013a20040ad142efffe000048695c"
seed xbee_frame stream "007e00040801444270007e0006880144420028c8"
seed robot_command set-wheels 01010788fffa00e3
seed robot_command go-to 010208c409d4fee803d007ddf996001e004a
seed robot_command stop 0103096b
seed robot_command heartbeat 01040af401fa
seed robot_command status 01810b0a040000fbffffff0300d7

status=0
for target in vicon_datagram xbee_frame robot_command; do
  exe="$build/fuzz/fuzz_$target"
  out="$build/fuzz-out/$target"
  mkdir -p "$out"
  corpus="$build/fuzz-corpus/$target"
  echo "run-fuzzers: fuzz_$target for ${seconds}s ($(ls "$corpus" | wc -l) seeds)"
  if "$exe" -max_total_time="$seconds" -timeout=5 -rss_limit_mb=1024 -max_len=4096 \
      -print_final_stats=1 -artifact_prefix="$out/" "$corpus" >"$out/log.txt" 2>&1; then
    runs=$(grep -Eo 'stat::number_of_executed_units: *[0-9]+' "$out/log.txt" | grep -Eo '[0-9]+$' || echo "?")
    cov=$(grep -Eo 'cov: [0-9]+' "$out/log.txt" | tail -1 || true)
    echo "run-fuzzers: fuzz_$target OK: $runs runs, $cov"
  else
    status=1
    echo "run-fuzzers: fuzz_$target FAILED (artifacts in $out):" >&2
    grep -E 'ERROR|SUMMARY|Test unit written' "$out/log.txt" >&2 || tail -20 "$out/log.txt" >&2
  fi
done
exit "$status"
