//! The kinds of scene, and the one place that dispatches on which kind a loaded scene is.
//!
//! A kind of scene is one module here implementing one trait, [`Kind`] (its [`Problem`] and
//! what the loader needs: its `kind = "..."` keyword, its scene type and loader, and how the
//! scene becomes the problem), plus one line in [`for_each_kind!`](crate::for_each_kind), the
//! one list of kinds. From that list the registry makes [`SceneFile`]
//! (a loaded file of any kind), [`load_any_str`] (the `kind` key picks the loader; absent,
//! the first kind listed), [`KEYWORDS`] and [`dispatch`]. Everything else is written once
//! over [`Kind`]: a subcommand is a [`Visit`] that [`dispatch`] hands the scene's problem to.
//! The layers above the core make their own dispatch from the same list (the program's
//! `views`, which adds each kind's frames and side panel). docs/architecture.md §4 says how to
//! add a kind.
//!
//! | module | the kind |
//! |---|---|
//! | [`flycrane`] | the paper's 9-D FlyCrane scene (`kind = "flycrane"`, or no `kind`) |
//! | [`costmap`] | a 2-D teaching cost map (`kind = "costmap"`) |

pub mod costmap;
pub mod flycrane;
mod registry;

pub use costmap::CostMapProblem;
pub use flycrane::FlyCraneProblem;

use crate::planner::parameters::Parameter;
use crate::planner::registration::{PlannerDef, PlannerInfo};
use crate::planner::{Params, Planner, StartError};
use crate::problem::{Problem, StateOf};
use crate::scene::load::AssetSource;
use crate::scene::{SceneError, builtin};
use registry::registry;
use std::path::Path;
use std::sync::Arc;

/// The one list of kinds of scene: calls the macro named `$callback` with one line
/// `Variant => Type` per kind, the first being the kind of a file without `kind`. Each `Type`
/// implements [`Kind`]; `Variant` names its [`SceneFile`] variant. The core makes its
/// registry from it; a layer above makes its own dispatch with a macro of its own (the
/// program's views, which add what a kind looks like).
#[macro_export]
macro_rules! for_each_kind {
    ($callback:ident) => {
        $callback! {
            FlyCrane => $crate::kinds::flycrane::FlyCraneProblem,
            CostMap => $crate::kinds::costmap::CostMapProblem,
        }
    };
}

crate::for_each_kind!(registry);

/// A planner made in the space of problem `P`, or why it cannot start.
pub type PlannerMade<P> = Result<Box<dyn Planner<Arc<<P as Problem>::Space>>>, StartError>;

/// How a kind of scene makes a planner picked at run time (an [`AnyPlanner`]) in its space:
/// implemented for every kind by the registry, from the list of kinds.
pub trait MakePlanner: Problem + Sized {
    /// `planner` in `space` from `start` to `goal`, with `params`, seeded.
    fn make_planner(
        planner: &dyn AnyPlanner,
        space: Arc<Self::Space>,
        start: StateOf<Self>,
        goal: StateOf<Self>,
        params: Params,
        seed: u64,
    ) -> PlannerMade<Self>;
}

/// A kind of scene: a [`Problem`] and what the loader needs of it. Implemented once per kind,
/// in its module; listed once in [`for_each_kind!`](crate::for_each_kind), which also makes
/// its [`MakePlanner`].
pub trait Kind: Problem + MakePlanner + Sized {
    /// The value of `kind` in its scene files (`kind = "costmap"`).
    const KEYWORD: &'static str;

    /// Its loaded, validated scene.
    type Scene: Clone + std::fmt::Debug;

    /// Loads its scene from a file's text: `file` names it in errors, `default_name` is the
    /// scene's name where it has none, files it names come from `assets`.
    fn load(
        text: &str,
        file: &str,
        default_name: Option<&str>,
        assets: &dyn AssetSource,
    ) -> Result<Self::Scene, SceneError>;

    /// The scene's name.
    fn scene_name(scene: &Self::Scene) -> &str;

    /// Where the scene came from (file or built-in name).
    fn scene_source(scene: &Self::Scene) -> &str;

    /// What loaded but looks wrong, to print (none by default).
    fn scene_warnings(_scene: &Self::Scene) -> &[SceneError] {
        &[]
    }

    /// The problem of `scene`; an error where the scene loaded but cannot become one.
    fn from_scene(scene: Self::Scene) -> Result<Self, KindError>;
}

