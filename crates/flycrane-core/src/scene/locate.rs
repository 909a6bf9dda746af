//! Finds where a key or value sits in the scene text, so that a check made after parsing can
//! still point at a line: a dotted path (`flycrane.cable_length`, `obstacles[2].radius`) is
//! looked up in toml's spanned document.

use super::error::line_column;
use toml::de::{DeTable, DeValue};

/// One step of a key path.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Seg<'a> {
    /// A table key.
    Key(&'a str),
    /// An array index (0-based).
    Index(usize),
}

/// The spanned document of one scene text.
pub struct Locator<'t> {
    text: &'t str,
    root: Option<DeValue<'t>>,
}

impl<'t> Locator<'t> {
    /// Parses `text` for spans; a text that does not parse locates nothing.
    pub fn new(text: &'t str) -> Self {
        let root = DeTable::parse(text)
            .ok()
            .map(|t| DeValue::Table(t.into_inner()));
        Self { text, root }
    }

    /// The dotted key path of the innermost key or value that contains byte `offset`
    /// (`obstacles[0].translation`), if any. Table headers span only their header line, so
    /// every entry is searched and the narrowest match wins.
    pub fn key_at(&self, offset: usize) -> Option<String> {
        fn contains(r: &std::ops::Range<usize>, offset: usize) -> bool {
            r.start <= offset && offset < r.end.max(r.start + 1)
        }
        fn consider(
            best: &mut Option<(String, usize)>,
            path: String,
            r: &std::ops::Range<usize>,
            offset: usize,
        ) {
            if contains(r, offset) && best.as_ref().is_none_or(|(_, len)| r.len() <= *len) {
                *best = Some((path, r.len()));
            }
        }
        fn walk(v: &DeValue<'_>, prefix: &str, offset: usize, best: &mut Option<(String, usize)>) {
            match v {
                DeValue::Table(t) => {
                    for (k, val) in t.iter() {
                        let path = if prefix.is_empty() {
                            k.get_ref().to_string()
                        } else {
                            format!("{prefix}.{}", k.get_ref())
                        };
                        consider(best, path.clone(), &k.span(), offset);
                        consider(best, path.clone(), &val.span(), offset);
                        walk(val.get_ref(), &path, offset, best);
                    }
                }
                DeValue::Array(a) => {
                    for (i, item) in a.into_iter().enumerate() {
                        let path = format!("{prefix}[{i}]");
                        consider(best, path.clone(), &item.span(), offset);
                        walk(item.get_ref(), &path, offset, best);
                    }
                }
                _ => {}
            }
        }
        let mut best = None;
        walk(self.root.as_ref()?, "", offset, &mut best);
        best.map(|(path, _)| path)
    }

    /// 1-based line and column of the value at `path`, or of its nearest existing ancestor.
    pub fn find(&self, path: &[Seg]) -> Option<(usize, usize)> {
        let mut node = self.root.as_ref()?;
        let mut best: Option<std::ops::Range<usize>> = None;
        for seg in path {
            let next = match *seg {
                Seg::Key(k) => node.get(k),
                Seg::Index(i) => node.get(i),
            };
            match next {
                Some(spanned) => {
                    best = Some(spanned.span());
                    node = spanned.get_ref();
                }
                None => break,
            }
        }
        best.map(|span| line_column(self.text, span.start))
    }
}

/// Parses a dotted path with indices: `obstacles[2].half_extents` → `[Key, Index, Key]`.
pub fn parse_path(path: &str) -> Vec<Seg<'_>> {
    let mut out = Vec::new();
    for part in path.split('.') {
        let (name, rest) = match part.find('[') {
            Some(i) => (&part[..i], &part[i..]),
            None => (part, ""),
        };
        if !name.is_empty() {
            out.push(Seg::Key(name));
        }
        for idx in rest.split('[').filter(|s| !s.is_empty()) {
            if let Ok(i) = idx.trim_end_matches(']').parse() {
                out.push(Seg::Index(i));
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_nested_keys_and_array_items() {
        let text = "name = \"x\"\n[flycrane]\ncable_length = 2.0\n\n[[obstacles]]\nradius = 1\n[[obstacles]]\nshape = \"box\"\nhalf_extents = [1, 2, 3]\n";
        let loc = Locator::new(text);
        assert_eq!(
            loc.find(&parse_path("flycrane.cable_length")).map(|p| p.0),
            Some(3)
        );
        assert_eq!(
            loc.find(&parse_path("obstacles[0].radius")).map(|p| p.0),
            Some(6)
        );
        assert_eq!(
            loc.find(&parse_path("obstacles[1].half_extents[2]")),
            Some((9, 23))
        );
        // A missing key falls back to its table.
        assert!(loc.find(&parse_path("flycrane.gravity")).is_some());
        let offset = text.find("[1, 2, 3]").unwrap() + 4;
        assert_eq!(
            loc.key_at(offset).as_deref(),
            Some("obstacles[1].half_extents[1]")
        );
        assert_eq!(
            loc.key_at(text.find("2.0").unwrap()).as_deref(),
            Some("flycrane.cable_length")
        );
    }
}
