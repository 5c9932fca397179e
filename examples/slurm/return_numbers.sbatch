#!/usr/bin/env bash
# A proven return-number sweep on a cluster, in blocks: each task of the job array computes one
# block of the kappa grid (--part K/M) on its MPI ranks and their threads, and writes it to its
# own file. A block whose file is there is skipped, so that submitting the job again resumes it
# (files appear only complete: a task killed mid-way leaves none). join_parts.sh joins them.
#
#   sbatch --array=1-16 examples/slurm/return_numbers.sbatch
#   GRID=1.2:2:8001 R=0.9 OUT=out/R-0.9 sbatch --array=1-32 examples/slurm/return_numbers.sbatch
#
#SBATCH --job-name=chatter-R
#SBATCH --ntasks=4
#SBATCH --cpus-per-task=8
#SBATCH --time=04:00:00
set -euo pipefail
chatter=${CHATTER:-build/bin/chatter}
grid=${GRID:-1.2:2:8001}
r=${R:-0.8}
out=${OUT:-out/return-numbers}
blocks=${SLURM_ARRAY_TASK_COUNT:-1}
block=${SLURM_ARRAY_TASK_ID:-1}
threads=${SLURM_CPUS_PER_TASK:-0}
launch=${LAUNCH:-srun}  # how the ranks start: srun here, mpirun elsewhere
mkdir -p "$out"
file=$out/part-$block-of-$blocks.csv
if [ -s "$file" ]; then
  echo "block $block of $blocks: done ($file)"
  exit 0
fi
# shellcheck disable=SC2086  # $launch is a command with its options
$launch "$chatter" return-number --kappa "$grid" --r "$r" --precision auto --threads "$threads" \
  --part "$block/$blocks" --out "$file"
