//! Scenes built into the binary: the Rescue scene is the default when no scene file is named.
//! Its mesh files are embedded too, so the binary needs nothing beside it.

use super::load::{AssetError, AssetSource, load_any_str, load_str};
use super::{Scene, SceneError, SceneFile};

/// The Rescue scene's text (`scenes/rescue.toml`).
pub const RESCUE_TOML: &str = include_str!("../../scenes/rescue.toml");

/// The embedded files the built-in scenes refer to, by the path the scene file uses.
const EMBEDDED: &[(&str, &str)] = &[
    (
        "../assets/footbridge.obj",
        include_str!("../../assets/footbridge.obj"),
    ),
    (
        "../assets/rubble.obj",
        include_str!("../../assets/rubble.obj"),
    ),
];

struct Embedded;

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
    load_str(RESCUE_TOML, "<built-in rescue>", Some("rescue"), &Embedded)
}

/// The scene used where none is named: the built-in Rescue scene, as the loader gives any
/// scene file.
pub fn default_scene() -> Result<SceneFile, SceneError> {
    load_any_str(RESCUE_TOML, "<built-in rescue>", Some("rescue"), &Embedded)
}
