#!/usr/bin/env bash
# The speed-up of a proven return-number sweep on MPI ranks (one thread each) against one
# process, measured in one run, and threads for comparison; the outputs are checked identical.
#   bench/mpi_scaling.sh [build folder] [ranks, default 2]
set -euo pipefail
build=${1:-build}
ranks=${2:-2}
chatter=$build/bin/chatter
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
sweep=(return-number --kappa 1.2:1.6:200 --r 0.8 --precision auto --max-impacts 4000)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
seconds() {  # seconds OUTPUT command...: wall time of the command, its stdout to OUTPUT
  local out=$1
  shift
  local start end
  start=$(date +%s.%N)
  "$@" >"$out" 2>/dev/null
  end=$(date +%s.%N)
  echo "$end - $start" | bc
}
alone=$(seconds "$tmp/alone" "$chatter" "${sweep[@]}" --threads 1)
one=$(seconds "$tmp/one" mpirun --quiet -np 1 "$chatter" "${sweep[@]}" --threads 1)
many=$(seconds "$tmp/many" mpirun --quiet -np "$ranks" "$chatter" "${sweep[@]}" --threads 1)
threads=$(seconds "$tmp/threads" "$chatter" "${sweep[@]}" --threads "$ranks")
for f in one many threads; do cmp -s "$tmp/alone" "$tmp/$f" || { echo "error: the output of '$f' differs" >&2; exit 1; }; done
echo "command: chatter ${sweep[*]}"
printf 'alone, 1 thread:           %6.2f s\n' "$alone"
printf 'mpirun -np 1, 1 thread:    %6.2f s\n' "$one"
printf 'mpirun -np %s, 1 thread:    %6.2f s  speed-up %.2f\n' "$ranks" "$many" "$(echo "$alone / $many" | bc -l)"
printf 'alone, %s threads:          %6.2f s  speed-up %.2f\n' "$ranks" "$threads" "$(echo "$alone / $threads" | bc -l)"
