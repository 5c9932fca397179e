#!/usr/bin/env bash
# The paper's Fig. 12 sweep with the two-precision reliability on (2000 kappa values in [1.25, 2],
# r = 0.8, R_max = 10000, double checked against quad; target under 20 s on 2 cores),
# kappa_hat(0.8) to 12 digits in quad (target under 1 s), and on balls one return number near
# R = 3800 (target under 30 s on one core) and kappa_hat(0.8) enclosed to 31 digits.
# Wall time, CPU time and memory from /usr/bin/time -v. Needs a Release build (./run or ./test).
# The proven sweep over all 2000 kappa is scripts/fig12-proven.sh.
# Run: scripts/bench-return-number.sh [THREADS]
set -euo pipefail
cd "$(dirname "$0")/.."
chatter=build/bin/chatter
threads=${1:-0}
[ -x "$chatter" ] || { echo "error: $chatter not built" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
measure() {
  local what=$1
  shift
  /usr/bin/time -v "$@" >"$tmp/out" 2>"$tmp/time"
  local wall user sys mem
  wall=$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$tmp/time")
  user=$(sed -n 's/.*User time (seconds): //p' "$tmp/time")
  sys=$(sed -n 's/.*System time (seconds): //p' "$tmp/time")
  mem=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$tmp/time")
  echo "$what: wall $wall, user $user s, sys $sys s, max RSS $mem KB"
  echo "  command: ${*}"
  grep -v "Command being timed\|Elapsed\|User time\|System time\|Maximum resident" "$tmp/time" | grep -i "^return-number" || true
}
measure "Fig. 12 sweep (2000 kappa, double,quad)" \
  "$chatter" return-number --r 0.8 --kappa 1.25:2:2000 --max-impacts 10000 --precision double,quad --threads "$threads"
measure "kappa_hat(0.8), 12 digits, quad" "$chatter" threshold --r 0.8 --digits 12
echo "  result: $(tail -1 "$tmp/out")"
measure "kappa_hat(0.8), all quad digits" "$chatter" threshold --r 0.8
echo "  result: $(tail -1 "$tmp/out")"
# kappa = 1.983 (a point of the exact grid 1.9:2:101): R = 3920, period 6312, 4128 impacts.
measure "one proven return number near R = 3800, one core" \
  "$chatter" return-number --r 0.8 --kappa 1.983 --max-impacts 10000 --precision auto --threads 1
echo "  result: $(tail -1 "$tmp/out")"
measure "kappa_hat(0.8) enclosed on balls, 31 digits" "$chatter" threshold --r 0.8 --precision auto --digits 31
echo "  result: $(tail -1 "$tmp/out")"
