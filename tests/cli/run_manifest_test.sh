#!/usr/bin/env bash
# ./run's manifest: every entry is listed once with a caption, each figure it shows is drawn by its
# own command, its commands compute with chatter alone, and a name that is no entry is refused
# (exit 2, one error line) before anything is built.
set -u
. "$(dirname "$0")/harness.sh" "$1"
top=$(cd "$(dirname "$0")/../.." && pwd)
manifest=$top/scripts/figures.manifest

"$top/run" --list >"$tmp/list" 2>"$tmp/err" && [ ! -s "$tmp/err" ] && pass || fail "--list: $(cat "$tmp/err")"
entries=$(grep -c '^output ' "$manifest")
[ "$(wc -l <"$tmp/list")" -eq "$entries" ] && pass || fail "--list lists $(wc -l <"$tmp/list") of $entries entries"
[ -z "$(cut -f1 "$tmp/list" | sort | uniq -d)" ] && pass || fail "names twice: $(cut -f1 "$tmp/list" | sort | uniq -d)"
awk -F'\t' 'NF != 2 || $2 == "" { exit 1 }' "$tmp/list" && pass || fail "an entry without a caption"

# Each figure line names a file its own entry's command draws (--plot out/FILE).
awk '/^output / { name = $2 } /^command / { cmd[name] = cmd[name] $0 "\n" } /^figure / { fig[name] = fig[name] " " $2 }
  END { for (n in fig) { k = split(fig[n], f, " "); for (i = 1; i <= k; i++) if (index(cmd[n], "out/" f[i]) == 0) print n ": " f[i] } }' \
  "$manifest" >"$tmp/orphans"
[ ! -s "$tmp/orphans" ] && pass || fail "figures no command draws: $(cat "$tmp/orphans")"
# The numbers come from chatter's tested commands: no awk computes them.
grep -n '^command .*\bawk\b' "$manifest" >"$tmp/awk" && fail "awk in commands: $(head -3 "$tmp/awk")" || pass

expect_run_error() {
  local what=$1
  shift
  "$top/run" "$@" >"$tmp/out" 2>"$tmp/err"
  local rc=$?
  [ "$rc" -eq 2 ] && [ ! -s "$tmp/out" ] && [ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q '^error: ' "$tmp/err" &&
    pass || fail "$what: exit $rc, stdout '$(head -c 200 "$tmp/out")', stderr '$(cat "$tmp/err")'"
}
expect_run_error "unknown entry" --only no-such-entry.csv
grep -q "'no-such-entry.csv'" "$tmp/err" && pass || fail "unknown entry not named: $(cat "$tmp/err")"
expect_run_error "--only without a name" --only
expect_run_error "--only with two names" --only threshold.csv threshold-double.csv
expect_run_error "--list with an argument" --list threshold.csv

finish
