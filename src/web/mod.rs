//! The teaching viewer in the browser (docs/web.md): the same viewer, panels and renderer as
//! the desktop, compiled for `wasm32-unknown-unknown` and drawn through wgpu's WebGL2
//! backend. The planner runs on the page's thread, a batch of a few milliseconds a frame
//! ([`crate::planner::worker::Worker::inline`]).
//!
//! | module | owns |
//! |---|---|
//! | [`query`] | the demo the page's address names (scene, planner, seed, parameters) |
//! | `page` | (browser only) the entry point, scenes opened from the user's disk, and the status and widgets mirrored into the page for its tests |

pub mod query;

#[cfg(target_arch = "wasm32")]
mod page;

use crate::app::{Viewer, ViewerError};
use crate::kinds;
use query::Demo;

/// The viewer on the demo `demo` names, paused (the page starts it where `demo.run`).
pub fn open_demo(demo: &Demo) -> Result<Viewer, ViewerError> {
    let scene = kinds::builtin_scene(&demo.scene)?;
    let mut error = None;
    let mut viewer = Viewer::for_scene_with(scene, demo.planner, demo.seed, |mut s| {
        for (name, v) in &demo.parameters {
            if let Err(e) = s.set(name, *v) {
                error.get_or_insert(e);
            }
        }
        s
    })?;
    if let Some(e) = error {
        return Err(ViewerError::Parameter(e));
    }
    if let Some(versus) = demo.versus {
        viewer.set_versus(versus)?;
        viewer.set_compare(true)?;
    }
    viewer.open_mut().set_tracing(demo.trace);
    Ok(viewer)
}
