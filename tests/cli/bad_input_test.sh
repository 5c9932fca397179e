#!/usr/bin/env bash
# Malformed values and input: one error line, exit 2, nothing on standard output.
set -u
. "$(dirname "$0")/harness.sh" "$1"

expect_error "nan kappa" "0,1\n" map --kappa nan --r 0.8
expect_error "inf kappa" "0,1\n" map --kappa inf --r 0.8
expect_error "negative kappa" "0,1\n" map --kappa -1 --r 0.8
expect_error "r = 1" "0,1\n" map --kappa 1.1 --r 1
expect_error "r = 0" "0,1\n" map --kappa 1.1 --r 0
expect_error "r nan" "0,1\n" map --kappa 1.1 --r nan
expect_error "negative w" "0,-1\n" map --kappa 1.1 --r 0.8
expect_error "nan tau" "nan,1\n" map --kappa 1.1 --r 0.8
expect_error "inf w" "0,inf\n" map --kappa 1.1 --r 0.8
expect_error "malformed line after good ones" "0,1\n0.5,1\n0.5;1\n" map --kappa 1.1 --r 0.8
expect_error "three fields" "0,1,2\n" map --kappa 1.1 --r 0.8
expect_error "header not first" "0,1\ntau,w\n" map --kappa 1.1 --r 0.8
expect_error "unknown option" "0,1\n" map --kappa 1.1 --r 0.8 --bogus
expect_error "unknown precision" "0,1\n" map --kappa 1.1 --r 0.8 --precision float
expect_error "missing r" "0,1\n" map --kappa 1.1
expect_error "no subcommand" ""
expect_error "orbit nan w" "" orbit --kappa 1.1 --r 0.8 --w nan -n 3
expect_error "orbit negative w" "" orbit --kappa 1.1 --r 0.8 --w -0.5 -n 3
# w >= 0 as typed: '-1e-400' is -0 in double but negative all the same, in every precision.
for precision in double quad; do
  expect_error_saying "orbit w -1e-400 in $precision" "--w '-1e-400': w must be >= 0" "" \
    orbit --kappa 1.1 --r 0.8 --w -1e-400 -n 3 --precision "$precision"
done
"$chatter" orbit --kappa 1.1 --r 0.8 --w -0 -n 1 >/dev/null && pass || fail "orbit --w -0 is w = 0"
expect_error "orbit n = 0" "" orbit --kappa 1.1 --r 0.8 -n 0
expect_error "orbit n not a number" "" orbit --kappa 1.1 --r 0.8 -n many
expect_error "orbit bad tau" "" orbit --kappa 1.1 --r 0.8 --tau 1e999 -n 3
expect_error "quad range" "0,1e99999\n" map --kappa 1.1 --r 0.8 --precision quad
expect_error "grid N beyond 1e9" "" return-number --r 0.8 --kappa 1.1:2:9999999999
expect_error "return-number grid beyond its limit" "" return-number --r 0.8 --kappa 1.1:2:1000001

# The error line names the value and the rule.
printf '0,1\n0.5,-2\n' | "$chatter" map --kappa 1.1 --r 0.8 2>"$tmp/err" >/dev/null
grep -q "line 2" "$tmp/err" && grep -q -- "-2" "$tmp/err" && grep -q ">= 0" "$tmp/err" && pass || fail "error names line, value, rule: $(cat "$tmp/err")"
"$chatter" map --kappa 1.1 --r 1.5 </dev/null 2>"$tmp/err" >/dev/null
grep -q "1.5" "$tmp/err" && grep -q "(0, 1)" "$tmp/err" && pass || fail "r rule: $(cat "$tmp/err")"

finish
