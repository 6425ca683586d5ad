#!/usr/bin/env bash
# Installs, from Debian 12's own packages, whatever this project needs and the machine lacks.
# Does nothing (and needs no network) when everything is already there.
# Usage: deploy/scripts/install-deps.sh [--with-extras]
#   --with-extras  also the tools only benchmarks, fuzzing and device tests use
#                  (pagmo2, clang's libFuzzer runtime, socat, docker-compose, Arduino toolchain,
#                  rsvg-convert to render the docs' SVG pictures as PNG, tcpdump and nftables
#                  for the lab tests on simulated hosts: captures, packet loss, chromium for the
#                  dashboard's browser tests, node and npm for the tests that read our topics and
#                  recordings with the field's own JavaScript readers (tests/js))
set -euo pipefail

core=(
  build-essential cmake ninja-build pkg-config git
  lld                           # the linker the build uses when it is there (CMakeLists.txt)
  libfastrtps-dev fastddsgen fastdds-tools
  libeigen3-dev libboost-dev    # Boost's headers: Asio, Beast, Geometry, Graph (all header-only here)
  nlohmann-json3-dev libspdlog-dev libfmt-dev
  libsqlite3-dev sqlite3 libcli11-dev
  libyaml-cpp-dev               # floor maps: the ROS map_server YAML beside each PGM
  libgtest-dev libgmock-dev libbenchmark-dev
  openssl iproute2 procps
  jq                            # deploy/scripts/docs-figures.sh (ctest docs.figures) reads --json output
)
extras=(libpagmo-dev clang clang-format libclang-rt-14-dev socat docker-compose arduino-core-avr arduino-mk librsvg2-bin
        tcpdump nftables python3-yaml chromium)

want=("${core[@]}")
[[ "${1:-}" == "--with-extras" ]] && want+=("${extras[@]}")
# Node.js: Debian's nodejs and npm, unless a node with npm is already on the PATH (a machine may
# carry another vendor's nodejs package, which Debian's npm package would conflict with).
if [[ "${1:-}" == "--with-extras" ]] && ! { command -v node && command -v npm; } >/dev/null 2>&1; then
  want+=(nodejs npm)
fi

missing=()
for pkg in "${want[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#want[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
[[ $(id -u) -ne 0 ]] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
