//! The file being loaded, for errors: its name and its spanned document, so that every
//! check made after parsing names the file, the line and column, and the key; toml's own
//! parse errors placed the same way.

use super::error::{SceneError, line_column};
use super::locate::{Locator, parse_path};
use super::raw::OneOrMany;

/// A toml parse error as a [`SceneError`] at its place, naming the key there.
pub(super) fn toml_error(ctx: &Ctx, text: &str, e: &toml::de::Error) -> SceneError {
    let start = e.span().map(|s| s.start);
    SceneError {
        file: ctx.file.to_string(),
        location: Some(start.map_or((1, 1), |s| line_column(text, s))),
        key: start.and_then(|s| ctx.loc.key_at(s).or_else(|| key_on_line(text, s))),
        message: e.message().trim().to_string(),
    }
}

/// The `key` of a `key = value` line at byte `offset`, for errors toml reports before a
/// document exists (a duplicate key, say).
fn key_on_line(text: &str, offset: usize) -> Option<String> {
    let start = text.get(..offset)?.rfind('\n').map_or(0, |i| i + 1);
    let line = text[start..].lines().next()?;
    let (key, _) = line.split_once('=')?;
    let key = key.trim().trim_matches('"');
    (!key.is_empty()
        && key
            .chars()
            .all(|c| c.is_alphanumeric() || "_-.".contains(c)))
    .then(|| key.to_string())
}

/// The file being loaded: its name and its spanned document, for errors.
pub(super) struct Ctx<'a> {
    pub(super) file: &'a str,
    pub(super) loc: Locator<'a>,
}

impl Ctx<'_> {
    pub(super) fn err(&self, key: &str, message: impl Into<String>) -> SceneError {
        SceneError {
            file: self.file.to_string(),
            // A key with no place in the file (a missing table) points at the file's start.
            location: Some(self.loc.find(&parse_path(key)).unwrap_or((1, 1))),
            key: Some(key.to_string()),
            message: message.into(),
        }
    }

    pub(super) fn finite(&self, key: &str, v: f64) -> Result<f64, SceneError> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(self.err(key, format!("must be a finite number, got {v}")))
        }
    }

    pub(super) fn positive(&self, key: &str, v: f64) -> Result<f64, SceneError> {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(self.err(key, format!("must be positive, got {v}")))
        }
    }

    pub(super) fn array<const N: usize>(
        &self,
        key: &str,
        v: &[f64],
    ) -> Result<[f64; N], SceneError> {
        if v.len() != N {
            return Err(self.err(key, format!("needs exactly {N} numbers, got {}", v.len())));
        }
        let mut out = [0.0; N];
        for (k, (o, &x)) in out.iter_mut().zip(v).enumerate() {
            *o = self.finite(&format!("{key}[{k}]"), x)?;
        }
        Ok(out)
    }

    pub(super) fn one_or_many<const N: usize>(
        &self,
        key: &str,
        v: Option<&OneOrMany>,
    ) -> Result<[f64; N], SceneError> {
        match v {
            None => Err(self.err(key, "missing (one number, or a list of one number each)")),
            Some(OneOrMany::One(x)) => Ok([self.finite(key, *x)?; N]),
            Some(OneOrMany::Many(list)) => {
                if list.len() == 1 {
                    Ok([self.finite(key, list[0])?; N])
                } else {
                    self.array::<N>(key, list)
                }
            }
        }
    }

    pub(super) fn required<'v, T>(&self, key: &str, v: Option<&'v T>) -> Result<&'v T, SceneError> {
        v.ok_or_else(|| self.err(key, "missing"))
    }
}
