#!/bin/bash
# The paper's whole study as a Slurm job array: task i of n runs shard i/n of the sweep (units of
# the canonical order k with k mod n = i), each into its own directory. --resume makes a requeued
# or restarted task continue from its journal instead of starting again.
#
#   sbatch --array=0-63 assets/cluster/reproduce_paper.slurm            # 64 shards
#   # when every task has finished (or as a dependent job, see README.md):
#   clogbox plot "$OUT"/shard-* --out "$OUT"/merged
#
#SBATCH --job-name=clogbox-paper
#SBATCH --cpus-per-task=8
#SBATCH --time=24:00:00
#SBATCH --requeue
#SBATCH --output=clogbox-paper-%A_%a.log

set -euo pipefail
OUT=${OUT:-$PWD/clogbox-paper}
CLOGBOX=${CLOGBOX:-clogbox}
mkdir -p "$OUT"

# SLURM_ARRAY_TASK_COUNT is the number of tasks of the array (0-based ids 0..n-1 with --array=0-N).
srun "$CLOGBOX" reproduce --preset paper \
  --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" \
  --out "$OUT/shard-$SLURM_ARRAY_TASK_ID" --resume
