#!/usr/bin/env bash
# Long runs show progress on a terminal and nothing in logs: a bar on standard error once a run has
# lasted a second, only when standard error is a terminal (script(1) provides one here).
set -u
. "$(dirname "$0")/harness.sh" "$1"

long_orbit="$chatter orbit --kappa 1.8 --r 0.8 -n 10000000 --summary"
if command -v script >/dev/null; then
  script -qc "$long_orbit" /dev/null | tr '\r' '\n' >"$tmp/tty"
  grep -q '^orbit \[#*' "$tmp/tty" && grep -q '^impacts=10000000 ' "$tmp/tty" && pass || fail "orbit on a terminal: $(head -c 300 "$tmp/tty")"
else
  echo "script(1) missing: the terminal case is not checked"
fi
$long_orbit 2>"$tmp/err" >/dev/null
[ ! -s "$tmp/err" ] && pass || fail "progress in a log: $(head -c 200 "$tmp/err")"

finish
