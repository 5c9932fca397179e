#!/usr/bin/env bash
# map: the CSV, the digits of each precision, P^-1 undoing P.
set -u
. "$(dirname "$0")/harness.sh" "$1"

# map: header, 17 significant digits, events.
out=$(printf 'tau,w\n0,1\n0.3,0\n' | "$chatter" map --kappa 1.1 --r 0.8)
[ "$(echo "$out" | head -1)" = "tau,w,tau_next,w_next,event" ] && pass || fail "map header: $out"
[ "$(echo "$out" | sed -n 2p)" = "0,1,0.59658749477223705,0.66474650963274273,flight" ] && pass || fail "map row: $out"
echo "$out" | sed -n 3p | grep -q ',stick$' && pass || fail "stick event: $out"

# map --inverse undoes map (to the printed digits).
fwd=$(printf '0.2,1.5\n' | "$chatter" map --kappa 1.8 --r 0.8 | sed -n 2p | cut -d, -f3,4)
back=$(echo "$fwd" | "$chatter" map --kappa 1.8 --r 0.8 --inverse | sed -n 2p | cut -d, -f3,4)
python3 -c "import sys; a,b=map(float,'$back'.split(',')); sys.exit(0 if abs(a-0.2)<1e-13 and abs(b-1.5)<1e-13 else 1)" && pass || fail "inverse: $back"

# Higher precisions print more digits and parse the text at that precision.
q=$(printf '0.1,1\n' | "$chatter" map --kappa 1.1 --r 0.8 --precision quad | sed -n 2p | cut -d, -f1)
[ "$q" = "0.100000000000000000000000000000000005" ] && pass || fail "quad parses text: $q"
m=$(printf '0,1\n' | "$chatter" map --kappa 1.1 --r 0.8 --precision mpfr50 | sed -n 2p | cut -d, -f3)
case "$m" in 0.596587494772237059736002563519158134474985425943*) pass ;; *) fail "mpfr50 digits: $m" ;; esac

finish
