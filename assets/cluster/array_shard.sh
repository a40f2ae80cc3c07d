# shellcheck shell=bash disable=SC2034  # index and SHARD are for the script that sources this
# Sourced by the job-array scripts of this folder: this task's shard, its 0-based position in the
# array whatever the array's first id (--array=1-16 gives shards 0..15 of 16, as --array=0-15
# does). Slurm's SLURM_ARRAY_TASK_COUNT is the number of tasks; an array that is not one evenly
# stepped range (--array=0,2,5) is refused, since its ids do not number the shards.
#
#   array_shard NAME    # sets index (0-based) and SHARD ("index/count"); NAME is the script's,
#                       # for the message of a refused array
array_shard() {
  : "${SLURM_ARRAY_TASK_ID:?submit as a job array: sbatch --array=0-(n-1)}"
  local step=${SLURM_ARRAY_TASK_STEP:-1}
  if ((SLURM_ARRAY_TASK_MAX != SLURM_ARRAY_TASK_MIN + (SLURM_ARRAY_TASK_COUNT - 1) * step)); then
    echo "$1: --array must be one range such as 0-15 or 1-16 (got ids ${SLURM_ARRAY_TASK_MIN}..${SLURM_ARRAY_TASK_MAX} for ${SLURM_ARRAY_TASK_COUNT} tasks)" >&2
    exit 2
  fi
  index=$(((SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN) / step))
  SHARD="${index}/${SLURM_ARRAY_TASK_COUNT}"
}
