#!/bin/bash
# GameComic on Slurm. As an array task (SLURM_ARRAY_TASK_ID set): the books of one shard of the
# manifest, one shard per task. As a plain job: the library over every shard (gamecomic gallery).
# submit.sh submits both, the gallery after every task has succeeded; see deploy/README.md.
#
#   sbatch --array=0-7 gamecomic.sbatch MANIFEST OUT      # eight shards
#   sbatch --dependency=afterok:JOBID gamecomic.sbatch MANIFEST OUT
#
# GAMECOMIC names the program (default: gamecomic on the PATH); GAMECOMIC_SHARDS, when set, is
# the number of shards, so that a part of the array can be submitted again on its own
# (--array=3,5) and keep its tasks' shards.
#SBATCH --job-name=gamecomic
#SBATCH --cpus-per-task=1
#SBATCH --mem=2G
#SBATCH --time=04:00:00
#SBATCH --output=gamecomic-%A_%a.out
set -euo pipefail
if [ $# -ne 2 ]; then
  echo "usage: sbatch [--array=0-N] gamecomic.sbatch MANIFEST OUT" >&2
  exit 2
fi
manifest=$1
out=$2
program=${GAMECOMIC:-gamecomic}
if [ -n "${SLURM_ARRAY_TASK_ID:-}" ]; then
  shards=()
  [ -n "${GAMECOMIC_SHARDS:-}" ] && shards=(--shards "$GAMECOMIC_SHARDS")
  exec "$program" batch "$manifest" -o "$out" --jobs "${SLURM_CPUS_PER_TASK:-0}" "${shards[@]}"
else
  exec "$program" gallery "$out"
fi
