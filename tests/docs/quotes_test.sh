#!/usr/bin/env bash
# Files the pages quote are quoted whole and as they are (docs/testing.md).
#   quotes_test.sh SOURCE_DIR PAGE.md...
# A fenced block opened by ```LANGUAGE PATH (e.g. ```cpp examples/orbit.cpp) must be exactly the
# file PATH of SOURCE_DIR, so a quoted example cannot drift from the one that is compiled and run.
set -uo pipefail
if [ $# -lt 2 ]; then
  echo "error: usage: $0 SOURCE_DIR PAGE.md..." >&2
  exit 2
fi
source_dir=$1
shift
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
quotes=0 failures=0
for page in "$@"; do
  [ -r "$page" ] || { echo "error: cannot read the page '$page'" >&2; exit 2; }
  in_block=0 line_no=0
  while IFS= read -r line || [ -n "$line" ]; do
    line_no=$((line_no + 1))
    if [ "$in_block" -eq 0 ]; then
      # Transcripts (```console MODE) are checked by transcripts_test.sh.
      if [[ "$line" =~ ^\`\`\`([A-Za-z0-9+-]+)[[:space:]]+([^[:space:]]+)[[:space:]]*$ ]] &&
         [ "${BASH_REMATCH[1]}" != console ]; then
        in_block=1 path=${BASH_REMATCH[2]} start=$line_no
        : >"$work/quote"
      fi
      continue
    fi
    if [[ "$line" =~ ^\`\`\`[[:space:]]*$ ]]; then
      in_block=0 quotes=$((quotes + 1))
      if [ ! -f "$source_dir/$path" ]; then
        echo "FAIL $page:$start: quotes '$path', which is not a file of $source_dir" >&2
        failures=$((failures + 1))
      elif ! cmp -s "$work/quote" "$source_dir/$path"; then
        echo "FAIL $page:$start: the quote differs from $path (--- page, +++ file):" >&2
        diff -u "$work/quote" "$source_dir/$path" | tail -n +3 >&2
        failures=$((failures + 1))
      fi
      continue
    fi
    printf '%s\n' "$line" >>"$work/quote"
  done <"$page"
done
echo "quotes: $quotes checked, $failures differ"
[ "$failures" -eq 0 ]
