//! What draws, seen from the headless program: the [`Frontend`] that runs `view` (the
//! window, `--render`, `--record`) and `fly --record`. The headless program's own
//! ([`Headless`]) refuses them, naming the program that has them; the `flycrane` program's
//! runs its viewer and renderer. The program decides which it links, so that a planner
//! project on this crate builds no GPU, window or GUI crate.

use crate::{FilmOptions, ViewArgs};
use anyhow::{Result, bail};
use flycrane_core::flight::Schedule;
use flycrane_core::scene::Scene;
use std::path::Path;
use std::process::ExitCode;

/// What a program adds to the headless one to draw.
pub trait Frontend: Sync {
    /// `flycrane view`: the window, or with `--render`/`--record` a picture or a film.
    fn view(&self, args: &ViewArgs) -> Result<ExitCode>;

    /// Checks `fly --record OUT` before the flight is scheduled (the format, that `out` can
    /// be written, the encoder), so that a bad film fails at once and creates nothing.
    fn check_film(&self, out: &Path) -> Result<()>;

    /// Films the flight `schedule` of `scene` into `out` (checked beforehand).
    fn film_flight(
        &self,
        scene: &Scene,
        schedule: &Schedule,
        out: &Path,
        options: &FilmOptions,
    ) -> Result<()>;
}

/// The headless program's frontend: refuses what draws (exit 2), naming the program that
/// draws it.
#[derive(Clone, Copy, Debug, Default)]
pub struct Headless;

/// Why the headless program does not draw.
const NO_VIEWER: &str = "this program is built without the viewer and the renderer (on \
flycrane-cli alone, headless); the `flycrane` program has them (a planner project depends on \
the `flycrane` package for them, docs/architecture.md §5)";

impl Frontend for Headless {
    fn view(&self, args: &ViewArgs) -> Result<ExitCode> {
        let what = if args.render.is_some() {
            "view --render"
        } else if args.record.is_some() {
            "view --record"
        } else {
            "view (the window)"
        };
        bail!("{what}: {NO_VIEWER}")
    }

    fn check_film(&self, _out: &Path) -> Result<()> {
        bail!("argument --record: {NO_VIEWER}")
    }

    fn film_flight(&self, _: &Scene, _: &Schedule, _: &Path, _: &FilmOptions) -> Result<()> {
        bail!("argument --record: {NO_VIEWER}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    /// `view`'s flags as the command line parses them.
    fn view_args(line: &[&str]) -> ViewArgs {
        match crate::Cli::try_parse_from(line) {
            Ok(crate::Cli {
                command: Some(crate::Command::View(args)),
                ..
            }) => args,
            Ok(crate::Cli { view, .. }) => view,
            Err(e) => panic!("{line:?}: {e}"),
        }
    }

    #[test]
    fn the_headless_frontend_refuses_what_draws_naming_the_program() {
        for (line, what) in [
            (
                &["flycrane", "view", "--render", "x.png"][..],
                "view --render",
            ),
            (&["flycrane", "--record", "x.gif"][..], "view --record"),
            (&["flycrane", "view"][..], "view (the window)"),
        ] {
            let e = Headless
                .view(&view_args(line))
                .expect_err("the headless program draws nothing")
                .to_string();
            assert!(e.starts_with(what), "{line:?}: {e}");
            assert!(e.contains("the `flycrane` program"), "{e}");
        }
        let e = Headless
            .check_film(Path::new("flight.gif"))
            .expect_err("nor films a flight")
            .to_string();
        assert!(e.starts_with("argument --record"), "{e}");
    }
}
