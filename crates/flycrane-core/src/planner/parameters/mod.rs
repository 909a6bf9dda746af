//! The one table of planner parameters. Each row holds everything about one parameter: its
//! name, symbol, unit, help, default, range, the paper's value where ours differs, how it is
//! read from and written to [`Settings`], and where it appears. Everything that lists
//! parameters walks this table ([`all`]): the scene's `[planner]` keys, the command line's
//! `--set NAME=VALUE` and `--NAME` flags of `plan`, `bench` and `view`, the viewer's sliders,
//! `--list-parameters`, the bench CSV's columns and the path JSON's `parameters`. The table
//! is the built-in rows ([`PARAMETERS`]: those every planner reads, and the built-in
//! planners' own) and the rows each registered planner declares ([`declare`], from
//! `PlannerDef::parameters`, inside or outside the library). Adding a parameter is adding one
//! row (and, for a built-in row, the field it sets).

mod declared;
mod table;

pub use declared::{DECLARED_MAX, DeclareError, Declared, all, declare, declared};
pub use table::PARAMETERS;

use super::observer::Limits;
use super::trrt::{Algorithm, Params};
use std::time::Duration;

/// One tunable parameter: one row of [`PARAMETERS`].
#[derive(Clone, Copy, Debug)]
pub struct Parameter {
    /// The key in a scene's `[planner]` table, in `--set` and in the path JSON.
    pub name: &'static str,
    /// The paper's symbol, or a short label (the viewer's slider, the summary).
    pub symbol: &'static str,
    /// The default.
    pub default: f64,
    /// The paper's value, where ours differs (`--paper` sets it).
    pub paper: Option<f64>,
    /// Lowest value.
    pub min: f64,
    /// Whether `min` itself is allowed.
    pub min_inclusive: bool,
    /// Highest value (may be ∞ when `infinite` allows it).
    pub max: f64,
    /// Whether `inf` is allowed (meaning "no limit").
    pub infinite: bool,
    /// Only whole numbers (a count) or 0/1 (a switch, `bool`).
    pub kind: Kind,
    /// Unit, empty for dimensionless (`m` is the space's unit of distance).
    pub unit: &'static str,
    /// A slider should move on a log scale.
    pub log_scale: bool,
    /// The viewer's slider over this span (within the allowed range; where the range is
    /// unbounded, the values worth trying); `None`: no slider. A value typed outside the
    /// span is still checked against the range.
    pub slider: Option<(f64, f64)>,
    /// Its command-line flag's long name, where it is not the name with `-` for `_` (which
    /// then stays as an alias).
    pub flag: Option<&'static str>,
    /// Takes effect on a running planner (otherwise when the next one is made).
    pub live: bool,
    /// One line of help.
    pub help: &'static str,
    /// Which planners read it (the others run the same whatever its value).
    pub read_by: Readers,
    /// Where its value lives in [`Settings`].
    pub field: Field,
}

/// Where a row's value lives.
#[derive(Clone, Copy, Debug)]
pub enum Field {
    /// A field of [`Settings`] (the built-in rows): how it is read, and how a checked value
    /// is written.
    Of(Getter, Putter),
    /// Among the declared values of [`Params`] ([`Declared`]), by the row's name: a row a
    /// planner declares of its own, which it reads with [`Params::declared`].
    Declared,
}

/// Which planners read a row: every one, the planners that declare it, or, for the
/// built-in planners' own rows, by what they do ([`Algorithm`]'s behaviour: the planner asks
/// the same questions), so that no planner is named here.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Readers {
    /// Every planner: steering, edges, the goal bias, the limits.
    All,
    /// The planners that declare it (`PlannerDef::parameters`) and no other.
    Declarer,
    /// Every built-in planner (the sampler's mixture and dynamic domain of
    /// [`TreePlanner`](crate::planner::TreePlanner)).
    BuiltIn,
    /// The planners that may grow a tree from the goal (all but RRT*).
    TwoTrees,
    /// The planners with a transition test (Algorithm 2) at some time: T-RRT, T-RRT*, AT-RRT.
    Transitions,
    /// The planners with refinement control (Algorithm 3) at some time: T-RRT, AT-RRT.
    Refinement,
    /// The planners that choose parents and rewire: RRT*, T-RRT*, AT-RRT.
    Rewiring,
    /// The anytime planners, which improve their path after the first: RRT*, T-RRT*, AT-RRT.
    Anytime,
}

impl Readers {
    /// Whether `algorithm` reads a row of these readers.
    pub fn include(self, algorithm: Algorithm) -> bool {
        let either = |f: fn(Algorithm, bool) -> bool| f(algorithm, false) || f(algorithm, true);
        match self {
            Readers::All | Readers::BuiltIn => true,
            Readers::Declarer => false,
            Readers::TwoTrees => algorithm.may_grow_two_trees(),
            Readers::Transitions => either(Algorithm::tests_transitions),
            Readers::Refinement => either(Algorithm::controls_refinement),
            Readers::Rewiring => either(Algorithm::rewires),
            Readers::Anytime => algorithm.is_anytime(),
        }
    }
}

