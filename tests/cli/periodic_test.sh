#!/usr/bin/env bash
# periodic: the table of bifurcation values and the orbits.
set -u
. "$(dirname "$0")/harness.sh" "$1"

# periodic: the table and the orbits.
expect_error "periodic bad r" "" periodic --r 0
expect_error "periodic n-max 0" "" periodic --r 0.8 --n-max 0
expect_error "periodic bad kappa" "" periodic --r 0.8 --kappa nan
t=$("$chatter" periodic --r 0.8 --n-max 2 | sed -n 2p)
[ "$t" = "1,0.34906585039886584,1.070836468247907,0.88888888888888895" ] && pass || fail "periodic table: $t"
"$chatter" periodic --r 0.8 --kappa 1.0 --n-max 1 | grep -q '^1,lower,.*,1,1,' && pass || fail "stable lower branch at kappa 1"

expect_error "periodic orbit without from" "" periodic --r 0.8 --kappa 1.09 --orbit 2:2
expect_error "periodic orbit malformed" "" periodic --r 0.8 --kappa 1.09 --orbit 2 --from 0.7,0.9
expect_error "periodic orbit p = 0" "" periodic --r 0.8 --kappa 1.09 --orbit 0:2 --from 0.7,0.9
expect_error "simulate t0 nan" "" simulate --kappa 1.4 --r 0.8 --t-end 5 --t0 nan
p2=$("$chatter" periodic --r 0.8 --kappa 1.0908 --orbit 2:2 --from 0.745,0.879 | tail -1)
[ "$(echo "$p2" | cut -d, -f1 | cut -c1-8)" = "0.744877" ] && pass || fail "period-2 orbit: $p2"

expect_error_saying "periodic orbit from a start without phase" "--from '1e300,1': .*ends in escape, not in a flight" "" \
  periodic --r 0.8 --kappa 1.8 --orbit 1:1 --from 1e300,1

finish
