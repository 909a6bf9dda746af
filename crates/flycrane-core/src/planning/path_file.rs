//! A path JSON read back (`fly`, `view --path`): its waypoints as states, and the scene it
//! records (`scene`, `scene_file`, `scene_hash`, docs/design.md §Interface) checked against
//! the scene at hand, so that a path planned on one scene is not flown on another.

use crate::problem::{Problem, StateOf};
use std::fmt;

/// A path JSON that cannot be played back.
#[derive(Debug, thiserror::Error)]
pub enum PathFileError {
    /// Not JSON, or not the path JSON of this kind of scene.
    #[error("not a path JSON of this kind of scene: {0}")]
    Json(#[from] serde_json::Error),
    /// Fewer than two waypoints.
    #[error("it holds {0} waypoint(s); a path needs at least 2")]
    TooShort(usize),
    /// Planned on another scene (its fingerprint differs).
    #[error("{0}")]
    OtherScene(Box<OtherScene>),
}

/// The waypoints of a path JSON, as written by `plan --out` or the viewer.
#[derive(Debug, serde::Deserialize)]
struct PathFile<W> {
    waypoints: Vec<W>,
}

/// The path a path JSON `text` holds, as states of `problem`.
pub fn read_path<P: Problem>(problem: &P, text: &str) -> Result<Vec<StateOf<P>>, PathFileError> {
    let file: PathFile<P::Waypoint> = serde_json::from_str(text)?;
    if file.waypoints.len() < 2 {
        return Err(PathFileError::TooShort(file.waypoints.len()));
    }
    Ok(file.waypoints.iter().map(|w| problem.state_of(w)).collect())
}

/// A scene as a path JSON and the messages name it: its name and its file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SceneName {
    /// `scene`.
    pub name: String,
    /// `scene_file`: the file as given; `None` for a scene built into the binary.
    pub file: Option<String>,
}

impl SceneName {
    /// `problem`'s.
    pub fn of<P: Problem>(problem: &P) -> Self {
        Self {
            name: problem.name().to_string(),
            file: problem.file().map(str::to_string),
        }
    }
}

impl fmt::Display for SceneName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.file {
            Some(file) => write!(f, "\"{}\" ({file})", self.name),
            None => write!(f, "\"{}\" (built in)", self.name),
        }
    }
}

/// The scene keys of a path JSON, as recorded: all absent in one written before them.
#[derive(Clone, Debug, Default, PartialEq, Eq, serde::Deserialize)]
pub struct RecordedScene {
    /// `scene`.
    #[serde(default)]
    pub scene: Option<String>,
    /// `scene_file` (`null` for a built-in scene).
    #[serde(default)]
    pub scene_file: Option<String>,
    /// `scene_hash`.
    #[serde(default)]
    pub scene_hash: Option<String>,
}

impl RecordedScene {
    /// The scene keys of the path JSON `text`.
    pub fn of(text: &str) -> Result<Self, PathFileError> {
        Ok(serde_json::from_str(text)?)
    }

    /// Whether the path JSON records its scene (it was written with `scene_hash`).
    pub fn is_recorded(&self) -> bool {
        self.scene_hash.is_some()
    }

    /// The scene it names, where it records one.
    pub fn name(&self) -> Option<SceneName> {
        self.is_recorded().then(|| SceneName {
            name: self.scene.clone().unwrap_or_default(),
            file: self.scene_file.clone(),
        })
    }
}

/// A path planned on one scene, read with another.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OtherScene {
    /// The scene the path JSON names.
    pub planned_on: SceneName,
    /// Its fingerprint, as recorded.
    pub planned_hash: String,
    /// The scene at hand.
    pub here: SceneName,
    /// Its fingerprint.
    pub here_hash: String,
}

impl fmt::Display for OtherScene {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "the path was planned on scene {}, not on scene {}: their model, bounds or \
             obstacles differ (scene_hash {} against {})",
            self.planned_on, self.here, self.planned_hash, self.here_hash
        )
    }
}

/// How a path JSON's scene compares with the scene at hand.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SceneCheck {
    /// The same model, bounds and obstacles.
    Same,
    /// The path JSON records no scene hash (written before it), so it cannot be checked.
    Unrecorded,
    /// Another scene, taken anyway (forced).
    Forced(OtherScene),
}

/// How the scene a path JSON `text` records compares with `problem`'s: an error
/// ([`PathFileError::OtherScene`]) where its hash differs, unless `force`.
pub fn check_scene<P: Problem>(
    problem: &P,
    text: &str,
    force: bool,
) -> Result<SceneCheck, PathFileError> {
    let recorded = RecordedScene::of(text)?;
    let (Some(planned_on), Some(hash)) = (recorded.name(), recorded.scene_hash) else {
        return Ok(SceneCheck::Unrecorded);
    };
    if hash == problem.fingerprint() {
        return Ok(SceneCheck::Same);
    }
    let other = OtherScene {
        planned_on,
        planned_hash: hash,
        here: SceneName::of(problem),
        here_hash: problem.fingerprint().to_string(),
    };
    if force {
        Ok(SceneCheck::Forced(other))
    } else {
        Err(PathFileError::OtherScene(Box::new(other)))
    }
}
