#!/usr/bin/env bash
# OMPL's planners beside ours on the same FlyCrane problems (README, "Against OMPL").
# Builds flycrane (release) and the OMPL harness, runs every planner on every seed, one run at a
# time and interleaved (seed by seed, planner by planner), so that a busy machine slows all
# alike, then writes ompl/results.csv and the table ompl/RESULTS.md.
#
#   ompl/run.sh                      # needs: apt-get install -y libompl-dev
#   OPEN_SEEDS=20 SLOT_SEEDS=10 SLOT_OMPL_SEEDS=5 OPEN_LIMIT_S=10 SLOT_LIMIT_S=60 ompl/run.sh
#
# Every path is unsmoothed and scored by flycrane's own metric code (the harness calls it
# through the bridge), at the scene's edge resolution.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
OPEN_SEEDS=${OPEN_SEEDS:-20}
SLOT_SEEDS=${SLOT_SEEDS:-10}
SLOT_OMPL_SEEDS=${SLOT_OMPL_SEEDS:-5}
OPEN_LIMIT_S=${OPEN_LIMIT_S:-10}
SLOT_LIMIT_S=${SLOT_LIMIT_S:-60}
OMPL_PLANNERS=${OMPL_PLANNERS:-"trrt bitrrt rrt rrtconnect"}
OURS=${OURS:-"trrt rrt"}
OUT=${OUT:-ompl/out}

cargo build --release --locked --bin flycrane
make -C ompl
TARGET=${CARGO_TARGET_DIR:-$ROOT/target}
FLYCRANE=$TARGET/release/flycrane
HARNESS=ompl/harness

mkdir -p "$OUT"
CSV=ompl/results.csv
echo "planner,scene,seed,solved,time_s,nodes,waypoints,mechanical_work,avg_cost,max_cost,integral_cost,length" >"$CSV"

ours() { # planner scene seed limit
  local json=$OUT/$1-$(basename "$2" .toml)-$3.json
  rm -f "$json"
  "$FLYCRANE" plan "$2" --planner "$1" --seed "$3" --smooth none --max-time "$4" --out "$json" \
    >/dev/null 2>&1 || true
  python3 - "$json" "$1" "$3" <<'PY' >>"$CSV"
import json, sys
path, planner, seed = sys.argv[1:]
try:
    r = json.load(open(path))
except (OSError, ValueError):
    print(f"flycrane-{planner},?,{seed},0,nan,0,0,nan,nan,nan,nan,nan")
    sys.exit()
s = r["stats"]
num = lambda v: "nan" if v is None else f"{v:.6g}"
print(",".join([f"flycrane-{planner}", r["scene"], seed, str(int(r["solved"])), f"{s['time_s']:.6f}",
                str(s["nodes"]), str(s["raw_waypoints"] if r["solved"] else 0), num(s["mechanical_work"]),
                num(s["avg_cost"]), num(s["max_cost"]), num(s["integral_cost"]), num(s["length"])]))
PY
}

ompl() { # planner scene seed limit
  # A crash or a hang past the limit counts as unsolved at the limit.
  timeout $(( ${4%.*} + 30 )) "$HARNESS" "$2" "$1" "$3" "$4" >>"$CSV" 2>/dev/null ||
    echo "ompl-$1,$(basename "$2" .toml),$3,0,$4,0,0,nan,nan,nan,nan,nan" >>"$CSV"
}

run_scene() { # scene seeds ompl_seeds limit
  "$HARNESS" "$1" --check
  for seed in $(seq 1 "$2"); do
    for p in $OURS; do ours "$p" "$1" "$seed" "$4"; done
    if [ "$seed" -le "$3" ]; then
      for p in $OMPL_PLANNERS; do ompl "$p" "$1" "$seed" "$4"; done
    fi
    echo "  $(basename "$1") seed $seed done ($(date +%T))"
  done
}

started=$(date +%s)
run_scene scenes/open.toml "$OPEN_SEEDS" "$OPEN_SEEDS" "$OPEN_LIMIT_S"
run_scene scenes/slot.toml "$SLOT_SEEDS" "$SLOT_OMPL_SEEDS" "$SLOT_LIMIT_S"
elapsed=$(( $(date +%s) - started ))

python3 ompl/table.py "$CSV" \
  --ompl-version "$(dpkg-query -W -f='${Version}' libompl-dev 2>/dev/null || echo unknown)" \
  --limits "open.toml ${OPEN_LIMIT_S} s, slot.toml ${SLOT_LIMIT_S} s" \
  --elapsed "$elapsed" --machine "$(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg) at the end" \
  >ompl/RESULTS.md
cat ompl/RESULTS.md
