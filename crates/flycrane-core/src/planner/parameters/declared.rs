//! The parameters planners declare of their own ([`PlannerDef::parameters`]), from inside
//! or outside the library: the registry of their rows ([`declare`], [`all`]) and their
//! values in [`Params`] ([`Declared`]), so that every tool that walks the table (`--set`,
//! `--NAME`, `--sweep`, `--list-parameters`, the scene's `[planner]` table, the path JSON,
//! runs.csv, the viewer's sliders, Python's keywords) takes them as it takes the built-in
//! rows.
//!
//! [`PlannerDef::parameters`]: crate::planner::registration::PlannerDef::parameters
//! [`Params`]: crate::planner::Params

use super::{Field, Kind, PARAMETERS, Parameter};
use std::sync::RwLock;

/// At most this many declared rows (stored as [`Field::Declared`]) in one program.
pub const DECLARED_MAX: usize = 16;

/// The rows declared beyond [`PARAMETERS`], in the order they were declared.
static DECLARED_ROWS: RwLock<Vec<&'static Parameter>> = RwLock::new(Vec::new());

/// Every row: the built-in table's, then the declared ones, in the order reports list them.
pub fn all() -> Vec<&'static Parameter> {
    let declared = DECLARED_ROWS
        .read()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    PARAMETERS.iter().chain(declared.iter().copied()).collect()
}

/// Why a planner's rows were refused.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum DeclareError {
    /// A name that is no lower-case identifier.
    #[error("parameter name `{0}`: use lower-case letters, digits and `_`, starting with a letter")]
    Name(&'static str),
    /// A row of the same name, declared otherwise.
    #[error("parameter `{0}` is already declared, with another definition (pick another name)")]
    Taken(&'static str),
    /// A default outside its own range.
    #[error("parameter `{name}`: its default {default} is not {range}")]
    Default {
        /// The row's name.
        name: &'static str,
        /// Its default, as written.
        default: String,
        /// Its range in words.
        range: String,
    },
    /// More declared rows than a `Params` holds.
    #[error("parameter `{0}`: more than {DECLARED_MAX} parameters declared in one program")]
    Full(&'static str),
}

/// Adds `rows` to the table, each checked: a lower-case name, a default within its range, and
/// a name not taken by another definition (a row already there, the same, is skipped: planners
/// may share a row). Nothing is added where one row is refused.
pub fn declare(rows: &'static [Parameter]) -> Result<(), DeclareError> {
    let mut declared = DECLARED_ROWS
        .write()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    let mut new: Vec<&'static Parameter> = Vec::new();
    for row in rows {
        let legal = |c: char| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_';
        if !row.name.starts_with(|c: char| c.is_ascii_lowercase()) || !row.name.chars().all(legal) {
            return Err(DeclareError::Name(row.name));
        }
        if row.check(row.default).is_err() {
            return Err(DeclareError::Default {
                name: row.name,
                default: row.format(row.default),
                range: row.range_text(),
            });
        }
        let known = PARAMETERS
            .iter()
            .chain(declared.iter().copied())
            .chain(new.iter().copied())
            .find(|p| p.name == row.name);
        match known {
            Some(p) if same(p, row) => continue,
            Some(_) => return Err(DeclareError::Taken(row.name)),
            None => new.push(row),
        }
    }
    let stored = |list: &[&'static Parameter]| {
        list.iter()
            .filter(|p| matches!(p.field, Field::Declared))
            .count()
    };
    if stored(&declared) + stored(&new) > DECLARED_MAX {
        return Err(DeclareError::Full(new[0].name));
    }
    declared.extend(new);
    Ok(())
}

/// Whether two rows of one name are the same parameter (what the tools show and check).
fn same(a: &Parameter, b: &Parameter) -> bool {
    let field = matches!(
        (a.field, b.field),
        (Field::Declared, Field::Declared) | (Field::Of(..), Field::Of(..))
    );
    field
        && a.symbol == b.symbol
        && a.default.to_bits() == b.default.to_bits()
        && a.min.to_bits() == b.min.to_bits()
        && a.max.to_bits() == b.max.to_bits()
        && a.min_inclusive == b.min_inclusive
        && a.infinite == b.infinite
        && a.kind == b.kind
        && a.unit == b.unit
}

/// The values of the declared rows that were set away from their defaults (a row not set is
/// at its default, so that settings equal in value compare equal), held in
/// [`Params`](crate::planner::Params) so that a planner reads them where it reads the rest:
/// `params.declared(&ROW)`. Fixed-size, so that `Params` stays `Copy`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Declared {
    /// How many slots are used.
    len: usize,
    /// The rows' names, sorted (so that equal values compare equal).
    names: [&'static str; DECLARED_MAX],
    /// Their values.
    values: [f64; DECLARED_MAX],
}

impl Default for Declared {
    fn default() -> Self {
        Self {
            len: 0,
            names: [""; DECLARED_MAX],
            values: [0.0; DECLARED_MAX],
        }
    }
}

impl Declared {
    /// The value set for the row called `name`, if one was.
    pub fn get(&self, name: &str) -> Option<f64> {
        let at = self.names[..self.len].binary_search(&name).ok()?;
        Some(self.values[at])
    }

    /// Forgets the value set for the row called `name`: it is at its default again.
    pub(super) fn unset(&mut self, name: &str) {
        if let Ok(at) = self.names[..self.len].binary_search(&name) {
            self.names.copy_within(at + 1..self.len, at);
            self.values.copy_within(at + 1..self.len, at);
            self.len -= 1;
            self.names[self.len] = "";
            self.values[self.len] = 0.0;
        }
    }

    /// Sets the row called `name` to `v` (already checked); `false` where every slot is
    /// taken by other rows, which [`declare`]'s limit rules out.
    pub(super) fn set(&mut self, name: &'static str, v: f64) -> bool {
        match self.names[..self.len].binary_search(&name) {
            Ok(at) => self.values[at] = v,
            Err(at) if self.len < DECLARED_MAX => {
                self.names.copy_within(at..self.len, at + 1);
                self.values.copy_within(at..self.len, at + 1);
                self.names[at] = name;
                self.values[at] = v;
                self.len += 1;
            }
            Err(_) => return false,
        }
        true
    }
}

/// A declared row: a real parameter with a slider over `slider`, read by the planners that
/// declare it, taking effect when the next planner is made. Rows override what differs
/// (`Parameter { kind: Kind::Count, ..declared(…) }`).
#[allow(clippy::too_many_arguments)]
pub const fn declared(
    name: &'static str,
    symbol: &'static str,
    default: f64,
    (min, min_inclusive): (f64, bool),
    max: f64,
    unit: &'static str,
    slider: Option<(f64, f64)>,
    help: &'static str,
) -> Parameter {
    Parameter {
        name,
        symbol,
        default,
        paper: None,
        min,
        min_inclusive,
        max,
        infinite: false,
        kind: Kind::Real,
        unit,
        log_scale: false,
        slider,
        flag: None,
        live: false,
        help,
        read_by: super::Readers::Declarer,
        field: Field::Declared,
    }
}
