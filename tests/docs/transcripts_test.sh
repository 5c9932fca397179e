#!/usr/bin/env bash
# Runs the console transcripts of one Markdown page and checks them (docs/testing.md).
#   transcripts_test.sh CHATTER PAGE.md [PROGRAM...]
# A transcript is a fenced block opened by ```console (indented or not). In it, a line starting
# with "$ " is a command (a trailing "\" continues it on the next line) and the lines up to the
# next command are its expected output: standard output and standard error together, as one
# pipe receives them; a line "..." stands for any number of lines. Every command must exit with
# status 0, every part of a pipeline included (show another status with `; echo "exit $?"`). A
# block opened by ```console exit-status-only checks the status alone, for output that is long or
# depends on time. Each block runs in a fresh empty directory, its commands in order, with
# `chatter` on PATH being CHATTER and each PROGRAM on PATH by its own name. A page without any
# transcript fails: its test would check nothing.
set -uo pipefail
if [ $# -lt 2 ]; then
  echo "error: usage: $0 CHATTER PAGE.md [PROGRAM...]" >&2
  exit 2
fi
page=$2
[ -r "$page" ] || { echo "error: cannot read the page '$page'" >&2; exit 2; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/bin"
# link NAME FILE: FILE on PATH as NAME.
link() {
  [ -f "$2" ] && [ -x "$2" ] || { echo "error: '$2' is not an executable file" >&2; exit 2; }
  ln -s "$(realpath "$2")" "$work/bin/$1"
}
link chatter "$1"
for program in "${@:3}"; do link "$(basename "$program")" "$program"; done
export PATH="$work/bin:$PATH" LC_ALL=C

blocks=0 commands=0 failures=0
block_dir="" status_only=0
cmd="" cmd_line=0 expected="$work/expected" continued=0

# matches EXPECTED ACTUAL: the lines agree, a line "..." of EXPECTED matching any run of lines.
matches() {
  grep -qx '\.\.\.' "$1" || { cmp -s "$1" "$2"; return; }
  awk 'FILENAME == ARGV[1] { e[++m] = $0; next } { a[++n] = $0 }
    END {
      # ok[i, j]: expected lines i.. match actual lines j..; filled from the ends.
      ok[m + 1, n + 1] = 1
      for (i = m + 1; i >= 1; i--)
        for (j = n + 1; j >= 1; j--) {
          if (i == m + 1) { ok[i, j] = (j == n + 1); continue }
          if (e[i] == "...") ok[i, j] = ok[i + 1, j] || (j <= n && ok[i, j + 1])
          else ok[i, j] = j <= n && e[i] == a[j] && ok[i + 1, j + 1]
        }
      exit !ok[1, 1]
    }' "$1" "$2"
}

# Runs the pending command of the current block and compares what it wrote.
finish_command() {
  [ -n "$cmd" ] || return 0
  commands=$((commands + 1))
  local actual="$work/actual" status
  # Each example is meant to take well under 5 s; the limit only stops a hung one.
  (cd "$block_dir" && timeout 30 bash -o pipefail -c "$cmd") >"$actual" 2>&1
  status=$?
  if [ "$status" -ne 0 ]; then
    echo "FAIL $page:$cmd_line: exit status $status: $cmd" >&2
    sed 's/^/  | /' "$actual" >&2
    failures=$((failures + 1))
  elif [ "$status_only" -eq 0 ] && ! matches "$expected" "$actual"; then
    echo "FAIL $page:$cmd_line: output differs (--- page, +++ actual): $cmd" >&2
    diff -u "$expected" "$actual" | tail -n +3 >&2
    failures=$((failures + 1))
  fi
  cmd=""
}

in_block=0 indent="" line_no=0
while IFS= read -r raw || [ -n "$raw" ]; do
  line_no=$((line_no + 1))
  if [ "$in_block" -eq 0 ]; then
    if [[ "$raw" =~ ^([[:space:]]*)\`\`\`console([[:space:]]+(.*))?$ ]]; then
      indent=${BASH_REMATCH[1]}
      case "${BASH_REMATCH[3]:-}" in
        "") status_only=0 ;;
        exit-status-only) status_only=1 ;;
        *) echo "FAIL $page:$line_no: unknown transcript mode '${BASH_REMATCH[3]}'" >&2
           failures=$((failures + 1)); status_only=1 ;;
      esac
      in_block=1 blocks=$((blocks + 1))
      block_dir=$(mktemp -d "$work/block.XXXX")
    fi
    continue
  fi
  line=${raw#"$indent"}
  if [[ "$line" =~ ^\`\`\`[[:space:]]*$ ]]; then
    finish_command
    in_block=0
    continue
  fi
  if [ "$continued" -eq 1 ]; then
    cmd="$cmd"$'\n'"$line"  # bash -c joins the lines at the backslash
    [[ "$line" == *\\ ]] || continued=0
  elif [[ "$line" == '$ '* ]]; then
    finish_command
    cmd=${line#'$ '} cmd_line=$line_no
    : >"$expected"
    [[ "$cmd" == *\\ ]] && continued=1
  elif [ -n "$cmd" ]; then
    printf '%s\n' "$line" >>"$expected"
  elif [ -n "$line" ]; then
    echo "FAIL $page:$line_no: output before the first command of a transcript" >&2
    failures=$((failures + 1))
  fi
done <"$page"
if [ "$in_block" -eq 1 ]; then
  finish_command
  echo "FAIL $page: a transcript is not closed" >&2
  failures=$((failures + 1))
fi

if [ "$blocks" -eq 0 ]; then
  echo "FAIL $page: no \`\`\`console transcript" >&2
  exit 1
fi
echo "$page: $blocks transcripts, $commands commands, $failures failed"
[ "$failures" -eq 0 ]
