//! Scenes built into the binary: the Rescue scene is the default when no scene file is named
//! (`kinds::default_scene` loads it as it loads any scene file). Its mesh files are embedded
//! too, so the binary needs nothing beside it. [`SCENES`] are the scenes the browser viewer
//! offers by name (it has no `scenes/` folder).

use super::load::{AssetError, AssetSource, load_str};
use super::{Scene, SceneError};

/// The Rescue scene's text (`scenes/rescue.toml`).
pub const RESCUE_TOML: &str = include_str!("../../../../scenes/rescue.toml");
/// The Rescue scene's name in errors, as a file's path would be.
pub const RESCUE_FILE: &str = "<built-in rescue>";

/// The scenes built in by name, with their text: the teaching cost maps and two FlyCrane
/// scenes (the files of the same names under `scenes/`).
pub const SCENES: &[(&str, &str)] = &[
    ("ridges", include_str!("../../../../scenes/ridges.toml")),
    (
        "narrow_valley",
        include_str!("../../../../scenes/narrow_valley.toml"),
    ),
    ("rescue", RESCUE_TOML),
    ("slot", include_str!("../../../../scenes/slot.toml")),
];

/// What to say of a name no built-in scene has: the names there are.
pub fn no_such_scene() -> String {
    let names: Vec<&str> = SCENES.iter().map(|(n, _)| *n).collect();
    format!(
        "no built-in scene of that name: one of {}",
        names.join(", ")
    )
}

/// The embedded files the built-in scenes refer to, by the path the scene file uses.
const EMBEDDED: &[(&str, &str)] = &[
    (
        "../assets/footbridge.obj",
        include_str!("../../../../assets/footbridge.obj"),
    ),
    (
        "../assets/rubble.obj",
        include_str!("../../../../assets/rubble.obj"),
    ),
];

/// The files embedded in the binary, as the built-in scenes name them.
pub struct Embedded;

impl AssetSource for Embedded {
    fn read(&self, relative: &str) -> Result<String, AssetError> {
        EMBEDDED
            .iter()
            .find(|(path, _)| *path == relative)
            .map(|(_, text)| text.to_string())
            .ok_or_else(|| AssetError {
                path: relative.to_string(),
                why: "it is not embedded in the binary".into(),
            })
    }
}

/// The built-in Rescue scene.
pub fn rescue() -> Result<Scene, SceneError> {
    load_str(RESCUE_TOML, RESCUE_FILE, Some("rescue"), &Embedded)
}
