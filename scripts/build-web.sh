#!/usr/bin/env bash
# Builds the browser viewer into web/dist/ (docs/web.md): the crate's library compiled for
# wasm32-unknown-unknown as a cdylib, wasm-bindgen's JS glue, wasm-opt where installed, and
# web/index.html. Serve web/dist/ with any static file server.
#
# Two toolchains work:
#   - rustup with the target: `rustup target add wasm32-unknown-unknown` (a normal machine);
#   - Debian's rustc-web with its standard library's source (`apt-get install rustc-web
#     rust-web-src lld-22`), which compiles std for wasm32 from source (-Zbuild-std): the
#     route on machines where rustup cannot fetch the target (this project's CI).
# wasm-bindgen (the CLI) must be the version in Cargo.lock:
#   cargo install wasm-bindgen-cli --version "$(scripts/build-web.sh --bindgen-version)"
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
bindgen_version="$(awk '/^name = "wasm-bindgen"$/ { getline; gsub(/"/, "", $3); print $3 }' Cargo.lock)"
if [[ "${1:-}" == "--bindgen-version" ]]; then
    echo "$bindgen_version"
    exit 0
fi
target=wasm32-unknown-unknown
profile="${FLYCRANE_WEB_PROFILE:-release}"
export CARGO_TARGET_DIR="${FLYCRANE_WEB_TARGET_DIR:-$root/target/web}"
# No debug info in the page's .wasm (the native release build keeps its line tables), and
# the whole program optimised at once: a smaller and faster page for a longer build.
export CARGO_PROFILE_RELEASE_DEBUG=false CARGO_PROFILE_RELEASE_STRIP=debuginfo \
    CARGO_PROFILE_RELEASE_LTO=true CARGO_PROFILE_RELEASE_CODEGEN_UNITS=1
build=(cargo rustc --locked -p flycrane --lib --crate-type cdylib --target "$target")
[[ "$profile" == release ]] && build+=(--release)
# Dependencies optimised for size, except those the planner spends its time in (the program's
# code and the planning core, and the generic code they instantiate, stay at opt-level 3): the
# viewer's GPU, shader, font and UI crates (the renderer's crate among them) make most of the
# page's code and none of its planning.
if [[ "${FLYCRANE_WEB_SIZE:-1}" == 1 ]]; then
    build+=(--config 'profile.release.package."*".opt-level="s"')
    build+=(--config 'profile.release.package.flycrane-render.opt-level="s"')
    for hot in parry3d nalgebra simba rand_chacha rand_core compiler_builtins; do
        build+=(--config "profile.release.package.$hot.opt-level=3")
    done
fi

if rustc --print sysroot >/dev/null 2>&1 &&
    [[ -d "$(rustc --print sysroot)/lib/rustlib/$target/lib" ]]; then
    echo "build-web: rustc $(rustc --version | cut -d' ' -f2) with the $target target installed" >&2
else
    debian_rustc="${FLYCRANE_WEB_RUSTC:-/usr/bin/rustc}"
    src="$("$debian_rustc" --print sysroot 2>/dev/null)/lib/rustlib/src/rust"
    if [[ ! -x "$debian_rustc" || ! -d "$src/library" ]]; then
        echo "build-web: no toolchain for $target: run \`rustup target add $target\`," >&2
        echo "  or on Debian 12 \`apt-get install rustc-web rust-web-src lld-22\`" >&2
        exit 2
    fi
    echo "build-web: $("$debian_rustc" --version) with std built from $src" >&2
    export RUSTC="$debian_rustc" RUSTC_BOOTSTRAP=1
    build+=(-Zbuild-std=std,panic_abort)
fi

if ! command -v wasm-bindgen >/dev/null ||
    [[ "$(wasm-bindgen --version | cut -d' ' -f2)" != "$bindgen_version" ]]; then
    echo "build-web: wasm-bindgen $bindgen_version is needed (the version in Cargo.lock):" >&2
    echo "  cargo install wasm-bindgen-cli --version $bindgen_version" >&2
    exit 2
fi

"${build[@]}"
dist="$root/web/dist"
rm -rf "$dist"
mkdir -p "$dist"
# Without the function names (the name section was 1.4 MB of 10.5); stripping them in the
# link instead would take the section wasm-bindgen reads the module's features from.
wasm-bindgen --target web --no-typescript --remove-name-section --remove-producers-section \
    --out-dir "$dist" --out-name flycrane \
    "$CARGO_TARGET_DIR/$target/$profile/flycrane.wasm"
# wasm-opt where it is recent: binaryen 108 (Debian 12's) rewrites the externref table that
# wasm-bindgen's glue fills, and the page then fails to start ("WebAssembly.Table.set():
# Argument 1 is invalid"); 117 and later are meant to handle it (not checked here).
opt_version="$( (wasm-opt --version 2>/dev/null || true) | awk '{ print $3 }')"
if [[ "${FLYCRANE_WEB_OPT:-1}" == 1 && "${opt_version:-0}" =~ ^[0-9]+$ ]] &&
    ((opt_version >= 117)); then
    wasm-opt -Os --all-features "$dist/flycrane_bg.wasm" -o "$dist/flycrane_bg.wasm.opt" &&
        mv "$dist/flycrane_bg.wasm.opt" "$dist/flycrane_bg.wasm" ||
        echo "build-web: wasm-opt failed; the unoptimised .wasm is kept" >&2
elif [[ -n "$opt_version" ]]; then
    echo "build-web: wasm-opt $opt_version is too old for wasm-bindgen's output; not used" >&2
fi
cp web/index.html "$dist/"
ls -l "$dist" >&2
