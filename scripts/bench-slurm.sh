#!/usr/bin/env bash
# Runs `tabula bench clear` as a Slurm job array of shards and merges them: shard I of N
# (`--shard I/N`, I = SLURM_ARRAY_TASK_ID from 0) writes OUT/part-I.json, and a job that starts
# when every shard has ended well (afterok) runs `tabula bench merge` into OUT/bench.json, which
# is then exactly what one `tabula bench clear ARGS --json` gives (times aside).
#
#   scripts/bench-slurm.sh [BENCH CLEAR ARGUMENTS...]
#   SHARDS=20 OUT=runs/mujoco100 scripts/bench-slurm.sh --sim mujoco --objects 10 --scenes 100 --seed 101
#
# Variables (environment):
#   TABULA        the tabula program, reachable from the compute nodes (default: build/bin/tabula
#                 of this checkout, as an absolute path)
#   SHARDS        N, the number of shards (array tasks; default 10)
#   OUT           directory for the parts, the merged JSON and Slurm's logs (default
#                 bench-slurm-<date>); on a file system the nodes share
#   SBATCH_ARGS   more sbatch options for every job, e.g. "--partition=short --account=lab"
#                 (default: none)
#   TIME          time limit per shard (sbatch --time; default 02:00:00)
#   DRY_RUN=1     print the sbatch commands (stderr) instead of submitting them
# Each shard is one task on one core (--cpus-per-task=1; the bench runs --jobs 1 unless ARGS
# say otherwise). Prints the two job ids. Exit 0 when both jobs were submitted.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
TABULA="${TABULA:-$here/build/bin/tabula}"
SHARDS="${SHARDS:-10}"
OUT="${OUT:-bench-slurm-$(date +%Y%m%d-%H%M%S)}"
SBATCH_ARGS="${SBATCH_ARGS:-}"
TIME="${TIME:-02:00:00}"
DRY_RUN="${DRY_RUN:-0}"

if ! [[ "$SHARDS" =~ ^[1-9][0-9]*$ ]]; then
  echo "bench-slurm.sh: SHARDS: '$SHARDS' is not a positive integer" >&2
  exit 2
fi
if [[ "$DRY_RUN" != 1 ]]; then
  if ! command -v sbatch > /dev/null; then
    echo "bench-slurm.sh: sbatch not found (is this a Slurm login node? DRY_RUN=1 prints the jobs)" >&2
    exit 2
  fi
  if [[ ! -x "$TABULA" ]]; then
    echo "bench-slurm.sh: TABULA: $TABULA is not an executable (build it, or set TABULA)" >&2
    exit 2
  fi
fi
mkdir -p "$OUT"
OUT="$(cd "$OUT" && pwd)"

# The bench arguments, quoted for the job scripts' shell.
args=""
for a in "$@"; do args+=" $(printf '%q' "$a")"; done
tabula_q="$(printf '%q' "$TABULA")"
out_q="$(printf '%q' "$OUT")"

shard_job="$tabula_q bench clear$args --json --shard \${SLURM_ARRAY_TASK_ID}/$SHARDS > $out_q/part-\${SLURM_ARRAY_TASK_ID}.json"
parts=""
for ((i = 0; i < SHARDS; ++i)); do parts+=" $out_q/part-$i.json"; done
merge_job="$tabula_q bench merge$parts > $out_q/bench.json"

# shellcheck disable=SC2206  # SBATCH_ARGS is a list of options, split on spaces on purpose
extra=($SBATCH_ARGS)
# DRY_RUN: the command on stderr, and a made-up job id for the merge's dependency.
submit() {
  if [[ "$DRY_RUN" == 1 ]]; then
    { printf 'sbatch'; printf ' %q' "$@"; printf '\n'; } >&2
    echo "DRY-RUN"
  else
    sbatch --parsable "$@"
  fi
}
array_id="$(submit "${extra[@]}" --job-name=tabula-bench --array="0-$((SHARDS - 1))" \
  --cpus-per-task=1 --time="$TIME" --output="$OUT/shard-%a.log" --wrap="$shard_job")"
merge_id="$(submit "${extra[@]}" --job-name=tabula-bench-merge --dependency="afterok:$array_id" \
  --cpus-per-task=1 --time=00:10:00 --output="$OUT/merge.log" --wrap="$merge_job")"
echo "shards: job $array_id (array 0-$((SHARDS - 1))), merge: job $merge_id -> $OUT/bench.json"
