#!/usr/bin/env bash
# Builds the API reference (target docs) and checks that it was written (docs/testing.md).
#   doxygen_test.sh CMAKE BUILD_DIR DOCS_DIR
# Doxygen's warnings do not fail the test; their number is printed and the log is kept.
set -uo pipefail
if [ $# -ne 3 ]; then
  echo "error: usage: $0 CMAKE BUILD_DIR DOCS_DIR" >&2
  exit 2
fi
cmake=$1 build=$2 docs=$3
"$cmake" --build "$build" --target docs || { echo "error: building the target docs failed" >&2; exit 1; }
[ -s "$docs/html/index.html" ] || { echo "error: Doxygen wrote no $docs/html/index.html" >&2; exit 1; }
log=$docs/doxygen-warnings.log
warnings=0
[ -f "$log" ] && warnings=$(grep -c 'warning:' "$log")
echo "doxygen: $docs/html/index.html, $warnings warnings ($log)"
