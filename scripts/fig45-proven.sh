#!/usr/bin/env bash
# The proven Figs. 4 and 5 at the paper's resolution: r = 0.8, 1000 kappa in [0.3, 2.2], 10 starts and 10
# recorded impacts after 1000 and after 10000 transient impacts, under --zeno stall and resolve, on balls
# (bifurcation --precision auto). Each run's summary (standard error, kept in NAME.summary with the time it
# took) splits the double diagram's dark region into dynamics, rounding and undecided trajectories. The
# transient of 10000 needs a cluster (about 1e8 impacts of up to 2 ms each): the command after the folder
# launches the ranks, which share the kappa values; THREADS is each rank's --threads (default 0: all
# cores, for one rank per machine).
#   scripts/fig45-proven.sh [OUT_FOLDER [LAUNCHER...]]   e.g. scripts/fig45-proven.sh out/fig45 mpirun -np 64
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/fig45-proven}
[ $# -gt 0 ] && shift
mkdir -p "$out"
cmake --preset release >/dev/null
cmake --build --preset release --target chatter_cli >/dev/null
for transient in 1000 10000; do
  for zeno in stall resolve; do
    name="$out/brute-force-proven-$zeno-n$transient"
    /usr/bin/time -f "wall %E, user %U s, max RSS %M KB" "$@" build/bin/chatter bifurcation --kappa 0.3:2.2:1000 \
      --r 0.8 --transient "$transient" --record 10 --ics 10 --zeno "$zeno" --precision auto --threads "${THREADS:-0}" \
      --out "$name.csv" --plot "$name.png" 2>"$name.summary"
    cat "$name.summary"
  done
done
