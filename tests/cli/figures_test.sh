#!/usr/bin/env bash
# Figures: created, non-trivial, PNG and SVG.
set -u
. "$(dirname "$0")/harness.sh" "$1"

# Figures: created, non-trivial, and PNG.
"$chatter" bifurcation --kappa 0.5:2:60 --r 0.8 --transient 300 --record 10 --ics 5 --plot "$tmp/d.png" >/dev/null
"$chatter" simulate --kappa 1.4 --r 0.8 --t-end 20 --plot "$tmp/s.svg" --summary >/dev/null
"$chatter" orbit --kappa 1.8 --r 0.8 -n 500 --plot "$tmp/o.png" --summary >/dev/null
"$chatter" periodic --r 0.8 --plot "$tmp/p.png" >/dev/null
printf '0,1\n0.3,0.5\n0.6,2\n' | "$chatter" map --kappa 1.4 --r 0.8 --plot "$tmp/m.png" >/dev/null
for f in d.png o.png p.png m.png; do
  [ "$(head -c 4 "$tmp/$f" | od -An -c | tr -d ' ')" = "211PNG" ] && [ "$(wc -c <"$tmp/$f")" -gt 10000 ] && pass || fail "figure $f"
done
grep -q '<svg' "$tmp/s.svg" && [ "$(wc -c <"$tmp/s.svg")" -gt 10000 ] && pass || fail "figure s.svg"
expect_error "periodic plot with kappa" "" periodic --r 0.8 --kappa 1.0 --plot "$tmp/x.png"

finish
