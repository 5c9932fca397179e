#!/usr/bin/env bash
# Fails if any C++ file of the repository differs from what clang-format (.clang-format) makes of
# it; prints the first differences. `scripts/check-format.sh --fix` rewrites the files instead.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format >/dev/null || { echo "error: clang-format is not installed (scripts/install-deps.sh installs it)" >&2; exit 2; }
mapfile -d '' files < <(git ls-files -z --cached --others --exclude-standard -- '*.cpp' '*.hpp' | xargs -0 -r ls -d 2>/dev/null | tr '\n' '\0')
case "${1:-}" in
  --fix) clang-format -i "${files[@]}"; exit 0 ;;
  "") ;;
  *) echo "error: unknown argument '$1' (the only option is --fix)" >&2; exit 2 ;;
esac
if ! clang-format --dry-run --Werror "${files[@]}" 2>/tmp/check-format.$$; then
  head -40 /tmp/check-format.$$ >&2
  echo "error: $(grep -c 'error:' /tmp/check-format.$$) lines differ from .clang-format; run scripts/check-format.sh --fix" >&2
  rm -f /tmp/check-format.$$
  exit 1
fi
rm -f /tmp/check-format.$$
echo "${#files[@]} C++ files match .clang-format"
