#!/usr/bin/env bash
# Clean release builds, one after the other, each in a target folder of its own
# (docs/performance.md §Build times): the planning core, the headless program, the whole
# program, and an outside planner project (examples/rrt_connect.rs in a folder outside the
# repository) on the headless crate (with its pictures and without: default-features =
# false) and on the whole program. Prints wall and CPU time and the
# packages in each tree. Usage: scripts/build-times.sh [SCRATCH_DIR]   (about 25 min, 2 cores)
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
scratch=${1:-$(mktemp -d)}
mkdir -p "$scratch"
export CARGO_PROFILE_RELEASE_DEBUG=line-tables-only CARGO_INCREMENTAL=0

# An outside project: the example planner, its main handing over to `program`'s.
outside() { # NAME DEPENDENCY MAIN
  local dir=$scratch/$1
  mkdir -p "$dir/src"
  cat >"$dir/Cargo.toml" <<TOML
[package]
name = "$1"
version = "0.1.0"
edition = "2024"

[dependencies]
flycrane-core = { path = "$repo/crates/flycrane-core" }
$2
rand = "0.10"
rand_chacha = "0.10"

[workspace]
TOML
  sed -e "s/flycrane::planners::register/flycrane_core::planners::register/" \
    -e "s/flycrane::cli::main()/$3/" "$repo/examples/rrt_connect.rs" >"$dir/src/main.rs"
  cp "$repo/Cargo.lock" "$dir/Cargo.lock"
  echo "$dir"
}

timed() { # LABEL DIR CARGO-ARGS...
  local label=$1 dir=$2
  shift 2
  local target=$scratch/target-$label
  rm -rf "$target"
  local t0 t1 cpu
  t0=$(date +%s.%N)
  cpu=$( { /usr/bin/time -f "%U %S" cargo build -q --release --offline --target-dir "$target" "$@" \
    --manifest-path "$dir/Cargo.toml" >/dev/null; } 2>&1 | tail -1)
  t1=$(date +%s.%N)
  local packages
  packages=$(cargo tree -q --offline --manifest-path "$dir/Cargo.toml" "$@" -e normal --prefix none | sort -u | wc -l)
  printf '%-22s %7.1f s wall %7.1f s CPU %4d packages\n' "$label" "$(echo "$t1 - $t0" | bc)" \
    "$(echo "$cpu" | awk '{print $1 + $2}')" "$packages"
}

timed core "$repo" -p flycrane-core
timed headless "$repo" -p flycrane-cli
timed program "$repo" -p flycrane
timed outside-headless "$(outside outside-headless 'flycrane-cli = { path = "'"$repo"'/crates/flycrane-cli" }' 'flycrane_cli::main()')"
timed outside-lean "$(outside outside-lean 'flycrane-cli = { path = "'"$repo"'/crates/flycrane-cli", default-features = false }' 'flycrane_cli::main()')"
timed outside-program "$(outside outside-program 'flycrane = { path = "'"$repo"'" }' 'flycrane::cli::main()')"
