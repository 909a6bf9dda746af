//! The `flycrane` program: the headless program of `flycrane-cli` (plan, bench, suite, fly,
//! check, inspect) with what draws added through its `Frontend`: `view` (the window, and
//! headless with `--render` a picture, with `--record` a film) and `fly --record`. [`main`]
//! is the program; `src/main.rs` only calls it, and so can a program of one's own after
//! registering its planners (`examples/rrt_connect.rs`).

mod fly_film;
mod picture;
mod record;
mod view;

use crate::views::TreeStyle;
use anyhow::Result;
use flycrane_cli::{FilmOptions, Frontend, TreeArg, ViewArgs};
use flycrane_core::flight::Schedule;
use flycrane_core::scene::Scene;
use std::path::Path;
use std::process::ExitCode;

/// The viewer and its pictures, as the headless program's [`Frontend`].
#[derive(Clone, Copy, Debug, Default)]
pub struct Pictures;

impl Frontend for Pictures {
    fn view(&self, args: &ViewArgs) -> Result<ExitCode> {
        view::view(args)
    }

    fn check_film(&self, out: &Path) -> Result<()> {
        use crate::recording::{Format, ffmpeg};
        let format = Format::of(out)?;
        crate::output::Output::check(out, "--record")?;
        if format == Format::Mp4 {
            ffmpeg::available()?;
        }
        Ok(())
    }

    fn film_flight(
        &self,
        scene: &Scene,
        schedule: &Schedule,
        out: &Path,
        options: &FilmOptions,
    ) -> Result<()> {
        fly_film::film(scene, schedule, out, options)
    }
}

/// The `flycrane` program: parses the command line and runs the subcommand; the exit code
/// says how it went (0 success, 1 no path within the limits, 2 bad input). A program that
/// adds planners of its own registers them first (`planners::register`), then calls this.
pub fn main() -> ExitCode {
    flycrane_cli::main_with(&Pictures)
}

/// How a picture draws the tree, from `--tree`.
fn tree_style(arg: TreeArg) -> TreeStyle {
    match arg {
        TreeArg::Auto => TreeStyle::Auto,
        TreeArg::Full => TreeStyle::Full,
        TreeArg::Faint => TreeStyle::Faint,
        TreeArg::Hidden => TreeStyle::Hidden,
    }
}
