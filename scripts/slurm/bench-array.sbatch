#!/usr/bin/env bash
# One task of a benchmark's job array: shard K of N, K = the array task's id (submit with
# --array=1-N). It resumes its own folder, so a requeued or restarted task loses nothing and
# repeats no finished run. Submitted by submit.sh, which sets OUT and FLYCRANE; the
# arguments are `flycrane bench`'s (scenes, planners, runs, sweeps, ...).
#SBATCH --job-name=flycrane-bench
#SBATCH --cpus-per-task=1
#SBATCH --requeue
set -euo pipefail
: "${OUT:?set OUT to the benchmark folder}"
: "${FLYCRANE:=flycrane}"
k=${SLURM_ARRAY_TASK_ID:?run as a job array: sbatch --array=1-N}
n=${SLURM_ARRAY_TASK_COUNT:?run as a job array: sbatch --array=1-N}
exec "$FLYCRANE" bench "$@" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" \
  --shard "$k/$n" --resume --out "$OUT/shard-$k" --quiet