/// What is done with a problem, whatever its kind: a subcommand, opening the viewer.
pub trait Visit {
    /// What it gives back.
    type Output;

    /// Does it on `problem`.
    fn visit<K: Kind>(self, problem: K) -> Self::Output;
}

/// A scene that loaded but cannot become a problem (a cost map whose landscape cannot be
/// built): `{source_name}: {what}: {error}`.
#[derive(Debug, thiserror::Error)]
#[error("{source_name}: {what}: {error}")]
pub struct KindError {
    /// The scene's source.
    pub source_name: String,
    /// What cannot be done, in words (`the cost map cannot be drawn`).
    pub what: &'static str,
    /// Why.
    pub error: Box<dyn std::error::Error + Send + Sync>,
}

impl KindError {
    /// `what` cannot be done with the scene from `source_name`, because of `error`.
    pub fn new(
        source_name: impl Into<String>,
        what: &'static str,
        error: impl std::error::Error + Send + Sync + 'static,
    ) -> Self {
        Self {
            source_name: source_name.into(),
            what,
            error: Box::new(error),
        }
    }
}

/// Loads the scene file at `path`, of any kind, by its `kind` ([`load_any_str`]); files it
/// names resolve relative to its folder.
pub fn load_any_file(path: &Path) -> Result<SceneFile, SceneError> {
    let f = crate::scene::load::read_scene_file(path)?;
    load_any_str(&f.text, &f.file, f.stem.as_deref(), &f.assets)
}

/// The scene used where none is named: the built-in Rescue scene, loaded as any scene file.
pub fn default_scene() -> Result<SceneFile, SceneError> {
    load_any_str(
        builtin::RESCUE_TOML,
        builtin::RESCUE_FILE,
        Some("rescue"),
        &builtin::Embedded,
    )
}

/// The built-in scene called `name` ([`builtin::SCENES`]), loaded as any scene file; where
/// there is none of that name, an error naming the ones there are.
pub fn builtin_scene(name: &str) -> Result<SceneFile, SceneError> {
    let Some((name, text)) = builtin::SCENES.iter().find(|(n, _)| *n == name) else {
        return Err(SceneError {
            file: name.to_string(),
            location: None,
            key: None,
            message: builtin::no_such_scene(),
        });
    };
    let file = format!("<built-in {name}>");
    load_any_str(text, &file, Some(name), &builtin::Embedded)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::load::DiskAssets;

    #[test]
    fn the_keywords_are_distinct_and_the_default_is_first() {
        let mut sorted = KEYWORDS.to_vec();
        sorted.sort_unstable();
        sorted.dedup();
        assert_eq!(sorted.len(), KEYWORDS.len(), "{KEYWORDS:?}");
        assert_eq!(KEYWORDS[0], FlyCraneProblem::KEYWORD);
    }

    #[test]
    fn an_unknown_kind_is_told_every_keyword() {
        let text = "name = \"x\"\nkind = \"crane\"\n";
        let e = load_any_str(
            text,
            "x.toml",
            None,
            &DiskAssets {
                dir: Default::default(),
            },
        )
        .unwrap_err();
        assert_eq!(e.key.as_deref(), Some("kind"));
        assert_eq!(e.location, Some((2, 8)));
        assert_eq!(
            e.message,
            "unknown scene kind \"crane\": expected \"flycrane\" or \"costmap\""
        );
    }

    #[test]
    fn the_default_scene_is_a_flycrane_scene() {
        let scene = default_scene().expect("the built-in scene loads");
        assert!(matches!(scene, SceneFile::FlyCrane(_)));
        assert_eq!(scene.keyword(), "flycrane");
        assert_eq!(scene.source(), builtin::RESCUE_FILE);
    }

    #[test]
    fn every_built_in_scene_loads_and_is_named_as_a_file() {
        for (name, _) in builtin::SCENES {
            let scene = builtin_scene(name).unwrap_or_else(|e| panic!("{name}: {e}"));
            assert_eq!(scene.source(), format!("<built-in {name}>"));
        }
        let Err(e) = builtin_scene("nowhere") else {
            panic!("a scene called nowhere")
        };
        assert_eq!(e.file, "nowhere");
        assert!(
            e.message
                .ends_with("one of ridges, narrow_valley, rescue, slot"),
            "{e}"
        );
    }
}
