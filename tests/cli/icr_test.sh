#!/usr/bin/env bash
# icr: the border, membership, pre-images, bad input.
set -u
. "$(dirname "$0")/harness.sh" "$1"

# icr: the border, membership by border and by dynamics, pre-images, bad input.
expect_error "icr below kappa_hat" "" icr --kappa 1.1 --r 0.8 --levels 40
expect_error "icr test and preimages" "0,0.1\n" icr --kappa 1.4 --r 0.8 --test --preimages 1
expect_error "icr grid" "" icr --kappa 1.4 --r 0.8 --preimages 1 --grid 10
expect_error "icr bad state" "0,-1\n" icr --kappa 1.4 --r 0.8 --test
"$chatter" icr --kappa 1.4 --r 0.8 >"$tmp/icr.csv" 2>"$tmp/icr.err" && grep -q "tau_C = -0.2503" "$tmp/icr.err" && [ "$(head -1 "$tmp/icr.csv")" = "tau,phase,w" ] && pass || fail "icr border: $(cat "$tmp/icr.err")"
printf 'tau,w\n0.1,0.05\n0.1,0.5\n0.3,0.05\n' | "$chatter" icr --kappa 1.4 --r 0.8 --test 2>/dev/null >"$tmp/icr-test.csv"
[ "$(cut -d, -f3,4 "$tmp/icr-test.csv" | tr '\n' ' ')" = "border,dynamic 1,1 0,0 1,1 " ] && pass || fail "icr test: $(cat "$tmp/icr-test.csv")"
"$chatter" icr --kappa 1.4 --r 0.8 --preimages 1 --grid 40x20 --plot "$tmp/icr.png" 2>/dev/null >"$tmp/icr-grid.csv" && [ "$(wc -l <"$tmp/icr-grid.csv")" -eq 801 ] && [ "$(wc -c <"$tmp/icr.png")" -gt 10000 ] && pass || fail "icr grid"

finish
