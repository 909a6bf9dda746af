#!/usr/bin/env bash
# Submits a benchmark to Slurm as a job array of N shards and a merge job that waits for
# them all:
#
#   scripts/slurm/submit.sh N OUT [flycrane bench arguments...]
#   e.g. scripts/slurm/submit.sh 16 results/sweep scenes/slot.toml --runs 100 \
#          --planners rrt,trrt --sweep temperature_rate=0.1,0.5,1
#   or a suite: scripts/slurm/submit.sh 16 results/suite --suite suite --runs 10 \
#          --planners trrt,atrrt --max-time 10
#
# Shard K writes OUT/shard-K, the merge OUT/merged; the jobs' logs go to OUT/logs. The
# flycrane binary is $FLYCRANE (default: the one on PATH); OMPL_LOG=FILE also writes OMPL's
# benchmark log. Prints the two job ids ("ARRAY MERGE"). Extra sbatch options (partition,
# time limit, ...) go in SBATCH_ARGS, e.g. SBATCH_ARGS="--partition=short --time=2:00:00".
# The jobs run in the folder submit.sh runs in, so relative scene and suite paths work.
set -euo pipefail
if [ "$#" -lt 2 ]; then
  sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
n=$1 out=$2
shift 2
case "$n" in '' | *[!0-9]* | 0) echo "submit.sh: N must be a whole number of shards, got '$n'" >&2; exit 2 ;; esac
here=$(cd "$(dirname "$0")" && pwd)
flycrane=${FLYCRANE:-$(command -v flycrane || true)}
[ -n "$flycrane" ] || { echo "submit.sh: no flycrane on PATH; set FLYCRANE" >&2; exit 2; }
flycrane=$(cd "$(dirname "$flycrane")" && pwd)/$(basename "$flycrane")
mkdir -p "$out/logs"
out=$(cd "$out" && pwd)
# shellcheck disable=SC2086
array=$(sbatch --parsable ${SBATCH_ARGS:-} --array=1-"$n" \
  --export=ALL,OUT="$out",FLYCRANE="$flycrane" \
  --output="$out/logs/bench-%A_%a.out" "$here/bench-array.sbatch" "$@")
array=${array%%;*}
# shellcheck disable=SC2086
merge=$(sbatch --parsable ${SBATCH_ARGS:-} --dependency=afterok:"$array" \
  --export=ALL,OUT="$out",FLYCRANE="$flycrane",OMPL_LOG="${OMPL_LOG:-}" \
  --output="$out/logs/merge-%j.out" "$here/merge.sbatch")
echo "${array} ${merge%%;*}"
