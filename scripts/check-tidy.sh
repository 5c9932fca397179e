#!/usr/bin/env bash
# Runs clang-tidy (.clang-tidy) on every translation unit of the library, the CLI, the figures and
# the fuzz targets, with the compile commands of a build folder (default build/, configured by
# `cmake --preset release`, which exports them). Any finding fails: .clang-tidy makes them errors.
#   scripts/check-tidy.sh [build folder] [jobs, default 2]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
jobs=${2:-2}
[ -f "$build/compile_commands.json" ] || { echo "error: '$build/compile_commands.json' is missing (configure with cmake --preset release)" >&2; exit 2; }
[[ "$jobs" =~ ^[1-9][0-9]*$ ]] || { echo "error: jobs '$jobs' must be a positive whole number" >&2; exit 2; }
command -v run-clang-tidy >/dev/null || { echo "error: run-clang-tidy is not installed (scripts/install-deps.sh installs clang-tidy)" >&2; exit 2; }
# GCC's quadmath.h, after clang's own headers (as cmake/FindQuadmath.cmake does for clang builds).
gcc_include=$(gcc -print-file-name=include)
run-clang-tidy -quiet -p "$build" -j "$jobs" -extra-arg="-idirafter$gcc_include" \
  '/(src|apps|plot/src|fuzz)/[^/]*(/[^/]*)?\.cpp$'
