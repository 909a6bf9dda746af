//! The kinds of scene, and the one place that dispatches on which kind a loaded scene is.
//! Everything else is written once over [`Problem`] (and, in the viewer, the side panel's
//! per-kind fields, [`ProblemUi`]): a subcommand is a [`Visit`] that [`dispatch`] hands the
//! scene's problem to. A kind of scene brings its scene file (under `scene`), its
//! [`Problem`] and its [`ProblemUi`], a `SceneFile` variant, and one line here
//! (docs/architecture.md lists every place).

pub mod costmap;
pub mod flycrane;

pub use costmap::CostMapProblem;
pub use flycrane::FlyCraneProblem;

use crate::app::ProblemUi;
use crate::problem::Problem;
use crate::scene::SceneFile;
use costmap::CostMapFrameError;

/// A kind of scene: a [`Problem`] the viewer can also show.
pub trait Kind: Problem + ProblemUi {}

impl<P: Problem + ProblemUi> Kind for P {}

/// What is done with a problem, whatever its kind: a subcommand, opening the viewer.
pub trait Visit {
    /// What it gives back.
    type Output;

    /// Does it on `problem`.
    fn visit<K: Kind>(self, problem: K) -> Self::Output;
}

/// A scene that loaded but cannot become a problem.
#[derive(Debug, thiserror::Error)]
pub enum KindError {
    /// The cost map's landscape cannot be built.
    #[error("{source_name}: the cost map cannot be drawn: {error}")]
    CostMap {
        /// The scene's source.
        source_name: String,
        /// Why.
        error: CostMapFrameError,
    },
}

/// Hands `scene`'s problem to `visit`: the one match on the kind of scene.
pub fn dispatch<V: Visit>(scene: SceneFile, visit: V) -> Result<V::Output, KindError> {
    Ok(match scene {
        SceneFile::FlyCrane(s) => visit.visit(FlyCraneProblem::new(s)),
        SceneFile::CostMap(s) => {
            let source_name = s.source.clone();
            let problem = CostMapProblem::new(s)
                .map_err(|error| KindError::CostMap { source_name, error })?;
            visit.visit(problem)
        }
    })
}
