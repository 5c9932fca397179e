#!/usr/bin/env bash
# Step rate of Moreau's time-stepping: chatter against Siconos' MoreauJeanOSI(1/2), one run
# each, same model (kappa = 1.4, r = 0.8, h = 1e-4, from rest), counts only (--summary, no I/O).
# Needs a Release build with Siconos found (./test builds it). Run: scripts/bench-moreau.sh
set -euo pipefail
cd "$(dirname "$0")/.."
chatter=build/bin/chatter
siconos=build/bin/siconos_ball
[ -x "$siconos" ] || { echo "error: $siconos not built (Siconos not found at configure time)" >&2; exit 2; }
periods_siconos=200      # 2e6 steps: Siconos takes seconds
periods_chatter=20000    # 2e8 steps: chatter takes about as long
s_line=$("$siconos" 1.4 0.8 1e-4 "$periods_siconos" --summary)
s_rate=$(echo "$s_line" | sed 's/.*steps_per_second=//' | awk '{ printf "%.6f", $1 }')
start=$(date +%s.%N)
c_line=$("$chatter" simulate --method moreau --kappa 1.4 --r 0.8 --h 1e-4 --t-end "$periods_chatter" --summary)
end=$(date +%s.%N)
c_steps=$(echo "$c_line" | sed 's/steps=\([0-9]*\).*/\1/')
c_rate=$(echo "$c_steps / ($end - $start)" | bc -l)
echo "siconos: $s_line"
echo "chatter: $c_line seconds=$(echo "$end - $start" | bc -l | cut -c1-6) steps_per_second=$(printf '%.4g' "$c_rate")"
echo "ratio: $(printf '%.0f' "$(echo "$c_rate / $s_rate" | bc -l)")"
