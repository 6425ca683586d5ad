#!/usr/bin/env bash
# Installs the test-only JavaScript packages (pinned in package-lock.json) into DEST/node_modules,
# from the npm registry, once per lock file: a second call with the same lock does nothing.
# Usage: tests/js/setup.sh DEST        (the build calls it with build/js)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
dest=${1:?usage: tests/js/setup.sh DEST}
mkdir -p "$dest"
stamp="$dest/node_modules/.swarm-lock.sha256"
want=$(sha256sum "$here/package-lock.json" | cut -d' ' -f1)
if [[ -f "$stamp" && "$(cat "$stamp")" == "$want" ]]; then
  exit 0
fi
cp "$here/package.json" "$here/package-lock.json" "$dest/"
(cd "$dest" && npm ci --ignore-scripts --no-audit --no-fund --loglevel=error)
echo "$want" > "$stamp"
echo "tests/js: packages installed in $dest/node_modules"
