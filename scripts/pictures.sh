#!/usr/bin/env bash
# Remakes the pictures the README and docs/ show, each with the command the docs give for it,
# so that none goes stale: CI runs it (into a scratch folder) on every change, and a change to
# what a picture shows runs it into the repository.
#
#   scripts/pictures.sh [--out DIR] [--all | --quick]
#
# --out DIR: write the pictures under DIR (assets/ and docs/images/ inside it) instead of the
#            repository itself.
# --all:     also the slow ones (on 2 cores: 30 s anytime runs, Table I's 100 runs per scene,
#            minutes; the suite's 90 problems, about 30 minutes); without it, those are listed
#            and left as they are.
# --quick:   the slow ones too, each by its own command on a small budget (1 s anytime runs,
#            4 runs per scene for Table I, one problem per family at 1 s for the suite): every
#            picture's command is run and checked to make its picture (CI). Needs --out: the
#            repository's pictures are never replaced by quick ones.
#
# FLYCRANE names the binary (default: target/release/flycrane, else target/debug/flycrane).
# Needs a graphics adapter or Mesa's lavapipe; the window screenshots need xvfb-run, the
# browser's picture web/dist/ (scripts/build-web.sh), chromium and chromedriver (each skipped,
# and said so, where it is missing).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
out=$root
all=0
quick=0
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=$2; shift 2 ;;
    --all) all=1; shift ;;
    --quick) quick=1; shift ;;
    -h|--help) sed -n '2,23p' "$0"; exit 0 ;;
    *) echo "scripts/pictures.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
if [ "$quick" = 1 ] && { [ "$all" = 1 ] || [ "$out" = "$root" ]; }; then
  echo "scripts/pictures.sh: --quick needs --out DIR and not --all (quick pictures never \
replace the repository's)" >&2
  exit 2
fi
bin=${FLYCRANE:-}
if [ -z "$bin" ]; then
  for b in target/release/flycrane target/debug/flycrane; do
    if [ -x "$b" ]; then bin=$root/$b; break; fi
  done
fi
if [ -z "$bin" ] || [ ! -x "$bin" ]; then
  echo "scripts/pictures.sh: no flycrane binary: cargo build --release first, or set FLYCRANE" >&2
  exit 2
fi
mkdir -p "$out/assets" "$out/docs/images"
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
made=()
fly() { "$bin" "$@" 2>&1 | grep -v '^adapter: ' || return "${PIPESTATUS[0]}"; }
pic() { local name=$1; shift; fly "$@"; made+=("$name"); }

# The scenes (README, docs/usage.md §Pictures).
for s in rescue open slot puzzle; do
  pic "assets/scene_$s.png" view "scenes/$s.toml" --render "$out/assets/scene_$s.png" \
    --width 960 --height 540 --seed 1
done
# Teaching (docs/teaching.md).
pic assets/teach_ridges.png view scenes/ridges.toml --render "$out/assets/teach_ridges.png" \
  --compare --width 800 --height 540
pic assets/teach_narrow_valley.png view scenes/narrow_valley.toml \
  --render "$out/assets/teach_narrow_valley.png" --compare --width 800 --height 540 --seed 4
# Renders after the framing (docs/usage.md §Pictures).
pic docs/images/render_puzzle_atrrt_after.png view scenes/puzzle.toml --planner atrrt \
  --render "$out/docs/images/render_puzzle_atrrt_after.png" --width 960 --height 540
pic docs/images/render_slot_after.png view scenes/slot.toml \
  --render "$out/docs/images/render_slot_after.png" --width 960 --height 540
pic docs/images/render_slot_compare_after.png view scenes/slot.toml --compare \
  --render "$out/docs/images/render_slot_compare_after.png" --width 640 --height 400
# A planner from outside the library (docs/architecture.md §5): PRM*'s roadmap on Rescue, by
# the example's own program beside the binary (cargo build --examples), skipped without it.
prm=$(dirname "$bin")/examples/prm
if [ -x "$prm" ]; then
  "$prm" view --planner prm --render "$out/docs/images/prm_rescue.png" 2>&1 | grep -v '^adapter: '
  made+=(docs/images/prm_rescue.png)
else
  echo "skipped docs/images/prm_rescue.png: no $prm (cargo build --examples)"
fi
# A film (README).
pic assets/ridges_rrt_vs_trrt.gif view scenes/ridges.toml --compare \
  --record "$out/assets/ridges_rrt_vs_trrt.gif" --fps 8 --duration 6 --width 640 --height 270
# The benchmark's figures (docs/usage.md §bench).
fly bench scenes/slot.toml --sweep temperature_rate=0.1,0.5,1 --runs 4 --max-time 10 \
  --out "$scratch/sw" --quiet > /dev/null
cp "$scratch/sw/sweep_temperature_rate.png" "$out/docs/images/sweep_temperature_rate_after.png"
made+=(docs/images/sweep_temperature_rate_after.png)
fly bench scenes/slot.toml --planners trrt,atrrt --runs 4 --max-time 5 --out "$scratch/cv" \
  --quiet > /dev/null
cp "$scratch/cv/convergence_slot.png" "$out/docs/images/convergence_slot_after.png"
cp "$scratch/cv/fig6_slot.png" "$out/docs/images/fig6_slot_after.png"
made+=(docs/images/convergence_slot_after.png docs/images/fig6_slot_after.png)
fly suite --out "$scratch/sq" --problems 1 --seed 1 > /dev/null
fly bench --suite "$scratch/sq" --planners trrt,atrrt,trrtstar,rrtstar --runs 2 --max-time 1 \
  --threads 2 --out "$scratch/sb1" --quiet > /dev/null
