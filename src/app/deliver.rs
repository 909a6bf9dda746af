//! Where the viewer's files go: a saved path or a screenshot is written whole to disk on the
//! desktop and offered as a download in the browser (whose page cannot write files). Either
//! way the caller gets the note the side panel shows.

use std::path::Path;

/// Why a file could not be delivered.
#[derive(Debug, thiserror::Error)]
pub enum DeliverError {
    /// The file could not be written (desktop).
    #[error(transparent)]
    Write(#[from] crate::output::OutputError),
    /// The browser refused the download; in words.
    #[error("{0}")]
    Browser(String),
}

/// Writes `bytes` to `file` (desktop) or offers them as a download named as `file` is
/// (browser, of `mime` type); the note on what happened, or why it could not.
pub fn deliver(file: &Path, bytes: &[u8], mime: &str) -> Result<String, DeliverError> {
    #[cfg(target_arch = "wasm32")]
    {
        download(file, bytes, mime)
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        let _ = mime;
        crate::output::write_whole(file, "save", bytes)?;
        Ok(format!("wrote {}", file.display()))
    }
}

/// The page's download of `bytes`: a blob behind a link clicked at once.
#[cfg(target_arch = "wasm32")]
fn download(file: &Path, bytes: &[u8], mime: &str) -> Result<String, DeliverError> {
    use wasm_bindgen::JsCast;
    let name = file
        .file_name()
        .map_or_else(|| "flycrane".into(), |n| n.to_string_lossy().into_owned());
    let js = |e: wasm_bindgen::JsValue| {
        DeliverError::Browser(format!("the browser refused the download of {name}: {e:?}"))
    };
    let parts = js_sys::Array::of1(&js_sys::Uint8Array::from(bytes));
    let options = web_sys::BlobPropertyBag::new();
    options.set_type(mime);
    let blob =
        web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options).map_err(js)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(js)?;
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or_else(|| DeliverError::Browser(format!("no page to download {name} from")))?;
    let link = document
        .create_element("a")
        .map_err(js)?
        .dyn_into::<web_sys::HtmlAnchorElement>()
        .map_err(|_| DeliverError::Browser(format!("no link to download {name} by")))?;
    link.set_href(&url);
    link.set_download(&name);
    link.click();
    web_sys::Url::revoke_object_url(&url).map_err(js)?;
    Ok(format!("downloaded {name} ({} bytes)", bytes.len()))
}
