#!/usr/bin/env bash
# bifurcation: grids, limits, thread-count independence, HDF5.
set -u
. "$(dirname "$0")/harness.sh" "$1"

# bifurcation: grids, limits, thread-count independence.
expect_error "bifurcation reversed range" "" bifurcation --kappa 2:1:10 --r 0.8
expect_error "bifurcation N = 0" "" bifurcation --kappa 1:2:0 --r 0.8
expect_error "bifurcation malformed grid" "" bifurcation --kappa 1:2 --r 0.8
expect_error "bifurcation negative kappa" "" bifurcation --kappa -1:2:10 --r 0.8
expect_error "bifurcation record 0" "" bifurcation --kappa 1:2:10 --r 0.8 --record 0
expect_error "bifurcation too many points" "" bifurcation --kappa 1:2:100000 --r 0.8 --ics 1000 --record 10
expect_error "bifurcation unwritable" "" bifurcation --kappa 1:2:3 --r 0.8 --out /nonexistent/x.csv
expect_error "bifurcation bad r" "" bifurcation --kappa 1:2:3 --r 1.2
expect_error "bifurcation negative seed" "" bifurcation --kappa 1:2:3 --r 0.8 --seed -1
expect_error "bifurcation bad plot" "" bifurcation --kappa 1:2:3 --r 0.8 --plot x.jpg
b1=$("$chatter" bifurcation --kappa 0.5:2:30 --r 0.8 --transient 200 --record 5 --ics 4 --threads 1 | md5sum)
b2=$("$chatter" bifurcation --kappa 0.5:2:30 --r 0.8 --transient 200 --record 5 --ics 4 --threads 2 | md5sum)
[ "$b1" = "$b2" ] && pass || fail "bifurcation depends on the thread count"
rows=$("$chatter" bifurcation --kappa 0.5:2:30 --r 0.8 --transient 200 --record 5 --ics 4 | wc -l)
[ "$rows" -eq 601 ] && pass || fail "bifurcation rows: $rows"

h5=$("$chatter" bifurcation --kappa 0.5:2:30 --r 0.8 --transient 200 --record 5 --ics 4 --out "$tmp/d.h5")
[ -z "$h5" ] && [ "$(head -c 4 "$tmp/d.h5" | od -An -c | tr -d ' ')" = "211HDF" ] && pass || fail "bifurcation .h5 output"

# --precision auto: the proven diagram's rules and columns.
expect_error_saying "bifurcation auto underflow" "^error: --zeno underflow: .*--precision auto" "" \
  bifurcation --kappa 1:2:3 --r 0.8 --precision auto --zeno underflow
expect_error_saying "bifurcation max-digits without auto" "^error: --max-digits: .*--precision auto" "" \
  bifurcation --kappa 1:2:3 --r 0.8 --max-digits 100
expect_error_saying "bifurcation auto work limit" "1000 kappa x 10 initial conditions x (10000 + 10) impacts = 1e+08.*5e+07 per worker x 1" "" \
  bifurcation --kappa 0.3:2.2:1000 --r 0.8 --transient 10000 --precision auto --threads 1
expect_error_saying "bifurcation auto transient" "^error: --transient 200000: at most 100000" "" \
  bifurcation --kappa 1:2:3 --r 0.8 --transient 200000 --ics 1 --record 1 --precision auto
expect_error_saying "bifurcation auto kappa decimal" "^error: --kappa" "" bifurcation --kappa 1:2x:3 --r 0.8 --precision auto
expect_error "bifurcation auto max-digits low" "" bifurcation --kappa 1:2:3 --r 0.8 --precision auto --max-digits 5
auto_run() { "$chatter" bifurcation --kappa 0.9:1.3:3 --r 0.8 --transient 60 --record 3 --ics 2 --precision auto "$@"; }
auto_run --threads 1 >"$tmp/a1.csv" 2>"$tmp/a1.err" && auto_run --threads 2 >"$tmp/a2.csv" 2>/dev/null \
  && cmp -s "$tmp/a1.csv" "$tmp/a2.csv" && pass || fail "bifurcation auto depends on the thread count"
[ "$(head -1 "$tmp/a1.csv")" = "kappa,ic,n,flight_time,phase,w,event,proven,digits,radius,double_flight_time,double_agrees,reason" ] \
  && [ "$(wc -l <"$tmp/a1.csv")" -eq 19 ] && pass || fail "bifurcation auto columns: $(head -2 "$tmp/a1.csv")"
# Every row proven here, each radius within the resolution; double_agrees says whether all of the
# trajectory's double flight times are within 1e-6 of the proven ones (both kinds occur here).
awk -F, 'function settle() { if (key != "" && agrees != claimed) bad = 1; kinds[agrees] = 1 }
         NR > 1 && !($8 == 1 && $10 <= 1e-10) { bad = 1 }
         NR > 1 && $1 "," $2 != key { settle(); key = $1 "," $2; agrees = 1; claimed = $12 }
         NR > 1 { d = $4 - $11; if (d > 1e-6 || d < -1e-6) agrees = 0 }
         END { settle(); exit bad || !(0 in kinds) || !(1 in kinds) }' "$tmp/a1.csv" \
  && pass || fail "bifurcation auto rows: $(sed -n 2,4p "$tmp/a1.csv")"
grep -q '^bifurcation: 6 trajectories, 6 proven (100.0%)' "$tmp/a1.err" && pass || fail "bifurcation auto summary: $(cat "$tmp/a1.err")"
# Too few digits for a chaotic transient: undecided rows with a reason, never a value.
"$chatter" bifurcation --kappa 1.8:1.8:1 --r 0.8 --transient 300 --record 2 --ics 1 --precision auto --max-digits 30 \
  2>/dev/null >"$tmp/u.csv"
[ "$(sed -n 2p "$tmp/u.csv" | cut -d, -f4-9)" = ",,,undecided,0,30" ] && grep -q '(impact [0-9]*)$' "$tmp/u.csv" \
  && pass || fail "bifurcation auto undecided: $(cat "$tmp/u.csv")"
auto_run --out "$tmp/p.h5" 2>/dev/null && [ "$(head -c 4 "$tmp/p.h5" | od -An -c | tr -d ' ')" = "211HDF" ] \
  && pass || fail "bifurcation auto .h5 output"

finish
