#!/usr/bin/env bash
# OMPL's planners beside ours on every FlyCrane problem of a problem suite (`flycrane suite
# --out DIR`: DIR/suite.json and one scene file per problem), every path scored by flycrane's
# own metric code; writes ompl/results_suite.csv (one line per run, with the problem's family)
# and the per-family table ompl/RESULTS_suite.md.
#
#   SUITE=DIR ompl/run_suite.sh                      # needs: apt-get install -y libompl-dev
#   SUITE=DIR SEEDS=2 PER_FAMILY=2 LIMIT_S=10 ompl/run_suite.sh
#   SUITE=DIR OMPL2_PLANNERS="trrtstar atrrt" ompl/run_suite.sh   # after ompl/get_ompl2.sh
#   SUITE=DIR OMPL_FEASIBILITY= ompl/run_suite.sh    # without OMPL's feasibility planners
#   SUITE=DIR OURS=trrt OMPL_PLANNERS= ompl/run_suite.sh   # first paths only: our T-RRT
#                                                    # beside OMPL's feasibility planners
#   SUITE=DIR APPEND=1 SEEDS=3 ompl/run_suite.sh     # resume, or add a seed: runs the CSV
#                                                    # already holds are not run again
#
# SUITE (required); SEEDS (3: seeds 1..SEEDS); LIMIT_S (10, every run); PER_FAMILY (the first
# N problems of each family; default all); FAMILIES (comma-separated; default all); OURS
# (`trrt atrrt trrtstar rrtstar`); OMPL_PLANNERS (`trrt bitrrt rrtstar`, OMPL from Debian;
# empty: none); OMPL_FEASIBILITY (`rrtconnect biest stride kpiece1 bkpiece1`, OMPL from Debian
# too, empty: none: the planners that look at validity only and stop at their first path, `rrt`
# also runs; KPIECE1, BKPIECE1 and STRIDE grow over the harness's projection onto the
# platform's position); a planner named in both lists runs once; OMPL2_PLANNERS (none;
# `trrtstar atrrt`, or any of the above, from OMPL 2.0.1: `make -C ompl harness-ompl2`);
# APPEND=1; CSV, RESULTS, OUT (where the path JSONs and the harness's notes go,
# ompl/out/suite); CARGO_TARGET_DIR.
#
# Like run.sh: one run per process, one at a time, interleaved (problem by problem, seed by
# seed, planner by planner) so that a busy machine slows every planner alike. Ours run with
# their default smoothing (`--smooth auto`): the CSV keeps the MW of their first and final
# paths both as planned and after smoothing; OMPL's paths are scored as planned. Cost-map
# problems (kind = "costmap") are skipped: the harness is FlyCrane-only. The report's
# "First paths" table puts the feasibility planners' solved counts and median times to the
# first path beside those of ours, per family. The machine's load (the 1-minute average,
# after every problem and seed) goes into the report.
set -euo pipefail
cd "$(dirname "$0")/.."
: "${SUITE:?SUITE=DIR, a folder with suite.json (flycrane suite --out DIR; or ompl/runs.py hand-suite DIR)}"
SEEDS=${SEEDS:-3}
LIMIT_S=${LIMIT_S:-10}
PER_FAMILY=${PER_FAMILY:-0}
FAMILIES=${FAMILIES:-}
OURS=${OURS:-"trrt atrrt trrtstar rrtstar"}
OMPL_PLANNERS=${OMPL_PLANNERS-"trrt bitrrt rrtstar"}
OMPL_FEASIBILITY=${OMPL_FEASIBILITY-"rrtconnect biest stride kpiece1 bkpiece1"}
OMPL2_PLANNERS=${OMPL2_PLANNERS:-}
APPEND=${APPEND:-0}
CSV=${CSV:-ompl/results_suite.csv}
RESULTS=${RESULTS:-ompl/RESULTS_suite.md}
OUT=${OUT:-ompl/out/suite}

. ompl/common.sh
build_all
mkdir -p "$OUT"
HARNESS_LOG=$OUT/harness.log
: >"$HARNESS_LOG"

