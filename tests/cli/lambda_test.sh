#!/usr/bin/env bash
# lambda: the fixed point, the parabola, the table.
set -u
. "$(dirname "$0")/harness.sh" "$1"

# lambda: the fixed point, the parabola, the table.
expect_error "lambda bad r" "" lambda --r 1
expect_error "lambda kappa below one" "" lambda --r 0.8 --kappa 0.9
expect_error "lambda table 0" "" lambda --r 0.8 --table 0
l=$("$chatter" lambda --r 0.8 | tail -1 | cut -d, -f2)
awk -v l="$l" 'BEGIN { t = 1.5 - sqrt(2.25 - 3 * l); f = -0.8 * (1 - (1 - l) / ((1 - t) * (1 - t))); exit !(l > 0 && l < 2/3 && (f - l < 1e-12) && (l - f < 1e-12)) }' && pass || fail "lambda_inf $l"
[ "$("$chatter" lambda --r 0.8 --table 10 | wc -l)" -eq 11 ] && pass || fail "lambda table"
"$chatter" lambda --r 0.8 --plot "$tmp/l.png" >/dev/null && [ "$(wc -c <"$tmp/l.png")" -gt 10000 ] && pass || fail "lambda plot"

finish