impl Parameter {
    /// Whether `algorithm` reads this row: where it does not, the row's value changes nothing
    /// it does (the viewer shows no slider for it, a sweep over it runs that planner once).
    pub fn is_read_by(&self, algorithm: Algorithm) -> bool {
        self.read_by.include(algorithm)
    }
}

/// The rows `algorithm` reads, in the table's order.
pub fn read_by(algorithm: Algorithm) -> impl Iterator<Item = &'static Parameter> {
    PARAMETERS.iter().filter(move |p| p.is_read_by(algorithm))
}

/// How a row reads its value from [`Settings`].
pub type Getter = fn(&Settings) -> f64;

/// How a row writes a checked value into [`Settings`].
pub type Putter = fn(&mut Settings, f64);

/// What values a parameter takes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A real number.
    Real,
    /// A whole number.
    Count,
    /// A switch: `true`/`false` in a scene, 1/0 elsewhere.
    Switch,
}

/// Why a parameter's value (or name) was refused.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ParameterError {
    /// No row has this name.
    #[error("unknown planner parameter `{name}` (known: {})", known_names())]
    Unknown {
        /// The name given.
        name: String,
    },
    /// Text that is no number (nor `true`, `false`, `inf`).
    #[error("\"{0}\" is not a number")]
    NotNumeric(String),
    /// NaN.
    #[error("is not a number")]
    NaN,
    /// ∞ where only finite values are allowed.
    #[error("must be finite, got {0}")]
    NotFinite(f64),
    /// Outside the range, or not whole, or not a switch value.
    #[error("must be {range}, got {value}")]
    OutOfRange {
        /// The allowed values in words.
        range: String,
        /// The value given.
        value: f64,
    },
}

/// The table's names, comma-separated.
pub fn known_names() -> String {
    all().iter().map(|p| p.name).collect::<Vec<_>>().join(", ")
}

/// The parameter called `name`.
pub fn parameter(name: &str) -> Option<&'static Parameter> {
    all().into_iter().find(|p| p.name == name)
}

/// The parameter called `name`, or an error listing the known names.
pub fn lookup(name: &str) -> Result<&'static Parameter, ParameterError> {
    parameter(name).ok_or_else(|| ParameterError::Unknown {
        name: name.to_string(),
    })
}

impl Parameter {
    /// Its value in `settings` (a declared row not set: its default).
    pub fn get(&self, settings: &Settings) -> f64 {
        match self.field {
            Field::Of(get, _) => get(settings),
            Field::Declared => settings.params.declared(self),
        }
    }

    /// Writes `v`, already checked ([`Parameter::check`]), into `settings`.
    pub fn put(&self, settings: &mut Settings, v: f64) {
        match self.field {
            Field::Of(_, put) => put(settings, v),
            Field::Declared if v.to_bits() == self.default.to_bits() => {
                settings.params.declared.unset(self.name);
            }
            Field::Declared => {
                let stored = settings.params.declared.set(self.name, v);
                debug_assert!(
                    stored,
                    "declare() keeps the declared rows within DECLARED_MAX"
                );
            }
        }
    }

    /// `v` if it is in range, or why not.
    pub fn check(&self, v: f64) -> Result<f64, ParameterError> {
        if v.is_nan() {
            return Err(ParameterError::NaN);
        }
        if v.is_infinite() && !self.infinite {
            return Err(ParameterError::NotFinite(v));
        }
        let low_ok = v > self.min || (self.min_inclusive && v == self.min);
        let whole = match self.kind {
            Kind::Real => true,
            Kind::Count => v.is_infinite() || v.fract() == 0.0,
            Kind::Switch => v == 0.0 || v == 1.0,
        };
        if !low_ok || v > self.max || !whole {
            return Err(ParameterError::OutOfRange {
                range: self.range_text(),
                value: v,
            });
        }
        Ok(v)
    }

    /// `text` as this parameter's value (a number, `inf`, or for a switch `true`/`false`),
    /// checked against the range.
    pub fn parse(&self, text: &str) -> Result<f64, ParameterError> {
        let text = text.trim();
        let v = match text {
            "true" => 1.0,
            "false" => 0.0,
            _ => text
                .parse::<f64>()
                .map_err(|_| ParameterError::NotNumeric(text.to_string()))?,
        };
        self.check(v)
    }

    /// The command-line flag's long name (without `--`).
    pub fn flag(&self) -> String {
        self.flag.map_or_else(|| self.dashed(), str::to_string)
    }

    /// The name with `-` for `_`: the flag, or an alias of it.
    pub fn dashed(&self) -> String {
        self.name.replace('_', "-")
    }

    /// Its column in the bench's runs.csv (prefixed: `max_cost` is also a metric there).
    pub fn csv_column(&self) -> String {
        format!("param_{}", self.name)
    }

    /// `v` as reports write it: `true`/`false` for a switch, else the number.
    pub fn format(&self, v: f64) -> String {
        match self.kind {
            Kind::Switch => (if v != 0.0 { "true" } else { "false" }).to_string(),
            _ => format!("{v}"),
        }
    }

