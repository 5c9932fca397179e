#!/usr/bin/env bash
# The map of proven return numbers R(kappa, r) on a cluster: scripts/return-map.sh with its cells
# shared among the job's MPI ranks (srun) and their threads; rank 0 writes OUT.h5 and OUT.png, which
# appear only complete. The map is one run: a job stopped mid-way leaves no file and is submitted
# again whole.
#
#   sbatch examples/slurm/return_map.sbatch
#   R_GRID=0.5:0.95:181 KAPPA_GRID=1.05:2:381 OUT=out/return-map-fine sbatch --ntasks=64 examples/slurm/return_map.sbatch
#
#SBATCH --job-name=chatter-return-map
#SBATCH --ntasks=8
#SBATCH --cpus-per-task=8
#SBATCH --time=02:00:00
set -euo pipefail
out=${OUT:-out/return-map-full}
if [ -s "$out.h5" ]; then
  echo "$out.h5: done"
  exit 0
fi
export CHATTER=${CHATTER:-build/bin/chatter}
export THREADS=${SLURM_CPUS_PER_TASK:-0}
export LAUNCH=${LAUNCH:-srun}  # how the ranks start: srun here, mpirun elsewhere
# sbatch runs a copy of this script in the folder it was submitted from: the repository.
exec "${SLURM_SUBMIT_DIR:-.}/scripts/return-map.sh" "$out"
