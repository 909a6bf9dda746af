//! The problem suite (docs/suite.md): seeded generators for families of problems, each
//! problem written out as a scene file, and the suite's manifest (`suite.json`), which
//! `bench --suite` reads to group its runs by family.
//!
//! | module | owns |
//! |---|---|
//! | [`families`] | the [`Family`] trait and one module per family, each with its table of numbers |
//! | [`spec`] | what a family draws: a scene as plain data, rounded as its file holds it |
//! | `draw` | the shared random draws (uniform numbers from ChaCha8's raw output, spread points) |
//! | `emit` | a drawn scene → its scene file's text |
//! | `check` | whether a scene file's start and goal are valid, judged as `flycrane check` does |
//! | [`generate`] | a problem's seed, its draw, check and redraw; a whole suite, as texts |
//! | `write` | the suite's folder: problem files, `suite.json`, `verify.json` (the only I/O) |
//! | [`verify`](mod@verify) | T-RRT on every problem with a time limit, reporting the unsolved |
//! | `manifest` | `suite.json`'s format |

pub(crate) mod check;
pub(crate) mod draw;
pub(crate) mod emit;
pub mod families;
pub mod generate;
pub(crate) mod manifest;
pub mod spec;
pub mod verify;
pub(crate) mod write;

pub use families::{FAMILIES, Family};
pub use generate::{GeneratedProblem, families_named, generate_problem, generate_suite};
pub use manifest::{MANIFEST_FILE, Manifest, ManifestError, SuiteProblem};
pub use verify::{VERIFY_FILE, VerifyEntry, VerifyReport, verify};
pub use write::{write_suite, write_verify};

use std::path::PathBuf;

/// What generating or writing a suite can fail on.
#[derive(Debug, thiserror::Error)]
pub enum SuiteError {
    /// A family name no family has.
    #[error("unknown family \"{name}\": the families are {known} (or all)")]
    UnknownFamily {
        /// As given.
        name: String,
        /// Every family's name, comma-separated.
        known: String,
    },
    /// A size outside `[0, 1]`.
    #[error("size {0} is outside [0, 1] (0 loosest, 1 tightest)")]
    Size(f64),
    /// A family drew no valid problem in its attempts.
    #[error(
        "family {family}, problem {index}: no valid start and goal in {attempts} draws; the last: {why}"
    )]
    NoValidProblem {
        /// The family.
        family: String,
        /// The problem's index.
        index: usize,
        /// Draws made.
        attempts: usize,
        /// Why the last draw was invalid.
        why: String,
    },
    /// The suite's folder holds something already.
    #[error("{} is not empty", dir.display())]
    NotEmpty {
        /// The folder.
        dir: PathBuf,
    },
    /// The suite's folder is a file.
    #[error("{} is not a folder", dir.display())]
    NotAFolder {
        /// The path.
        dir: PathBuf,
    },
    /// A file or folder that cannot be written.
    #[error("{}: {source}", path.display())]
    Io {
        /// Its path.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// The check's worker threads did not start.
    #[error("cannot start {threads} worker threads: {why}")]
    Threads {
        /// How many were asked for.
        threads: usize,
        /// Why not.
        why: String,
    },
    /// A problem the check could not plan on (never for a generated one).
    #[error("{file}: cannot plan: {why}")]
    Verify {
        /// Its file.
        file: String,
        /// Why.
        why: String,
    },
}