    /// `v` as the path JSON holds it: a bool for a switch, `null` for ∞.
    pub fn json(&self, v: f64) -> serde_json::Value {
        match self.kind {
            Kind::Switch => serde_json::json!(v != 0.0),
            _ => serde_json::json!(v.is_finite().then_some(v)),
        }
    }

    /// The allowed values in words, e.g. `within (0, 1]`.
    pub fn range_text(&self) -> String {
        if self.kind == Kind::Switch {
            return "true or false (1 or 0)".into();
        }
        let open = if self.min_inclusive { "[" } else { "(" };
        let max = if self.max == f64::MAX {
            "inf)".to_string()
        } else if self.max.is_infinite() {
            "inf]".to_string()
        } else {
            format!("{}]", self.max)
        };
        let whole = if self.kind == Kind::Count {
            "a whole number "
        } else {
            ""
        };
        format!("{whole}within {open}{}, {max}", self.min)
    }
}

/// The planner's parameters and the limits of a run, as the table names them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Settings {
    /// The planner's parameters.
    pub params: Params,
    /// `max_time_s` (∞: none).
    pub max_time_s: f64,
    /// `max_expansions` (∞: none).
    pub max_expansions: f64,
    /// `target_cost` (0: none).
    pub target_cost: f64,
}

impl Default for Settings {
    /// Every row's default (and T-RRT, deterministic transitions, the default nearest
    /// neighbour search, which are not parameters of the table).
    fn default() -> Self {
        let mut s = Self {
            params: Params::untabled(),
            max_time_s: 0.0,
            max_expansions: 0.0,
            target_cost: 0.0,
        };
        for p in PARAMETERS {
            p.put(&mut s, p.default);
        }
        s
    }
}

impl Settings {
    /// The value of parameter `name`.
    pub fn get(&self, name: &str) -> Option<f64> {
        parameter(name).map(|p| p.get(self))
    }

    /// Sets parameter `name` to `v`, checked against the table; the error says why not.
    pub fn set(&mut self, name: &str, v: f64) -> Result<(), ParameterError> {
        let p = lookup(name)?;
        p.put(self, p.check(v)?);
        Ok(())
    }

    /// The paper's values, where ours differ (one tree, T_rate = 0.1).
    pub fn apply_paper(&mut self) {
        for p in all() {
            if let Some(v) = p.paper {
                p.put(self, v);
            }
        }
    }

    /// Every parameter by name with its value as the path JSON holds it.
    pub fn to_json(&self) -> serde_json::Map<String, serde_json::Value> {
        all()
            .iter()
            .map(|p| (p.name.to_string(), p.json(p.get(self))))
            .collect()
    }

    /// Settings from [`Settings::to_json`]'s map (`null` is ∞, a bool a switch), every value
    /// checked; a row the map lacks keeps its default, an unknown name is refused.
    pub fn from_json(
        map: &serde_json::Map<String, serde_json::Value>,
    ) -> Result<Self, ParameterError> {
        let mut s = Self::default();
        for (name, value) in map {
            let p = lookup(name)?;
            let v = match value {
                serde_json::Value::Null => f64::INFINITY,
                serde_json::Value::Bool(b) => f64::from(u8::from(*b)),
                serde_json::Value::Number(n) => n.as_f64().unwrap_or(f64::NAN),
                other => return Err(ParameterError::NotNumeric(other.to_string())),
            };
            p.put(&mut s, p.check(v)?);
        }
        Ok(s)
    }

    /// The tuned parameters (the rows with a slider span) as summaries write them: symbol,
    /// value and unit, e.g. `δ 0.3 m, bias 0.05, T_rate 1, T_init 1e-6, ρ 0.1, c_max inf`;
    /// `length_unit` is the space's unit of distance (the rows in `m`); only the rows `reads`
    /// accepts (those the planners summarised read).
    pub fn summary(&self, length_unit: &str, reads: impl Fn(&Parameter) -> bool) -> String {
        all()
            .into_iter()
            .filter(|p| p.slider.is_some() && reads(p))
            .map(|p| {
                let v = p.get(self);
                let unit = match p.unit {
                    "m" => length_unit,
                    "cost" => "",
                    u => u,
                };
                let value = if p.log_scale && v.is_finite() {
                    format!("{v:e}")
                } else {
                    p.format(v)
                };
                match unit {
                    "" => format!("{} {value}", p.symbol),
                    u => format!("{} {value} {u}", p.symbol),
                }
            })
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// The run limits these settings describe.
    pub fn limits(&self) -> Limits {
        Limits {
            max_expansions: self
                .max_expansions
                .is_finite()
                .then_some(self.max_expansions as u64),
            max_nodes: None,
            max_time: self
                .max_time_s
                .is_finite()
                .then(|| Duration::from_secs_f64(self.max_time_s)),
            target_cost: (self.target_cost > 0.0).then_some(self.target_cost),
        }
    }
}

#[cfg(test)]
mod tests;
