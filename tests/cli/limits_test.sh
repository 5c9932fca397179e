#!/usr/bin/env bash
# Bounded work: no input makes a run spin or grow without limit; sizes are checked up front
# against the limits --help states; results stay within the run asked for.
set -u
. "$(dirname "$0")/harness.sh" "$1"

within() {  # within SECONDS what args...: the run ends (any status) within SECONDS
  local seconds=$1 what=$2
  shift 2
  timeout "$seconds" "$chatter" "$@" </dev/null >/dev/null 2>&1
  [ $? -ne 124 ] && pass || fail "$what: still running after $seconds s"
}
expect_error "a gap beyond 1e12" "" simulate --kappa 1.4 --r 0.8 --t-end 2 --x0 1e18 --summary
within 10 "a fall from 1e12" simulate --kappa 1.4 --r 0.8 --t-end 2 --x0 1e12 --summary
s=$("$chatter" simulate --kappa 1.4 --r 0.8 --t-end 2 --x0 1e12 --summary)
[ "$s" = "steps=0 impacts=0 contact_phases=0 accumulations=0 last=flight" ] && pass || fail "fall from 1e12: $s"
within 60 "a seed at 1e-20 in quad" manifold --kappa 1.8 --r 0.8 --levels 10 --seed-distance 1e-20 --precision quad

# No impact after t-end.
"$chatter" simulate --t-end 0.5 --x0 0.5 --kappa 1.4 --r 0.8 --impacts "$tmp/i.csv" >/dev/null 2>&1
[ "$(wc -l <"$tmp/i.csv")" -eq 1 ] && pass || fail "impact after t-end: $(cat "$tmp/i.csv")"
"$chatter" simulate --t-end 3.3 --kappa 1.8 --r 0.8 --v0 1 --impacts "$tmp/i.csv" >/dev/null 2>&1
awk -F, 'NR > 1 && $2 > 3.3 { bad = 1 } END { exit bad }' "$tmp/i.csv" && pass || fail "impacts beyond t-end"

# Standard input: endless lines and lines without end stop at the limits.
expect_error "a line without end" "$(head -c 5000 /dev/zero | tr '\0' 0)" map --kappa 1 --r 0.5
within 20 "endless zeros" map --kappa 1 --r 0.5 < <(head -c 100000000 /dev/zero)

# Work and sizes up front.
expect_error "bifurcation impacts" "" bifurcation --kappa 1:2:100000 --r 0.8 --transient 1000000 --ics 10
expect_error "bifurcation points" "" bifurcation --kappa 1:2:100000 --r 0.8 --record 1000 --ics 10
expect_error "return-number grid" "" return-number --kappa 1.1:2:1000001 --r 0.8
expect_error "return-number impacts" "" return-number --kappa 1.1:2:100000 --r 0.8 --max-impacts 10000000
expect_error "return-number proven impacts" "" return-number --kappa 1.1:2:100000 --r 0.8 --precision auto
expect_error "grid N beyond 1e9" "" return-number --r 0.8 --kappa 1.1:2:9999999999
# The LOW orbits kept at once: threads x R_max x bytes per state within 2 GiB (1e8 double states are 1.5 GiB).
expect_error_saying "return-number kept orbit" "--max-impacts 1000000000: 1 orbit of .* 14.9 GiB" "" \
  return-number --kappa 1.5 --r 0.8 --max-impacts 1000000000 --precision double,quad
expect_error_saying "return-number kept orbits" "2 orbits of .* 2.98 GiB" "" \
  return-number --kappa 1.5:1.6:2 --r 0.8 --max-impacts 100000000 --threads 2 --precision double,quad
for sub in bifurcation return-number map simulate; do
  "$chatter" "$sub" --help | grep -qi "at most\|limit\|1e" && pass || fail "$sub --help states no limit"
done

finish
