#!/bin/bash
# A --precision sweep on Slurm: four jobs, each waiting for the one before (afterok).
#   1. batch_sweep.slurm as an array of SHARDS tasks: each shard runs its share of every point's
#      pilot (run indices 0 .. m-1; no shard holds a whole pilot, so none can fix a size);
#   2. batch_merge.slurm into $OUT/pilots: the merge fixes every point's final size from its pilot
#      and writes the sizes into $OUT/pilots/batch.json ("targets");
#   3. batch_sweep.slurm again with TARGETS=$OUT/pilots: each shard finishes its share of them;
#   4. batch_merge.slurm into $OUT/merged: the same journal and summary.csv as one unsharded
#      `clogbox batch --precision` of the sweep.
#
#   PRECISION=0.025 SHARDS=16 assets/cluster/precision_sweep.sh     # from the repository's top
#
# The sweep is batch_sweep.slurm's (PRESET, SHAPES, APERTURES, RUNS = the most runs per point,
# SEED, MIN_RUNS = the pilot, default clogbox's), from the environment, which sbatch hands to every
# job. SBATCH_ARGS adds options to every sbatch (e.g. "--partition=long"). Prints the job ids.
set -euo pipefail

: "${PRECISION:?set PRECISION=H, the half-width asked for (e.g. 0.025)}"
SHARDS=${SHARDS:-16}
if ! [[ $SHARDS =~ ^[1-9][0-9]*$ ]]; then
  echo "precision_sweep.sh: SHARDS=$SHARDS; allowed: an integer >= 1" >&2
  exit 2
fi
OUT=$(realpath -m "${OUT:-$PWD/paper-sweep}")
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
read -r -a extra <<<"${SBATCH_ARGS:-}"
export PRECISION OUT

# Submitted from the repository's top, as batch_sweep.slurm expects (it finds the preset there).
submit() { (cd "$root" && sbatch --parsable "${extra[@]}" "$@"); }

pilots=$(TARGETS='' submit --job-name=clogbox-pilots --array=0-$((SHARDS - 1)) \
  "$here/batch_sweep.slurm")
merge_pilots=$(MERGED=$OUT/pilots submit --job-name=clogbox-merge-pilots \
  --dependency=afterok:"$pilots" "$here/batch_merge.slurm")
finish=$(TARGETS=$OUT/pilots submit --job-name=clogbox-finish --array=0-$((SHARDS - 1)) \
  --dependency=afterok:"$merge_pilots" "$here/batch_sweep.slurm")
merge=$(MERGED=$OUT/merged submit --job-name=clogbox-merge --dependency=afterok:"$finish" \
  "$here/batch_merge.slurm")
echo "pilots $pilots merge-pilots $merge_pilots finish $finish merge $merge"