cp "$scratch/sb1/suite_mw.png" "$out/docs/images/suite_mw_after.png"
cp "$scratch/sb1/suite_success.png" "$out/docs/images/suite_success_after.png"
made+=(docs/images/suite_mw_after.png docs/images/suite_success_after.png)
# A flight (docs/usage.md §fly): Rescue's tensions and thrusts, Puzzle filmed at 4x.
fly plan scenes/rescue.toml --seed 1 --out "$scratch/rescue.json" > /dev/null
fly fly scenes/rescue.toml "$scratch/rescue.json" --out "$scratch/flight" > /dev/null
cp "$scratch/flight/flight.png" "$out/docs/images/flight_rescue.png"
fly plan scenes/puzzle.toml --seed 2 --out "$scratch/puzzle.json" > /dev/null
fly fly scenes/puzzle.toml "$scratch/puzzle.json" --record "$out/docs/images/flight_puzzle.gif" \
  --speed 4 --fps 10 --size 480x270 > /dev/null
made+=(docs/images/flight_rescue.png docs/images/flight_puzzle.gif)
# The window (docs/usage.md, docs/teaching.md), under a virtual display.
if command -v xvfb-run > /dev/null; then
  xvfb-run -a -s "-screen 0 1280x800x24" "$bin" view scenes/slot.toml --frames 80 \
    --screenshot "$out/assets/viewer_slot.png" > /dev/null 2>&1
  xvfb-run -a -s "-screen 0 1400x900x24" "$bin" view scenes/ridges.toml --compare --frames 40 \
    --screenshot "$out/assets/viewer_compare_ridges.png" --width 1400 --height 800 \
    > /dev/null 2>&1
  made+=(assets/viewer_slot.png assets/viewer_compare_ridges.png)
  # The panel at the window sizes it is laid out for (tests/it/panel_fit.rs measures them).
  for size in 1400x860 1280x720; do
    for mode in one compare; do
      flag=(); [ "$mode" = compare ] && flag=(--compare)
      xvfb-run -a -s "-screen 0 ${size}x24" "$bin" view scenes/rescue.toml "${flag[@]}" \
        --frames 60 --width "${size%x*}" --height "${size#*x}" \
        --screenshot "$out/docs/images/panel_${size}_$mode.png" > /dev/null 2>&1
      made+=("docs/images/panel_${size}_$mode.png")
    done
  done
else
  echo "skipped the window screenshots: xvfb-run is not installed (apt-get install xvfb xauth)"
fi
# The browser viewer (docs/web.md): T-RRT on the ridges cost map in headless Chromium, the
# address carrying a mistyped key that the scene picker names.
if [ -f web/dist/flycrane_bg.wasm ] && command -v chromedriver > /dev/null; then
  python3 tests/web/drive.py --dist web/dist --out "$scratch/web" --mode determinism \
    --query '?scene=ridges&planner=trrt&seed=1&T_rat=3' > /dev/null
  grep -q '"all_finished": true' "$scratch/web/result.json" \
    || { echo "scripts/pictures.sh: the page's planner did not finish" >&2; exit 1; }
  cp "$scratch/web/screenshot.png" "$out/assets/web_ridges.png"
  made+=(assets/web_ridges.png)
elif [ "${FLYCRANE_REQUIRE_WEB:-0}" = 1 ]; then
  echo "scripts/pictures.sh: FLYCRANE_REQUIRE_WEB=1 but no web/dist/ or no chromedriver" >&2
  exit 1
else
  echo "skipped assets/web_ridges.png: no web/dist/ (scripts/build-web.sh) or no chromedriver"
fi

slow=(assets/anytime_ridges_1s.png assets/anytime_ridges_30s.png
  assets/anytime_narrow_valley_1s.png assets/anytime_narrow_valley_30s.png
  assets/fig6_rescue.png assets/fig6_puzzle.png assets/suite_mw.png)
if [ "$all" = 1 ] || [ "$quick" = 1 ]; then
  # Quick: each command as it stands, on a budget of seconds.
  long=30 runs=100 problems=10 suite_s=10
  [ "$quick" = 1 ] && long=1 runs=4 problems=1 suite_s=1
  for s in ridges narrow_valley; do
    for t in 1 30; do
      pic "assets/anytime_${s}_${t}s.png" view "scenes/$s.toml" \
        --render "$out/assets/anytime_${s}_${t}s.png" --planner trrtstar \
        --max-time "$((t < long ? t : long))" --width 640 --height 430
    done
  done
  limit=(); [ "$quick" = 1 ] && limit=(--max-time 5)
  fly bench scenes/rescue.toml scenes/puzzle.toml --runs "$runs" "${limit[@]}" \
    --out "$scratch/t1" --quiet > /dev/null
  cp "$scratch/t1/fig6_rescue.png" "$scratch/t1/fig6_puzzle.png" "$out/assets/"
  made+=(assets/fig6_rescue.png assets/fig6_puzzle.png)
  # The suite (docs/evaluation.md, docs/performance.md): ten problems per family, size 0.5.
  fly suite --out "$scratch/suite" --problems "$problems" --seed 1 > /dev/null
  fly bench --suite "$scratch/suite" --planners trrt,atrrt,trrtstar,rrtstar --runs 1 \
    --max-time "$suite_s" --threads 2 --out "$scratch/sb" --quiet > /dev/null
  cp "$scratch/sb/suite_mw.png" "$out/assets/suite_mw.png"
  made+=(assets/suite_mw.png)
else
  echo "left as they are (--all remakes them): ${slow[*]}"
fi
for name in "${made[@]}"; do
  [ -s "$out/$name" ] || { echo "scripts/pictures.sh: $name was not made" >&2; exit 1; }
done
echo "remade ${#made[@]} pictures under $out: ${made[*]}"
