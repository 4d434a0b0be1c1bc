#!/usr/bin/env bash
# Fails when a tracked C++ file is not clang-format clean (.clang-format at the root; the style of
# docs/ARCHITECTURE.md). Usage: scripts/format-check.sh   (fix with: clang-format -i FILE...)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
mapfile -t files < <(git ls-files '*.cpp' '*.h')
bad=()
for f in "${files[@]}"; do
  clang-format --dry-run --Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done
if ((${#bad[@]})); then
  echo "format-check: ${#bad[@]} of ${#files[@]} files are not clang-format clean: ${bad[*]}" >&2
  exit 1
fi
echo "format-check: ${#files[@]} files clang-format clean ($(clang-format --version | head -1))"
