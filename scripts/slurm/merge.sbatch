#!/usr/bin/env bash
# The merge job: once every shard of the array has finished (submit.sh makes it depend on
# the array with --dependency=afterok), joins OUT/shard-* into OUT/merged, the tables,
# CSVs and figures one machine would have written, and OMPL's log when OMPL_LOG is set.
#SBATCH --job-name=flycrane-merge
#SBATCH --cpus-per-task=1
set -euo pipefail
: "${OUT:?set OUT to the benchmark folder}"
: "${FLYCRANE:=flycrane}"
extra=()
if [ -n "${OMPL_LOG:-}" ]; then extra=(--ompl-log "$OMPL_LOG"); fi
exec "$FLYCRANE" bench merge "$OUT"/shard-* --out "$OUT/merged" "${extra[@]}"