if [ "$APPEND" != 1 ] || [ ! -f "$CSV" ]; then
  python3 ompl/runs.py header suite >"$CSV"
fi

problems=$(python3 ompl/runs.py problems "$SUITE" --per-family "$PER_FAMILY" --families "$FAMILIES")
[ -n "$problems" ] || { echo "run_suite.sh: no problems in $SUITE (FAMILIES=$FAMILIES)" >&2; exit 2; }

# done_already FILE LABEL SEED: whether the CSV holds that run (APPEND=1 resumes).
done_already() {
  [ "$APPEND" = 1 ] && awk -F, -v f="$1" -v p="$2" -v s="$3" \
    'NR > 1 && $4 == f && $5 == p && $7 == s { found = 1 } END { exit !found }' "$CSV"
}

# OMPL 1.5's planners: OMPL_PLANNERS, then OMPL_FEASIBILITY, each once.
ompl_planners=$(echo $OMPL_PLANNERS $OMPL_FEASIBILITY | tr ' ' '\n' | awk 'NF && !seen[$0]++' | tr '\n' ' ')

skipped=()
loads=()
started=$(date +%s)
while IFS=$'\t' read -r -u 3 family size index _seed rel file kind; do
  if [ "$kind" = costmap ]; then
    echo "  skipped $rel: a cost map (the harness is FlyCrane-only)"
    skipped+=("\`$rel\`")
    continue
  fi
  prefix="$family,$size,$index,$rel"
  "$HARNESS" "$file" --check >>"$HARNESS_LOG" 2>&1 || echo "  $rel: the harness's check failed (see $HARNESS_LOG)"
  for seed in $(seq 1 "$SEEDS"); do
    for p in $OURS; do
      done_already "$rel" "flycrane-$p" "$seed" && continue
      json=$OUT/$family-$index-$p-$seed.json
      plan_ours "$p" "$file" "$seed" "$LIMIT_S" auto "$json"
      echo "$prefix,$(python3 ompl/runs.py ours "$json" "$p" "$seed" --format suite)" >>"$CSV"
    done
    for p in $ompl_planners; do
      done_already "$rel" "ompl-$p" "$seed" && continue
      echo "$prefix,$(run_ompl "$HARNESS" "$p" "$file" "$seed" "$LIMIT_S" --first),none,nan,nan" >>"$CSV"
    done
    for p in $OMPL2_PLANNERS; do
      done_already "$rel" "ompl2-$p" "$seed" && continue
      echo "$prefix,$(run_ompl "$HARNESS2" "$p" "$file" "$seed" "$LIMIT_S" --first),none,nan,nan" >>"$CSV"
    done
    loads+=("$(cut -d' ' -f1 /proc/loadavg)")
    echo "  $rel seed $seed done ($(date +%T), load ${loads[-1]})"
  done
done 3<<<"$problems"
elapsed=$(( $(date +%s) - started ))
load_range=$(printf '%s\n' "${loads[@]}" | awk 'NF { if (n++ == 0 || $1 < lo) lo = $1; if ($1 > hi) hi = $1 }
  END { if (n) print (lo == hi ? lo : lo "-" hi) }')

ompl2_version=$(sed -n 's/^#define OMPL_VERSION "\(.*\)"/\1/p' ompl/ompl2/include/ompl/config.h 2>/dev/null || true)
python3 ompl/runs.py table "$CSV" --csv-name "$CSV" --suite "$SUITE" --limit "$LIMIT_S" \
  --skipped "$(IFS=,; echo "${skipped[*]:-}" | sed 's/,/, /g')" \
  --ompl-version "$(dpkg-query -W -f='${Version}' libompl-dev 2>/dev/null || echo unknown)" \
  --ompl2-version "${ompl2_version:-unknown}" --elapsed "$elapsed" \
  --elapsed-note "$([ "$APPEND" = 1 ] && echo " (this invocation, APPEND=1)")" \
  --machine "$(nproc) cores, 1-minute load average ${load_range:-unknown} over the run ($(cut -d' ' -f1-3 /proc/loadavg) at the end)" >"$RESULTS"
cat "$RESULTS"
