#!/bin/bash
# The paper's sweep as a Slurm job array: each array task is one shard of the same batch, with its
# own output directory, resumable (a requeued or re-submitted task finishes its shard without
# losing or repeating a run). Merge the shards afterwards with batch_merge.slurm.
#
#   sbatch --array=0-15 assets/cluster/batch_sweep.slurm
#   sbatch --dependency=afterok:<jobid> assets/cluster/batch_merge.slurm
#
# Every shard must be started with the same flags; change the sweep here, not per task.
# PRECISION=H makes it a --precision batch (RUNS is then the most runs per point, MIN_RUNS the
# pilot, default the batch's): without TARGETS each shard runs only its share of the pilots; with
# TARGETS=DIR (the merge of those pilots) it finishes its share of the sizes DIR fixed.
# assets/cluster/precision_sweep.sh submits the four jobs of that.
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
PRECISION=${PRECISION:-}
MIN_RUNS=${MIN_RUNS:-}
TARGETS=${TARGETS:-}
precision=()
if [ -n "$PRECISION" ]; then
  precision=(--precision "$PRECISION")
  if [ -n "$MIN_RUNS" ]; then precision+=(--min-runs "$MIN_RUNS"); fi
  if [ -n "$TARGETS" ]; then precision+=(--targets "$TARGETS"); fi
elif [ -n "$MIN_RUNS$TARGETS" ]; then
  echo "batch_sweep.slurm: MIN_RUNS and TARGETS need PRECISION" >&2
  exit 2
fi

# This task's shard (array_shard.sh). Slurm runs a copy of this script from its spool directory,
# so the helper is found from where the job was submitted (the repository's top), or CLUSTER_DIR.
# shellcheck source=SCRIPTDIR/array_shard.sh
. "${CLUSTER_DIR:-${SLURM_SUBMIT_DIR:-$PWD}/assets/cluster}/array_shard.sh"
array_shard batch_sweep.slurm

mkdir -p "$OUT"
# --resume starts the shard if its directory is new and finishes it otherwise. SIGTERM (sent by
# --signal before the time limit) stops it after the runs in flight; the requeued task resumes.
# exec, so the batch itself receives the signal.
exec "$CLOGBOX" batch --config "$PRESET" --shapes "$SHAPES" --apertures "$APERTURES" \
  --runs "$RUNS" --seed "$SEED" --threads "${SLURM_CPUS_PER_TASK:-1}" \
  --shard "$SHARD" --out "$OUT/shard-${index}" --resume "${precision[@]}"
