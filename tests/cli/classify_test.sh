#!/usr/bin/env bash
# classify: the shares of a brute-force diagram's trajectories by kind, from hand-made windows
# whose kind is known, and every malformed diagram refused before anything is written.
set -u
. "$(dirname "$0")/harness.sh" "$1"

header="kappa,ic,n,flight_time,phase,w,event"
# trajectory KAPPA IC FLIGHT_TIMES...: its rows.
trajectory() {
  local kappa=$1 ic=$2 n=0
  shift 2
  for t in "$@"; do
    n=$((n + 1))
    echo "$kappa,$ic,$n,$t,0.5,1,impact"
  done
}
{
  echo "$header"
  trajectory 1.0 0 1 2 3 4 5 6          # below --kappa-min 1.225: not counted
  trajectory 1.3 0 0 0 0 0 0 0          # zero flight time
  trajectory 1.3 1 1 2 1 2 1 2          # period 2
  trajectory 1.5 0 0.1 0.7 0.3 1.9 0.2 0.8  # scattered
  trajectory 1.5 1 0.5 0.5 0.5 0.5 0.5 0.5  # period 1
} >"$tmp/d.csv"
out=$("$chatter" classify --kappa-min 1.225 "$tmp/d.csv")
expected="diagram,trajectories,scattered_percent,periodic_percent,zero_flight_time_percent
d.csv,4,25.0,50.0,25.0"
[ "$out" = "$expected" ] && pass || fail "hand-made windows: $out"
[ "$("$chatter" classify "$tmp/d.csv" | tail -1)" = "d.csv,5,40.0,40.0,20.0" ] && pass || fail "no --kappa-min"
[ "$("$chatter" classify --kappa-min 1.4 --max-period 1 "$tmp/d.csv" | tail -1)" = "d.csv,2,50.0,50.0,0.0" ] &&
  pass || fail "--max-period 1"
# The tolerance is also the zero flight time's: at 2 the scattered window (all below 2) is at zero.
[ "$("$chatter" classify --kappa-min 1.4 --tolerance 2 "$tmp/d.csv" | tail -1)" = "d.csv,2,0.0,0.0,100.0" ] &&
  pass || fail "--tolerance 2"

# Subnormal flight times (the last impacts of a double iteration's chattering) are zero flight
# time: read as numbers, not compared as text.
{ echo "$header"; trajectory 1.3 0 8.948380989784637e-309 7.1e-309 5.7e-309 4.6e-309 3.6e-309 2.9e-309; } >"$tmp/sub.csv"
[ "$("$chatter" classify "$tmp/sub.csv" | tail -1)" = "sub.csv,1,0.0,0.0,100.0" ] && pass || fail "subnormal flight times"

# A real diagram: every trajectory is counted once, in the order of the files given.
"$chatter" bifurcation --kappa 1:2:5 --r 0.8 --transient 50 --record 10 --ics 3 >"$tmp/b.csv"
two=$("$chatter" classify "$tmp/b.csv" "$tmp/d.csv" | cut -d, -f1,2 | tr '\n' ' ')
[ "$two" = "diagram,trajectories b.csv,15 d.csv,5 " ] && pass || fail "two diagrams: $two"

# Malformed diagrams and values: one error line naming the file and line or the value, no output.
printf 'kappa,ic,n\n' >"$tmp/header.csv"
{ echo "$header"; echo "1.3,0,1,0.5,0.5,1"; } >"$tmp/fields.csv"
{ echo "$header"; trajectory 1.3 0 1 2; echo "1.3,0,4,1,0.5,1,impact"; } >"$tmp/gap.csv"
{ echo "$header"; echo "1.3,0,1,x,0.5,1,impact"; } >"$tmp/value.csv"
expect_error_saying "missing file" "'$tmp/none.csv': cannot be read" "" classify "$tmp/none.csv"
expect_error_saying "wrong header" "header.csv' line 1: expected the header" "" classify "$tmp/header.csv"
expect_error_saying "six fields" "fields.csv' line 2: expected 7 fields, found 6" "" classify "$tmp/fields.csv"
expect_error_saying "n skips" "gap.csv' line 4: n = 4 where 3 continues" "" classify "$tmp/gap.csv"
expect_error_saying "bad flight time" "value.csv' line 2: 'x'" "" classify "$tmp/value.csv"
expect_error "second file bad, no partial output" "" classify "$tmp/d.csv" "$tmp/gap.csv"
expect_error_saying "nothing above kappa-min" "no trajectory with kappa >= --kappa-min 3" "" classify --kappa-min 3 "$tmp/d.csv"
expect_error_saying "negative kappa-min" "--kappa-min '-1': kappa must be finite and >= 0" "" classify --kappa-min -1 "$tmp/d.csv"
expect_error_saying "zero tolerance" "--tolerance '0': must be finite and > 0" "" classify --tolerance 0 "$tmp/d.csv"
expect_error "max-period 0" "" classify --max-period 0 "$tmp/d.csv"
expect_error "no file" "" classify
expect_error "empty file name" "" classify ""

finish
