# Sourced by ompl/run.sh and ompl/run_suite.sh, in the repository root: the build and one run
# of each side, so that both drivers build, run and score the planners alike.

# Builds flycrane (release), the harness and, where OMPL2_PLANNERS names any planner, the OMPL
# 2 harness (ompl/get_ompl2.sh first). Sets FLYCRANE, HARNESS and HARNESS2. Honours
# CARGO_TARGET_DIR.
build_all() {
  cargo build --release --locked --bin flycrane
  make -C ompl harness
  if [ -n "${OMPL2_PLANNERS:-}" ]; then make -C ompl harness-ompl2; fi
  FLYCRANE=${CARGO_TARGET_DIR:-$PWD/target}/release/flycrane
  HARNESS=ompl/harness
  HARNESS2=ompl/harness-ompl2
}

# plan_ours PLANNER SCENE SEED LIMIT_S SMOOTH JSON: one run of ours (release, the scene's
# defaults); its path JSON is JSON, absent where the run wrote none.
plan_ours() {
  rm -f "$6"
  "$FLYCRANE" plan "$2" --planner "$1" --seed "$3" --smooth "$5" --max-time "$4" --out "$6" \
    >/dev/null 2>&1 || true
}

# run_ompl HARNESS PLANNER SCENE SEED LIMIT_S [--first]: one OMPL run, its CSV line on stdout;
# the harness's notes go to $HARNESS_LOG (default: nowhere). A crash, or a hang 30 s past the
# limit, counts as unsolved at the limit.
run_ompl() {
  local harness=$1 planner=$2 scene=$3 seed=$4 limit=$5
  shift 5
  local label=ompl-$planner extra=""
  [ "$harness" = "$HARNESS2" ] && label=ompl2-$planner
  [ "${1:-}" = --first ] && extra=",nan,nan"
  local line
  if line=$(timeout $(( ${limit%.*} + 30 )) "$harness" "$scene" "$planner" "$seed" "$limit" "$@" \
              2>>"${HARNESS_LOG:-/dev/null}") && [ -n "$line" ]; then
    echo "$line"
  else
    echo "$label,$(basename "$scene" .toml),$seed,0,$limit,0,0,nan,nan,nan,nan,nan$extra"
  fi
}
