#!/bin/bash
# The paper's whole study as a Slurm job array: task i of n runs shard i/n of the sweep (units of
# the canonical order k with k mod n = i), each into its own directory. --resume makes a requeued
# or restarted task continue from its journal instead of starting again.
#
#   sbatch --array=0-63 assets/cluster/reproduce_paper.slurm            # 64 shards
#   # when every task has finished (or as a dependent job, see README.md):
#   clogbox plot "$OUT"/shard-* --out "$OUT"/merged
#
# PRESET (default paper) is a preset name or a preset file, as for `clogbox reproduce --preset`.
#
#SBATCH --job-name=clogbox-paper
#SBATCH --cpus-per-task=8
#SBATCH --time=24:00:00
#SBATCH --requeue
#SBATCH --output=clogbox-paper-%A_%a.log

set -euo pipefail
OUT=${OUT:-$PWD/clogbox-paper}
CLOGBOX=${CLOGBOX:-clogbox}
PRESET=${PRESET:-paper}

# This task's shard: its 0-based position in the array, whatever the array's first id
# (--array=1-16 gives shards 0..15 of 16, as --array=0-15 does). Slurm's SLURM_ARRAY_TASK_COUNT is
# the number of tasks; an array that is not one evenly stepped range (--array=0,2,5) is refused,
# since its ids do not number the shards.
: "${SLURM_ARRAY_TASK_ID:?submit as a job array: sbatch --array=0-(n-1)}"
step=${SLURM_ARRAY_TASK_STEP:-1}
if ((SLURM_ARRAY_TASK_MAX != SLURM_ARRAY_TASK_MIN + (SLURM_ARRAY_TASK_COUNT - 1) * step)); then
  echo "reproduce_paper.slurm: --array must be one range such as 0-15 or 1-16 (got ids ${SLURM_ARRAY_TASK_MIN}..${SLURM_ARRAY_TASK_MAX} for ${SLURM_ARRAY_TASK_COUNT} tasks)" >&2
  exit 2
fi
index=$(((SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN) / step))
SHARD="${index}/${SLURM_ARRAY_TASK_COUNT}"

mkdir -p "$OUT"
srun "$CLOGBOX" reproduce --preset "$PRESET" --shard "$SHARD" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" --out "$OUT/shard-${index}" --resume
