#!/bin/bash
# The paper's sweep as a Slurm job array: each array task is one shard of the same batch, with its
# own output directory, resumable (a requeued or re-submitted task finishes its shard without
# losing or repeating a run). Merge the shards afterwards with batch_merge.slurm.
#
#   sbatch --array=0-15 assets/cluster/batch_sweep.slurm
#   sbatch --dependency=afterok:<jobid> assets/cluster/batch_merge.slurm
#
# Every shard must be started with the same flags; change the sweep here, not per task.
# This is the plain batch (journals and summaries); assets/cluster/reproduce_paper.slurm runs
# `clogbox reproduce --preset paper` instead, which also draws the figures.
#SBATCH --job-name=clogbox
#SBATCH --cpus-per-task=8
#SBATCH --time=24:00:00
#SBATCH --requeue
#SBATCH --signal=B:TERM@300
#SBATCH --output=clogbox-%A_%a.log

set -euo pipefail

CLOGBOX=${CLOGBOX:-clogbox}
OUT=${OUT:-$PWD/paper-sweep}
# Slurm runs a copy of this script from its spool directory, so paths are taken from where the job
# was submitted (the repository's top, as in the usage lines above), not from "$0".
PRESET=${PRESET:-${SLURM_SUBMIT_DIR:-$PWD}/assets/presets/paper.json}
SHAPES=${SHAPES:-disk,triangle,square,pentagon,hexagon,heptagon}
APERTURES=${APERTURES:-1.5:7:0.5}
RUNS=${RUNS:-1500}
SEED=${SEED:-1}

# Slurm's array ids are 0-based like --shard; the count is the size of the array.
: "${SLURM_ARRAY_TASK_ID:?submit with sbatch --array=0-(n-1)}"
SHARD="${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}"

mkdir -p "$OUT"
# --resume starts the shard if its directory is new and finishes it otherwise. SIGTERM (sent by
# --signal before the time limit) stops it after the runs in flight; the requeued task resumes.
# exec, so the batch itself receives the signal.
exec "$CLOGBOX" batch --config "$PRESET" --shapes "$SHAPES" --apertures "$APERTURES" \
  --runs "$RUNS" --seed "$SEED" --threads "${SLURM_CPUS_PER_TASK:-1}" \
  --shard "$SHARD" --out "$OUT/shard-${SLURM_ARRAY_TASK_ID}" --resume
