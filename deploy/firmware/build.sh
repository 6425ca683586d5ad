#!/usr/bin/env bash
# Builds the Shield-Bot firmware (deploy/firmware/shieldbot) with Debian's Arduino toolchain
# (arduino-core-avr, arduino-mk, avr-gcc) and checks it fits an Arduino Uno.
# Usage: deploy/firmware/build.sh [--api-mode 1|2] [--baud N]
#   Output: $SWARM_FIRMWARE_BUILD_DIR (default <repo>/build-firmware)/shieldbot/shieldbot.hex
# Flash with: make -C deploy/firmware/shieldbot OBJDIR=<that dir> MONITOR_PORT=/dev/ttyACM0 upload
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
out="${SWARM_FIRMWARE_BUILD_DIR:-$repo/build-firmware}"
api_mode=2
baud=9600
while [[ $# -gt 0 ]]; do
  case "$1" in
    --api-mode) api_mode="$2"; shift 2 ;;
    --baud) baud="$2"; shift 2 ;;
    -h|--help) sed -n '2,7p' "$0"; exit 0 ;;
    *) echo "build.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
[[ "$api_mode" == 1 || "$api_mode" == 2 ]] || { echo "build.sh: --api-mode must be 1 or 2 (got '$api_mode')" >&2; exit 2; }
[[ "$baud" =~ ^[0-9]+$ ]] || { echo "build.sh: --baud must be a number (got '$baud')" >&2; exit 2; }
[[ -f /usr/share/arduino/Arduino.mk ]] || { echo "build.sh: arduino-mk missing (deploy/scripts/install-deps.sh --with-extras)" >&2; exit 2; }
command -v avr-g++ >/dev/null || { echo "build.sh: avr-g++ missing (gcc-avr)" >&2; exit 2; }

objdir="$out/shieldbot"
mkdir -p "$objdir/sketchbook/libraries"
# Rebuild from scratch when the options change (arduino-mk does not track -D flags).
stamp="$objdir/options"
if [[ ! -f "$stamp" || "$(cat "$stamp")" != "api=$api_mode baud=$baud" ]]; then
  rm -rf "$objdir"/*.o "$objdir"/core "$objdir"/*.hex "$objdir"/*.elf "$objdir"/userlibs
  echo "api=$api_mode baud=$baud" >"$stamp"
fi
make -s -C "$repo/deploy/firmware/shieldbot" SWARM_ROOT="$repo" OBJDIR="$objdir" \
  API_MODE="$api_mode" BAUD="$baud" -j2 >"$objdir/build.log" 2>&1 || { cat "$objdir/build.log" >&2; exit 1; }
if grep -E "warning:" "$objdir/build.log" | grep -q "swarm/\|shieldbot.ino"; then
  grep -E "warning:" "$objdir/build.log" | grep "swarm/\|shieldbot.ino" >&2
  echo "build.sh: warnings in the project's firmware code" >&2
  exit 1
fi
elf="$objdir/shieldbot.elf"
[[ -f "$elf" ]] || { echo "build.sh: no $elf produced" >&2; cat "$objdir/build.log" >&2; exit 1; }
read -r text data bss _ < <(avr-size "$elf" | tail -1)
flash=$((text + data))
ram=$((data + bss))
echo "build.sh: $objdir/shieldbot.hex  flash ${flash}/32256 bytes, static RAM ${ram}/2048 bytes (AP=$api_mode, ${baud} baud)"
(( flash <= 32256 )) || { echo "build.sh: firmware too large for an Uno" >&2; exit 1; }
(( ram <= 1536 )) || { echo "build.sh: static RAM over 1536 bytes leaves too little stack" >&2; exit 1; }
