//! Scene errors that name the file, the line and column, and the key.

use std::fmt;

/// A scene file that cannot be loaded, and where.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub struct SceneError {
    /// The scene file as the user named it (or `<built-in rescue>`).
    pub file: String,
    /// 1-based line and column of the offending key or value, where known.
    pub location: Option<(usize, usize)>,
    /// Dotted key path (`flycrane.cable_length`, `obstacles[2].radius`), where known.
    pub key: Option<String>,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file)?;
        if let Some((line, col)) = self.location {
            write!(f, ":{line}:{col}")?;
        }
        write!(f, ": ")?;
        if let Some(key) = &self.key {
            write!(f, "key `{}`: ", counted_from_one(key))?;
        }
        write!(f, "{}", self.message)
    }
}

/// `key` (a dotted path whose indices count from 0, as TOML's arrays do) as messages write
/// it: every index counted from 1, as a person counts a file's entries, so that
/// `obstacles[1]` is the first `[[obstacles]]` entry, as "obstacle 1" is in a collision.
pub fn counted_from_one(key: &str) -> String {
    let mut out = String::with_capacity(key.len());
    let mut rest = key;
    while let Some(open) = rest.find('[') {
        out.push_str(&rest[..=open]);
        rest = &rest[open + 1..];
        let close = rest.find(']').unwrap_or(rest.len());
        match rest[..close].parse::<usize>() {
            Ok(i) => out.push_str(&(i + 1).to_string()),
            Err(_) => out.push_str(&rest[..close]),
        }
        rest = &rest[close..];
    }
    out.push_str(rest);
    out
}

/// 1-based line and column of a byte offset in `text`.
pub fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(text.len());
    let before = text.get(..offset).unwrap_or(text);
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let col = before[line_start..].chars().count() + 1;
    (line, col)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_column_counts_from_one() {
        let t = "a = 1\nbb = 2\n";
        assert_eq!(line_column(t, 0), (1, 1));
        assert_eq!(line_column(t, 6), (2, 1));
        assert_eq!(line_column(t, 9), (2, 4));
        assert_eq!(line_column(t, 1000), (3, 1));
    }

    #[test]
    fn indices_in_keys_count_from_one() {
        assert_eq!(
            counted_from_one("obstacles[0].radius"),
            "obstacles[1].radius"
        );
        assert_eq!(
            counted_from_one("obstacles[11].half_extents[2]"),
            "obstacles[12].half_extents[3]"
        );
        assert_eq!(
            counted_from_one("flycrane.cable_length"),
            "flycrane.cable_length"
        );
        assert_eq!(counted_from_one("a[x]"), "a[x]");
    }

    #[test]
    fn display_names_file_line_and_key() {
        let e = SceneError {
            file: "s.toml".into(),
            location: Some((3, 5)),
            key: Some("flycrane.cable_length".into()),
            message: "must be positive".into(),
        };
        assert_eq!(
            e.to_string(),
            "s.toml:3:5: key `flycrane.cable_length`: must be positive"
        );
    }
}
