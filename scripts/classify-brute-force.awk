# Classifies the trajectories of a chatter bifurcation CSV (record = 10) with kappa >= 1.225:
# periodic (period <= 5 within 1e-6), at zero flight time (all < 1e-6), or scattered (the dark region).
# Usage: awk -f scripts/classify-brute-force.awk diagram.csv
BEGIN { FS = "," }
NR == 1 { next }
{ key = $1 "," $2; ft[key, $3] = $4; kap[key] = $1; keys[key] = 1 }
END {
  for (k in keys) {
    if (kap[k] < 1.225) continue
    zero = 1; for (n = 1; n <= 10; n++) if (ft[k, n] > 1e-6) zero = 0
    per = 0
    for (p = 1; p <= 5 && !per; p++) { ok = 1; for (n = 1; n + p <= 10; n++) { d = ft[k, n] - ft[k, n + p]; if (d < 0) d = -d; if (d > 1e-6) ok = 0 } if (ok) per = 1 }
    total++; if (zero) z++; else if (per) pp++; else sc++
  }
  printf "%d trajectories with kappa >= 1.225: scattered %.1f%%, periodic %.1f%%, at zero flight time %.1f%%\n", total, 100*sc/total, 100*pp/total, 100*z/total
}
