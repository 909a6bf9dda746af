//! Scene text → validated [`Scene`]: every check of docs/scenes.md, each failure a
//! [`SceneError`] that names the file, the line and column, and the key. It also gives every
//! kind of scene what picking the kind needs: a scene file's text ([`read_scene_file`]), its
//! `kind` key ([`kind_keyword`]) and an error there ([`kind_error`]); the registry of kinds
//! (`kinds`, above this module) reads a file's `kind` with them and hands the text to that
//! kind's loader. The tables' checks are `super::tables`; where errors point,
//! `super::context`; where mesh and picture files come from, [`super::assets`].

pub use super::assets::{AssetError, AssetSource, DiskAssets};
pub(super) use super::context::{Ctx, toml_error};
pub(super) use super::tables::planner;

use super::Scene;
use super::error::SceneError;
use super::locate::Locator;
use super::raw::{RawKind, RawScene};
use super::tables::{body, bounds, config, crane};
use crate::model::CostKind;
use std::path::Path;

/// Loads the FlyCrane scene file at `path`; mesh files resolve relative to its folder. A
/// file of another kind is an error that says so (`flycrane::kinds::load_any_file` takes
/// every kind).
pub fn load_file(path: &Path) -> Result<Scene, SceneError> {
    let f = read_scene_file(path)?;
    load_str(&f.text, &f.file, f.stem.as_deref(), &f.assets)
}

/// A scene file as read from disk, before it is parsed.
pub struct SceneText {
    /// The file's text.
    pub text: String,
    /// Its name for errors (the path as given).
    pub file: String,
    /// Its stem, the scene's name where it has no `name`.
    pub stem: Option<String>,
    /// Its folder, where the files it names are read.
    pub assets: DiskAssets,
}

/// The text of the scene file at `path`, its name for errors, its stem and its folder.
pub fn read_scene_file(path: &Path) -> Result<SceneText, SceneError> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| SceneError {
        file: file.clone(),
        location: None,
        key: None,
        message: format!("cannot read the scene file: {e}"),
    })?;
    let dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
    let stem = path.file_stem().map(|s| s.to_string_lossy().into_owned());
    Ok(SceneText {
        text,
        file,
        stem,
        assets: DiskAssets { dir },
    })
}

/// Reads only the `kind` key (`None` where absent); a text that is not TOML fails here, with
/// its location, as it would in any kind's loader.
pub fn kind_keyword(text: &str, file: &str) -> Result<Option<String>, SceneError> {
    let ctx = Ctx {
        file,
        loc: Locator::new(text),
    };
    let raw: RawKind = toml::from_str(text).map_err(|e| toml_error(&ctx, text, &e))?;
    Ok(raw.kind)
}

/// An error at the `kind` key of `text` (at the file's start where it has none).
pub fn kind_error(text: &str, file: &str, message: impl Into<String>) -> SceneError {
    Ctx {
        file,
        loc: Locator::new(text),
    }
    .err("kind", message)
}

/// Loads a scene from its text; `file` names it in errors, `default_name` is used when the
/// scene has no `name`. Values that look like radians in keys in degrees
/// (`super::units`) are the scene's warnings, or, where it does not load, notes under the
/// error (they are often why).
pub fn load_str(
    text: &str,
    file: &str,
    default_name: Option<&str>,
    assets: &dyn AssetSource,
) -> Result<Scene, SceneError> {
    let ctx = Ctx {
        file,
        loc: Locator::new(text),
    };
    match kind_keyword(text, file)?.as_deref() {
        None | Some("flycrane") => {}
        Some(other) => {
            let what = if other == "costmap" {
                "a 2-D cost-map scene (kind = \"costmap\")".to_string()
            } else {
                format!("a kind = \"{other}\" scene")
            };
            return Err(ctx.err(
                "kind",
                format!(
                    "this is {what}, and only a FlyCrane scene is taken here \
                     (`flycrane::kinds::load_any_file` takes every kind)"
                ),
            ));
        }
    }
    let warnings = toml::from_str::<toml::Table>(text)
        .map(|t| super::units::warnings(&ctx, &t))
        .unwrap_or_default();
    match load_flycrane(&ctx, text, default_name, assets) {
        Ok(scene) => Ok(Scene { warnings, ..scene }),
        Err(mut e) => {
            for w in &warnings {
                e.message.push_str(&format!("\n  note: {w}"));
            }
            Err(e)
        }
    }
}

/// [`load_str`] past the kind check, without the warnings.
fn load_flycrane(
    ctx: &Ctx,
    text: &str,
    default_name: Option<&str>,
    assets: &dyn AssetSource,
) -> Result<Scene, SceneError> {
    let file = ctx.file;
    let raw: RawScene = toml::from_str(text).map_err(|e| toml_error(ctx, text, &e))?;
    let Some(raw_crane) = &raw.flycrane else {
        return Err(ctx.err("flycrane", "missing table [flycrane]"));
    };
    // Without [cost], the normalized cost: the paper's raw product is ~1e-8 for
    // quadrotor-sized cranes, where T_init = 1e-6 accepts every uphill move (docs/scenes.md).
    let cost_kind = match raw.cost.as_ref().and_then(|c| c.kind.as_deref()) {
        None => CostKind::Normalized,
        Some(k) => CostKind::from_name(k).ok_or_else(|| {
            ctx.err(
                "cost.kind",
                format!("unknown cost kind \"{k}\": expected \"paper\" or \"normalized\""),
            )
        })?,
    };
    let (crane, platform_side, robot_radius, cable_radius) = crane(ctx, raw_crane, cost_kind)?;
    let Some(raw_bounds) = &raw.bounds else {
        return Err(ctx.err("bounds", "missing table [bounds]"));
    };
    let bounds = bounds(ctx, raw_bounds)?;
    let start = config(ctx, "start", raw.start.as_ref(), &bounds)?;
    let goal = config(ctx, "goal", raw.goal.as_ref(), &bounds)?;
    let planner = planner(ctx, raw.planner.as_ref())?;
    let load = raw
        .load
        .as_ref()
        .map(|s| body(ctx, "load", s, assets))
        .transpose()?;
    let obstacles = raw
        .obstacles
        .iter()
        .flatten()
        .enumerate()
        .map(|(i, s)| body(ctx, &format!("obstacles[{i}]"), s, assets))
        .collect::<Result<Vec<_>, _>>()?;
    let dynamics =
        super::dynamics::dynamics(ctx, raw.dynamics.as_ref(), crane.params(), load.as_ref())?;
    Ok(Scene {
        name: raw
            .name
            .clone()
            .or_else(|| default_name.map(str::to_string))
            .unwrap_or_else(|| "scene".to_string()),
        description: raw.description.clone().unwrap_or_default(),
        source: file.to_string(),
        crane,
        robot_radius,
        cable_radius,
        platform_side,
        bounds,
        start,
        goal,
        planner,
        load,
        obstacles,
        dynamics,
        warnings: Vec::new(),
    })
}
