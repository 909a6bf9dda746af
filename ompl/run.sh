#!/usr/bin/env bash
# OMPL's planners beside ours on the same FlyCrane problems (README, "Against OMPL").
# Builds flycrane (release) and the OMPL harness, runs every planner on every seed, one run at a
# time and interleaved (seed by seed, planner by planner), so that a busy machine slows all
# alike, then writes ompl/results.csv and the table ompl/RESULTS.md.
#
#   ompl/run.sh                      # needs: apt-get install -y libompl-dev
#   OPEN_SEEDS=20 SLOT_SEEDS=10 SLOT_OMPL_SEEDS=5 OPEN_LIMIT_S=10 SLOT_LIMIT_S=60 ompl/run.sh
#   SCENES="open_generic" APPEND=1 ompl/run.sh   # one problem more, added to results.csv
#   OMPL2_PLANNERS="trrtstar atrrt" ompl/run.sh  # OMPL 2.0.1's too (ompl/get_ompl2.sh first)
#
# The same on a generated problem suite: ompl/run_suite.sh (the build and the runs are
# ompl/common.sh's, shared by both).
#
# Problems (SCENES, default all three): open = scenes/open.toml (octahedral crane), open_generic
# = ompl/open_generic.toml (the same problem with a generic crane, 20 degrees of torsion), both
# with OPEN_SEEDS and OPEN_LIMIT_S; slot = scenes/slot.toml with SLOT_SEEDS (ours),
# SLOT_OMPL_SEEDS (OMPL's) and SLOT_LIMIT_S.
#
# Every path is unsmoothed and scored by flycrane's own metric code (the harness calls it
# through the bridge), at the scene's edge resolution.
set -euo pipefail
cd "$(dirname "$0")/.."
OPEN_SEEDS=${OPEN_SEEDS:-20}
SLOT_SEEDS=${SLOT_SEEDS:-10}
SLOT_OMPL_SEEDS=${SLOT_OMPL_SEEDS:-5}
OPEN_LIMIT_S=${OPEN_LIMIT_S:-10}
SLOT_LIMIT_S=${SLOT_LIMIT_S:-60}
OMPL_PLANNERS=${OMPL_PLANNERS:-"trrt bitrrt rrt rrtconnect"}
OMPL2_PLANNERS=${OMPL2_PLANNERS:-}
OURS=${OURS:-"trrt rrt"}
OUT=${OUT:-ompl/out}
SCENES=${SCENES:-"open open_generic slot"}
APPEND=${APPEND:-0}

. ompl/common.sh
build_all

mkdir -p "$OUT"
CSV=ompl/results.csv
if [ "$APPEND" != 1 ] || [ ! -f "$CSV" ]; then
  python3 ompl/runs.py header results >"$CSV"
fi

ours() { # planner scene seed limit
  local json=$OUT/$1-$(basename "$2" .toml)-$3.json
  plan_ours "$1" "$2" "$3" "$4" none "$json"
  python3 ompl/runs.py ours "$json" "$1" "$3" --format results >>"$CSV"
}

run_scene() { # scene seeds ompl_seeds limit
  "$HARNESS" "$1" --check
  for seed in $(seq 1 "$2"); do
    for p in $OURS; do ours "$p" "$1" "$seed" "$4"; done
    if [ "$seed" -le "$3" ]; then
      for p in $OMPL_PLANNERS; do run_ompl "$HARNESS" "$p" "$1" "$seed" "$4" >>"$CSV"; done
      for p in $OMPL2_PLANNERS; do run_ompl "$HARNESS2" "$p" "$1" "$seed" "$4" >>"$CSV"; done
    fi
    echo "  $(basename "$1") seed $seed done ($(date +%T))"
  done
}

started=$(date +%s)
for scene in $SCENES; do
  case $scene in
    open) run_scene scenes/open.toml "$OPEN_SEEDS" "$OPEN_SEEDS" "$OPEN_LIMIT_S" ;;
    open_generic) run_scene ompl/open_generic.toml "$OPEN_SEEDS" "$OPEN_SEEDS" "$OPEN_LIMIT_S" ;;
    slot) run_scene scenes/slot.toml "$SLOT_SEEDS" "$SLOT_OMPL_SEEDS" "$SLOT_LIMIT_S" ;;
    *) echo "run.sh: unknown scene $scene (open, open_generic, slot)" >&2; exit 2 ;;
  esac
done
elapsed=$(( $(date +%s) - started ))
[ "$APPEND" = 1 ] && elapsed_note=" (this invocation: $SCENES)" || elapsed_note=""

python3 ompl/table.py "$CSV" \
  --ompl-version "$(dpkg-query -W -f='${Version}' libompl-dev 2>/dev/null || echo unknown)" \
  --limits "open ${OPEN_LIMIT_S} s, slot ${SLOT_LIMIT_S} s" \
  --elapsed "$elapsed" --elapsed-note "$elapsed_note" --machine "$(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg) at the end" \
  >ompl/RESULTS.md
cat ompl/RESULTS.md
