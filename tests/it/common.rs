//! The binary for the CLI tests and what they share (the model tests' cranes are the core's:
//! crates/flycrane-core/tests/it/common.rs).
#![allow(dead_code)]

use assert_cmd::Command;
use std::path::Path;

/// The crate's root folder.
pub fn manifest_dir() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// `flycrane ARGS`, run from the crate's root, to its end.
pub fn run(args: &[&str]) -> std::process::Output {
    flycrane().args(args).output().expect("flycrane runs")
}

/// Output bytes as text.
pub fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// A finished command's exit code, stdout and stderr, for assertion messages.
pub fn describe(out: &std::process::Output) -> String {
    format!(
        "status {:?}\nstdout: {}\nstderr: {}",
        out.status.code(),
        text(&out.stdout),
        text(&out.stderr)
    )
}

/// The test running now, as libtest names it (its thread's name).
fn current_test() -> String {
    std::thread::current()
        .name()
        .unwrap_or("this test")
        .to_owned()
}

/// Where a test's system dependency (`what`) is missing: a failure if the environment
/// variable `require` is `1` (CI sets it), else one line on standard error naming the
/// package(s) to `install`, and the test returns early.
pub fn skip_unless_required(require: &str, what: &str, install: &str) {
    let test = current_test();
    assert!(
        std::env::var(require).as_deref() != Ok("1"),
        "{test}: {require}=1 but {what} (install {install})"
    );
    eprintln!("skipped: {test}: {what} (install {install})");
}

/// A headless renderer on a graphics adapter for a test that draws, in this process or
/// through the binary (`--render`, `--record`, the window); `None`, with one line saying what
/// to install, where there is no adapter, unless `FLYCRANE_REQUIRE_GPU=1` (CI), where it fails.
/// An adapter that will not draw fails either way; wgpu's fallback to GL counts as none.
pub fn gpu_or_skip() -> Option<flycrane::render::Headless> {
    use flycrane::render::{Headless, RenderError};
    let missing = match Headless::new() {
        // Without a Vulkan driver wgpu falls back to Mesa's GL (llvmpipe), whose pictures
        // are not the goldens' (lavapipe's); GL runs only where `WGPU_BACKEND` asks for it.
        Ok(h)
            if h.gpu.adapter.get_info().backend == wgpu::Backend::Gl
                && std::env::var_os("WGPU_BACKEND").is_none() =>
        {
            format!("no Vulkan adapter, only GL: {}", h.gpu.describe())
        }
        Ok(h) => return Some(h),
        Err(RenderError::NoAdapter(why)) => format!("no GPU adapter ({why})"),
        // An adapter that cannot draw is a failure, not a missing package.
        Err(e) => panic!("the graphics adapter cannot draw: {e}"),
    };
    skip_unless_required(
        "FLYCRANE_REQUIRE_GPU",
        &missing,
        "mesa-vulkan-drivers libvulkan1 for lavapipe",
    );
    None
}

/// The `flycrane` binary, run from the crate's root.
pub fn flycrane() -> Command {
    let mut cmd = Command::cargo_bin("flycrane").expect("the flycrane binary is built");
    cmd.current_dir(manifest_dir());
    cmd
}
