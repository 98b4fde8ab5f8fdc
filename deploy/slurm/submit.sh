#!/bin/bash
# Submits a batch to Slurm: an array of SHARDS tasks over the manifest, then the gallery job,
# which runs once every task has succeeded. Prints the two job ids.
#   deploy/slurm/submit.sh MANIFEST OUT SHARDS [sbatch options...]
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: submit.sh MANIFEST OUT SHARDS [sbatch options...]" >&2
  exit 2
fi
manifest=$1 out=$2 shards=$3
shift 3
here=$(cd "$(dirname "$0")" && pwd)
export GAMECOMIC_SHARDS=$shards
array=$(sbatch --parsable "$@" --array="0-$((shards - 1))" "$here/gamecomic.sbatch" "$manifest" "$out")
array=${array%%;*}
gallery=$(sbatch --parsable "$@" --job-name=gamecomic-gallery --cpus-per-task=1 --mem=512M \
  --output="gamecomic-gallery-%j.out" --dependency="afterok:$array" --kill-on-invalid-dep=yes \
  "$here/gamecomic.sbatch" "$manifest" "$out")
echo "$array ${gallery%%;*}"
