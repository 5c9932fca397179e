#!/usr/bin/env bash
# Joins the blocks of a sweep run in parts (return_numbers.sbatch) into one CSV, the same bytes
# as the sweep run whole: the header once, then every block's rows in order. Refuses to join
# while a block is missing.
#   examples/slurm/join_parts.sh out/return-numbers 16 > return-numbers.csv
set -euo pipefail
dir=$1
blocks=$2
for k in $(seq 1 "$blocks"); do
  [ -s "$dir/part-$k-of-$blocks.csv" ] || { echo "error: block $k of $blocks is missing: $dir/part-$k-of-$blocks.csv" >&2; exit 2; }
done
head -n 1 "$dir/part-1-of-$blocks.csv"
for k in $(seq 1 "$blocks"); do tail -n +2 "$dir/part-$k-of-$blocks.csv"; done
