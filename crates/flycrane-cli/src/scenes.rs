//! The scene a subcommand runs on: a file, or the built-in Rescue scene without one; its start
//! and goal checked; and the scene a path JSON records (`scene`, `scene_file`, `scene_hash`,
//! docs/design.md §Interface) checked against it, for `fly` and `view --path`.

use anyhow::{Context, Result, anyhow, bail};
use flycrane_core::kinds::{self, SceneFile, Visit};
use flycrane_core::planning::{PathFileError, RecordedScene, SceneCheck, SceneName};
use flycrane_core::problem::Problem;
use std::path::{Path, PathBuf};

/// An error naming what makes the problem's start or goal invalid, if either is, and the
/// command that says more (`flycrane check`, docs/usage.md).
pub fn ends_valid<P: Problem>(problem: &P) -> Result<()> {
    let [start, goal] = problem.ends();
    for (label, state) in [("start", start), ("goal", goal)] {
        let v = problem.verdict(&state);
        if !v.valid {
            bail!(
                "{}: the {label} configuration is invalid: {} ({})",
                problem.source(),
                v.violations.join("; "),
                check_hint(problem.source())
            );
        }
    }
    Ok(())
}

/// The command that checks the scene from `source` whole, in words.
fn check_hint(source: &str) -> String {
    if source.starts_with('<') {
        "`flycrane check` says more".to_string()
    } else {
        format!("`flycrane check {source}` says more")
    }
}

/// The scene at `path`, of either kind (the built-in Rescue scene without one).
pub fn load_any_scene(path: Option<&Path>) -> Result<SceneFile> {
    let scene = match path {
        Some(p) => kinds::load_any_file(p)?,
        None => kinds::default_scene().context("the built-in Rescue scene does not load")?,
    };
    for w in scene.warnings() {
        eprintln!("warning: {w}");
    }
    Ok(scene)
}

/// Hands the scene at `path` (the built-in one without) to `visit`, whatever its kind.
pub fn with_scene<V: Visit>(path: Option<&Path>, visit: V) -> Result<V::Output> {
    Ok(kinds::dispatch(load_any_scene(path)?, visit)?)
}

/// What `check` (`planning::check_scene` of the path JSON `file` against scene `here`) comes
/// to: a one-line note where the path records no scene, a warning where `--force` takes
/// another scene's path, and the refusal, naming both scenes and `--force`. `what` comes
/// before the file's name (`argument --path: `, or nothing).
pub fn path_scene_checked(
    check: Result<SceneCheck, PathFileError>,
    here: &SceneName,
    file: &Path,
    what: &str,
) -> Result<()> {
    let file = file.display();
    match check {
        Ok(SceneCheck::Same) => Ok(()),
        Ok(SceneCheck::Unrecorded) => {
            eprintln!(
                "note: {what}{file}: the path JSON records no scene_hash (it was written \
                 before it), so it cannot be checked against scene {here}"
            );
            Ok(())
        }
        Ok(SceneCheck::Forced(other)) => {
            eprintln!("warning: {what}{file}: {other}; used anyway (--force)");
            Ok(())
        }
        Err(PathFileError::OtherScene(other)) => Err(anyhow!(
            "{what}{file}: {other}; pass --force to use it on this scene anyway"
        )),
        Err(e) => Err(anyhow!("{what}{file}: {e}")),
    }
}

/// The scene file the path JSON at `path` names (`None`: a scene built into the binary, or
/// a path JSON from before `scene_file`): an error naming it where it cannot be read, with the
/// `command` line that names the scene instead.
pub fn named_scene(
    recorded: &RecordedScene,
    path: &Path,
    command: &str,
) -> Result<Option<PathBuf>> {
    let Some(file) = recorded.name().and_then(|s| s.file) else {
        return Ok(None);
    };
    if let Err(e) = std::fs::metadata(&file) {
        bail!(
            "{}: the path was planned on scene \"{}\" from {file}, which cannot be read ({e}); \
             name the scene: flycrane {command} SCENE {}",
            path.display(),
            recorded.scene.as_deref().unwrap_or_default(),
            path.display()
        );
    }
    Ok(Some(PathBuf::from(file)))
}

/// The scene `view` opens: SCENE where given, else the one `--path`'s JSON names, else the
/// built-in; an error naming `--path` where its file cannot be read or parsed.
pub fn view_scene(scene: Option<&Path>, path: Option<&Path>) -> Result<SceneFile> {
    if let (None, Some(path)) = (scene, path) {
        let text = std::fs::read_to_string(path)
            .map_err(|e| anyhow!("argument --path: cannot read {}: {e}", path.display()))?;
        let recorded = RecordedScene::of(&text)
            .map_err(|e| anyhow!("argument --path: {}: {e}", path.display()))?;
        let file = named_scene(&recorded, path, "view --path PATH.json")?;
        return load_any_scene(file.as_deref());
    }
    load_any_scene(scene)
}
