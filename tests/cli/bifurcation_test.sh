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

finish
