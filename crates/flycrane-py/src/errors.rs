//! The bindings' edge for errors: a scene that cannot load raises [`SceneError`] (a
//! `ValueError`) with the CLI's message and the place as attributes; a bad argument raises
//! `ValueError` naming it, an unknown name with the nearest known one.

use flycrane_core::scene::SceneError as CoreSceneError;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

pyo3::create_exception!(
    flycrane,
    SceneError,
    PyValueError,
    "A scene that cannot be loaded. str(e) is flycrane's own message (file:line:column: key: \
     what is wrong); the attributes file, line, column and key locate it (None where unknown)."
);

/// `e` as a Python `SceneError` with its attributes set.
pub fn scene_error(py: Python<'_>, e: &CoreSceneError) -> PyErr {
    let err = SceneError::new_err(e.to_string());
    let value = err.value(py);
    let (line, column) = e.location.unzip();
    let attributes = (|| -> PyResult<()> {
        value.setattr("file", &e.file)?;
        value.setattr("line", line)?;
        value.setattr("column", column)?;
        value.setattr("key", e.key.as_deref())?;
        Ok(())
    })();
    match attributes {
        Ok(()) => err,
        Err(other) => other,
    }
}

/// A `ValueError` saying `what`.
pub fn value_error(what: impl Into<String>) -> PyErr {
    PyValueError::new_err(what.into())
}

/// `name`, unknown among `known` (`what` says of what): a `ValueError` naming the nearest
/// known name and listing them all.
pub fn unknown(what: &str, name: &str, known: &[&str]) -> PyErr {
    let lower = name.to_lowercase();
    // A near name is a typo of it (a third of its letters at most) or one it begins: `start`
    // is no typo of `step`, `temperature` begins `temperature_rate`.
    let nearest = known
        .iter()
        .map(|k| (strsim::damerau_levenshtein(&lower, k), *k))
        .filter(|&(d, k)| d <= lower.len() / 3 + 1 || (lower.len() >= 4 && k.starts_with(&lower)))
        .min();
    let hint = match (lower.as_str(), nearest) {
        ("start" | "goal", _) => format!(
            ": the {lower} is the scene's (its [{lower}] table; Scene.from_toml takes an edited text)"
        ),
        (_, Some((_, k))) => format!(": did you mean `{k}`?"),
        _ => String::new(),
    };
    value_error(format!(
        "unknown {what} `{name}`{hint} (known: {})",
        known.join(", ")
    ))
}
