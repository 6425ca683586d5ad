#!/usr/bin/env bash
# Fails (exit 1) when a C++ file of the tree differs from what clang-format makes of it with the
# root .clang-format, and names every such file. Fix with: deploy/scripts/check-format.sh --fix
# The Arduino sketch (deploy/firmware) is left to the Arduino IDE's own style.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
if ! command -v clang-format > /dev/null; then
  echo "check-format: clang-format is not installed (apt install clang-format)" >&2
  exit 2
fi
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h')
if [[ "${1:-}" == "--fix" ]]; then
  clang-format -i "${files[@]}"
  exit 0
fi
differ=()
for f in "${files[@]}"; do
  clang-format --dry-run -Werror "$f" > /dev/null 2>&1 || differ+=("$f")
done
if ((${#differ[@]})); then
  echo "check-format: ${#differ[@]} of ${#files[@]} files differ from .clang-format ($(clang-format --version | sed 's/.*version //')):" >&2
  printf '  %s\n' "${differ[@]}" >&2
  echo "fix them with: deploy/scripts/check-format.sh --fix" >&2
  exit 1
fi
echo "check-format: all ${#files[@]} C++ files match .clang-format"
