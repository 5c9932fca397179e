#!/usr/bin/env bash
# return-map: proven return numbers over a grid of kappa and r, above kappa_hat(r).
set -u
. "$(dirname "$0")/harness.sh" "$1"

expect_error_saying "r 1" "--r '1'" "" return-map --r 1 --kappa 1.5
expect_error_saying "r grid to 1" "--r '0.5:1:3'" "" return-map --r 0.5:1:3 --kappa 1.5
expect_error_saying "kappa 1" "every kappa must be > 1" "" return-map --r 0.8 --kappa 1:2:3
expect_error_saying "kappa nan" "'nan' is not a finite decimal" "" return-map --r 0.8 --kappa nan
expect_error "no kappa" "" return-map --r 0.8
expect_error "max-digits low" "" return-map --r 0.8 --kappa 1.5 --max-digits 10
expect_error "max-impacts negative" "" return-map --r 0.8 --kappa 1.5 --max-impacts -1
expect_error_saying "too many cells" "1001 x 1001" "" return-map --r 0.5:0.9:1001 --kappa 1.1:2:1001
expect_error_saying "too many impacts" "more than the limit of 1e+08 on balls" "" \
  return-map --r 0.5:0.9:100 --kappa 1.1:2:100 --max-impacts 100000
expect_error_saying "a figure of one row" "the map needs grids" "" return-map --r 0.8 --kappa 1.2:1.4:3 --plot "$tmp/m.png"
expect_error "a figure that is no figure" "" return-map --r 0.8:0.9:2 --kappa 1.2:1.4:3 --plot "$tmp/m.jpg"
expect_error "unwritable output" "" return-map --r 0.8 --kappa 1.5 --out /nonexistent/m.csv
expect_error "rows on a full disk: nothing on standard output" "" return-map --r 0.8 --kappa 1.5 --max-impacts 10 --rows /dev/full
[ ! -e "$tmp/m.png" ] && [ ! -e "$tmp/m.jpg" ] && pass || fail "the refused runs left files: $(ls -A "$tmp")"

# r = 0.8: kappa_hat = 1.22346899414...; R = 13 at 1.3 and 43 at 1.4, with periods 4 and 15 (quad
# against mpfr:60 converged, and proven by return-number --precision auto).
"$chatter" return-map --r 0.8 --kappa 1.1:1.4:4 --max-impacts 10000 >"$tmp/m.csv" 2>"$tmp/err"
[ "$(head -1 "$tmp/m.csv")" = "r,kappa,kappa_hat,cell,R,period,tau_inf,tau_inf_radius,digits,impacts,reason" ] && pass ||
  fail "header: $(head -1 "$tmp/m.csv")"
[ "$(wc -l <"$tmp/m.csv")" -eq 5 ] && pass || fail "a row a cell: $(wc -l <"$tmp/m.csv")"
[ "$(sed -n 2,3p "$tmp/m.csv" | cut -d, -f2,4,5,9 | tr '\n' ' ')" = "1.1000000000000000,below-threshold,, 1.2000000000000000,below-threshold,, " ] &&
  pass || fail "below kappa_hat: $(sed -n 2,3p "$tmp/m.csv")"
[ "$(cut -d, -f3 "$tmp/m.csv" | tail -n +2 | sort -u)" = "1.2234689941404" ] && pass || fail "kappa_hat: $(cut -d, -f3 "$tmp/m.csv" | sort -u)"
[ "$(sed -n 4,5p "$tmp/m.csv" | cut -d, -f2,4,5,6 | tr '\n' ' ')" = "1.3000000000000000,returned,13,4 1.4000000000000000,returned,43,15 " ] &&
  pass || fail "the cells above kappa_hat: $(cat "$tmp/m.csv")"
grep -q "^return-map: 1 r x 4 kappa = 4 cells: 2 above kappa_hat(r) computed, 2 proven (2 returned, 0 no return within R_max = 10000), 0 undecided; 2 below kappa_hat, 0 at it; up to [0-9]* digits$" "$tmp/err" &&
  pass || fail "summary: $(cat "$tmp/err")"
# R_max: R = 43 at 1.4 is no return with R_max = 42.
"$chatter" return-map --r 0.8 --kappa 1.4 --max-impacts 42 2>/dev/null | tail -1 | grep -q '^0.8,1.4,1.2234689941404,no-return,,,,,' &&
  pass || fail "R_max"

# The same map on any number of threads; CSV, HDF5 and the figure.
"$chatter" return-map --r 0.6:0.9:2 --kappa 1.5:1.9:3 --max-impacts 100 --threads 1 >"$tmp/m1.csv" 2>/dev/null
"$chatter" return-map --r 0.6:0.9:2 --kappa 1.5:1.9:3 --max-impacts 100 --threads 2 --out "$tmp/m2.csv" \
  --plot "$tmp/m.png" 2>/dev/null
cmp -s "$tmp/m1.csv" "$tmp/m2.csv" && [ "$(wc -l <"$tmp/m1.csv")" -eq 7 ] && pass || fail "the map depends on threads"
[ "$(head -c 4 "$tmp/m.png" | od -An -c | tr -d ' ')" = "211PNG" ] && [ "$(wc -c <"$tmp/m.png")" -gt 10000 ] && pass ||
  fail "figure"
"$chatter" return-map --r 0.6:0.9:2 --kappa 1.5:1.9:3 --max-impacts 100 --out "$tmp/m.h5" >"$tmp/out" 2>/dev/null
[ "$(head -c 4 "$tmp/m.h5" | od -An -c | tr -d ' ')" = "211HDF" ] && [ ! -s "$tmp/out" ] && pass || fail "HDF5"
# --rows: one row per r, the computed cells and how they ended.
"$chatter" return-map --r 0.6:0.9:2 --kappa 1.5:1.9:3 --max-impacts 100 --out "$tmp/m3.csv" --rows "$tmp/rows.csv" 2>/dev/null
cmp -s "$tmp/m1.csv" "$tmp/m3.csv" && pass || fail "--rows changed the map"
[ "$(cat "$tmp/rows.csv")" = "r,kappa_hat,computed,returned,no_return,undecided,returned_percent,median_R,max_R
0.60000000000000000,1.4590460027577,3,2,1,0,66.7,27,32
0.90000000000000000,1.116704946369,3,0,3,0,0.0,," ] && pass || fail "--rows: $(cat "$tmp/rows.csv")"
# An existing file is replaced only by a whole new map: a refused run leaves it as it was.
cp "$tmp/m1.csv" "$tmp/keep.csv"
"$chatter" return-map --r 0.6:0.9:2 --kappa 1:1.9:3 --out "$tmp/keep.csv" 2>/dev/null
cmp -s "$tmp/m1.csv" "$tmp/keep.csv" && pass || fail "a refused run touched the output"

finish
