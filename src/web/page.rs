//! The page's side of the browser viewer: the entry point (the demo in the address, the
//! viewer opened in `#flycrane-canvas`), scene files handed over by the page's file picker
//! or a drop ([`open_scene`]), and, after every frame, the viewer's status and the UI's
//! widgets written as JSON into `#flycrane-status` and `#flycrane-widgets` (what the
//! browser test reads; docs/web.md).

use super::query::{self, Demo};
use crate::app::window::{self, FrameHook, Widget, WindowOptions};
use crate::app::{Viewer, ViewerUi};
use crate::kinds;
use crate::render::Gpu;
use crate::scene::assets::{AssetError, AssetSource};
use std::cell::RefCell;
use wasm_bindgen::prelude::*;

thread_local! {
    /// Scene files the page handed over, (file name, text), not yet opened.
    static INBOX: RefCell<Vec<(String, String)>> = const { RefCell::new(Vec::new()) };
}

/// Opens a scene file the user picked or dropped on the page (its name and its text), at
/// the next frame; errors show in the scene picker, as on the desktop.
#[wasm_bindgen]
pub fn open_scene(name: String, text: String) {
    INBOX.with(|inbox| inbox.borrow_mut().push((name, text)));
}

/// The page's entry point: the viewer on the address's demo, in the page's canvas.
#[wasm_bindgen(start)]
pub fn start() {
    std::panic::set_hook(Box::new(|info| {
        console_error(&format!("flycrane panicked: {info}"))
    }));
    let search = web_sys::window()
        .and_then(|w| w.location().search().ok())
        .unwrap_or_default();
    let (demo, mut error) = match query::parse(&search) {
        Ok(demo) => (demo, None),
        Err(e) => (Demo::default(), Some(e.to_string())),
    };
    let viewer = match super::open_demo(&demo) {
        Ok(v) => v,
        Err(e) => {
            error = Some(e.to_string());
            match super::open_demo(&Demo::default()) {
                Ok(v) => v,
                Err(e) => return console_error(&format!("flycrane: {e}")),
            }
        }
    };
    if let Some(e) = &error {
        console_error(&format!("flycrane: {e}; showing the default demo"));
    }
    let options = WindowOptions {
        size: [1280, 800],
        run: demo.run,
        ..WindowOptions::default()
    };
    let hook = Page {
        error,
        first_frame_ms: None,
        planner_first: Some(demo.planner_first),
        adapter: String::new(),
    };
    // WebGPU's adapter and device are promises: the window opens once they are settled.
    wasm_bindgen_futures::spawn_local(async move {
        let gpu = if demo.webgpu {
            browser_webgpu().await
        } else {
            None
        };
        if let Err(e) = window::spawn(viewer, options, Box::new(hook), gpu) {
            console_error(&format!("flycrane: {e}"));
        }
    });
}

/// The browser's WebGPU, or `None` (said on the console) where it has none to give.
async fn browser_webgpu() -> Option<Gpu> {
    match Gpu::browser_webgpu().await {
        Ok(gpu) => Some(gpu),
        Err(e) => {
            let why = format!("flycrane: no WebGPU ({e}); drawing through WebGL2");
            web_sys::console::log_1(&JsValue::from_str(&why));
            None
        }
    }
}

fn console_error(message: &str) {
    web_sys::console::error_1(&JsValue::from_str(message));
}

/// What the page does around each frame.
struct Page {
    /// Why the address's demo could not be shown.
    error: Option<String>,
    /// When the first frame was presented, ms after the page began to load.
    first_frame_ms: Option<f64>,
    /// The address's "planner first", until the first frame applies it.
    planner_first: Option<bool>,
    /// The adapter drawing the page, in words (its backend: `BrowserWebGpu` or `Gl`).
    adapter: String,
}

/// A scene file from the user's disk names no other file the browser could read.
struct NoFiles;

impl AssetSource for NoFiles {
    fn read(&self, relative: &str) -> Result<String, AssetError> {
        Err(AssetError {
            path: relative.to_string(),
            why: "the browser viewer reads only the scene file itself (open a scene \
                  without mesh or picture files, or run the desktop viewer)"
                .into(),
        })
    }
}

fn document() -> Option<web_sys::Document> {
    web_sys::window()?.document()
}

fn set_text(id: &str, text: &str) {
    if let Some(e) = document().and_then(|d| d.get_element_by_id(id)) {
        e.set_text_content(Some(text));
    }
}

fn now_ms() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map_or(0.0, |p| p.now())
}

impl FrameHook for Page {
    fn opened(&mut self, adapter: &str) {
        adapter.clone_into(&mut self.adapter);
    }

    fn before_frame(&mut self, viewer: &mut Viewer, ui: &mut ViewerUi) {
        if let Some(on) = self.planner_first.take() {
            // The first frame: the address's settings, and why it could not all be used,
            // shown where a scene's errors are.
            ui.view.planner_first = on;
            ui.scene.error.clone_from(&self.error);
        }
        let handed = INBOX.with(|inbox| std::mem::take(&mut *inbox.borrow_mut()));
        for (name, text) in handed {
            let stem = name.trim_end_matches(".toml").to_string();
            ui.open_scene(
                viewer,
                kinds::load_any_str(&text, &name, Some(&stem), &NoFiles),
            );
        }
        if std::mem::take(&mut ui.scene.pick_file) {
            let input = document().and_then(|d| d.get_element_by_id("flycrane-open"));
            if let Some(input) = input.and_then(|e| e.dyn_into::<web_sys::HtmlElement>().ok()) {
                input.click();
            }
        }
    }

    fn after_frame(&mut self, viewer: &Viewer, ui: &mut ViewerUi, frames: u64, widgets: &[Widget]) {
        if frames >= 1 && self.first_frame_ms.is_none() {
            self.first_frame_ms = Some(now_ms());
        }
        let mut status = viewer.open().summary();
        if let Some(map) = status.as_object_mut() {
            map.insert("frame".into(), frames.into());
            map.insert("first_frame_ms".into(), self.first_frame_ms.into());
            map.insert("fps".into(), ui.view.frames_per_s.into());
            map.insert("adapter".into(), self.adapter.clone().into());
            let error = self.error.clone().or_else(|| ui.scene.error.clone());
            map.insert("error".into(), error.into());
        }
        set_text("flycrane-status", &status.to_string());
        let widgets = serde_json::to_string(widgets).unwrap_or_default();
        set_text("flycrane-widgets", &widgets);
    }
}
