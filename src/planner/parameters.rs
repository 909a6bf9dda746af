//! The one table of planner parameters. Each row holds everything about one parameter: its
//! name, symbol, unit, help, default, range, the paper's value where ours differs, how it is
//! read from and written to [`Settings`], and where it appears. Everything that lists
//! parameters walks this table: the scene's `[planner]` keys, the command line's
//! `--set NAME=VALUE` and `--NAME` flags of `plan`, `bench` and `view`, the viewer's sliders,
//! `--list-parameters`, the bench CSV's columns and the path JSON's `parameters`. Adding a
//! parameter is adding one row (and the field it sets).

use super::observer::Limits;
use super::trrt::Params;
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
    /// Reads it from settings.
    pub get: Getter,
    /// Writes a checked value into settings.
    pub put: Putter,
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
    PARAMETERS
        .iter()
        .map(|p| p.name)
        .collect::<Vec<_>>()
        .join(", ")
}

/// A real parameter with a slider over its whole range; rows override what differs.
#[allow(clippy::too_many_arguments)]
const fn real(
    name: &'static str,
    symbol: &'static str,
    default: f64,
    (min, min_inclusive): (f64, bool),
    max: f64,
    unit: &'static str,
    help: &'static str,
    (get, put): (Getter, Putter),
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
        slider: Some((min, max)),
        flag: None,
        live: true,
        help,
        get,
        put,
    }
}

/// Every parameter, in the order reports list them.
pub const PARAMETERS: &[Parameter] = &[
    Parameter {
        slider: Some((0.02, 1.5)),
        ..real(
            "step",
            "δ",
            0.3,
            (1e-4, true),
            f64::MAX,
            "m",
            "largest extension of a tree, in the configuration distance",
            (|s| s.params.step, |s, v| s.params.step = v),
        )
    },
    Parameter {
        slider: None,
        ..real(
            "edge_resolution",
            "res",
            0.05,
            (1e-4, true),
            f64::MAX,
            "m",
            "spacing of the configurations checked along an edge and sampled for metrics",
            (
                |s| s.params.edge_resolution,
                |s, v| s.params.edge_resolution = v,
            ),
        )
    },
    real(
        "goal_bias",
        "bias",
        0.05,
        (0.0, true),
        1.0,
        "",
        "probability of aiming at the goal (with two trees: at the other tree's root)",
        (|s| s.params.goal_bias, |s, v| s.params.goal_bias = v),
    ),
    Parameter {
        slider: Some((0.0, 5.0)),
        paper: Some(super::trrt::PAPER_TEMPERATURE_RATE),
        ..real(
            "temperature_rate",
            "T_rate",
            1.0,
            (0.0, true),
            f64::MAX,
            "",
            "on a rejected uphill move T is multiplied by 2^T_rate (the paper: 0.1)",
            (
                |s| s.params.temperature_rate,
                |s, v| s.params.temperature_rate = v,
            ),
        )
    },
    Parameter {
        log_scale: true,
        live: false,
        slider: Some((1e-9, 1e-1)),
        ..real(
            "initial_temperature",
            "T_init",
            1e-6,
            (0.0, false),
            f64::MAX,
            "cost",
            "the temperature T each tree starts with",
            (
                |s| s.params.initial_temperature,
                |s, v| s.params.initial_temperature = v,
            ),
        )
    },
    real(
        "refinement_ratio",
        "ρ",
        0.1,
        (0.0, true),
        1.0,
        "",
        "refinement control rejects short expansions once refinement nodes exceed ρ · nodes",
        (
            |s| s.params.refinement_ratio,
            |s, v| s.params.refinement_ratio = v,
        ),
    ),
    Parameter {
        infinite: true,
        log_scale: true,
        slider: Some((1e-4, 1e4)),
        ..real(
            "max_cost",
            "c_max",
            f64::INFINITY,
            (0.0, false),
            f64::INFINITY,
            "cost",
            "configurations costlier than c_max are rejected (inf: none)",
            (|s| s.params.max_cost, |s, v| s.params.max_cost = v),
        )
    },
    Parameter {
        kind: Kind::Switch,
        live: false,
        slider: None,
        paper: Some(0.0),
        ..real(
            "bidirectional",
            "trees",
            1.0,
            (0.0, true),
            1.0,
            "",
            "grow a second tree from the goal, each tree with its own temperature (0: the paper's one tree)",
            (
                |s| f64::from(u8::from(s.params.bidirectional)),
                |s, v| s.params.bidirectional = v != 0.0,
            ),
        )
    },
    Parameter {
        infinite: true,
        slider: None,
        flag: Some("max-time"),
        ..real(
            "max_time_s",
            "t_max",
            60.0,
            (0.0, false),
            f64::INFINITY,
            "s",
            "wall-clock limit of one run (inf: none)",
            (|s| s.max_time_s, |s, v| s.max_time_s = v),
        )
    },
    Parameter {
        infinite: true,
        kind: Kind::Count,
        slider: None,
        ..real(
            "max_expansions",
            "X_max",
            f64::INFINITY,
            (1.0, true),
            f64::INFINITY,
            "",
            "limit on expansion attempts X (inf: none)",
            (|s| s.max_expansions, |s, v| s.max_expansions = v),
        )
    },
];

/// The parameter called `name`.
pub fn parameter(name: &str) -> Option<&'static Parameter> {
    PARAMETERS.iter().find(|p| p.name == name)
}

/// The parameter called `name`, or an error listing the known names.
pub fn lookup(name: &str) -> Result<&'static Parameter, ParameterError> {
    parameter(name).ok_or_else(|| ParameterError::Unknown {
        name: name.to_string(),
    })
}

impl Parameter {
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
}

impl Default for Settings {
    /// Every row's default (and T-RRT, deterministic transitions, the default nearest
    /// neighbour search, which are not parameters of the table).
    fn default() -> Self {
        let mut s = Self {
            params: Params::untabled(),
            max_time_s: 0.0,
            max_expansions: 0.0,
        };
        for p in PARAMETERS {
            (p.put)(&mut s, p.default);
        }
        s
    }
}

impl Settings {
    /// The value of parameter `name`.
    pub fn get(&self, name: &str) -> Option<f64> {
        parameter(name).map(|p| (p.get)(self))
    }

    /// Sets parameter `name` to `v`, checked against the table; the error says why not.
    pub fn set(&mut self, name: &str, v: f64) -> Result<(), ParameterError> {
        let p = lookup(name)?;
        (p.put)(self, p.check(v)?);
        Ok(())
    }

    /// The paper's values, where ours differ (one tree, T_rate = 0.1).
    pub fn apply_paper(&mut self) {
        for p in PARAMETERS {
            if let Some(v) = p.paper {
                (p.put)(self, v);
            }
        }
    }

    /// Every parameter by name with its value as the path JSON holds it.
    pub fn to_json(&self) -> serde_json::Map<String, serde_json::Value> {
        PARAMETERS
            .iter()
            .map(|p| (p.name.to_string(), p.json((p.get)(self))))
            .collect()
    }

    /// The tuned parameters (the rows with a slider span) as summaries write them: symbol,
    /// value and unit, e.g. `δ 0.3 m, bias 0.05, T_rate 1, T_init 1e-6, ρ 0.1, c_max inf`;
    /// `length_unit` is the space's unit of distance (the rows in `m`).
    pub fn summary(&self, length_unit: &str) -> String {
        PARAMETERS
            .iter()
            .filter(|p| p.slider.is_some())
            .map(|p| {
                let v = (p.get)(self);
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
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_round_trip_through_the_table() {
        let s = Settings::default();
        for p in PARAMETERS {
            assert_eq!(s.get(p.name), Some(p.default), "{}", p.name);
            assert!(p.check(p.default).is_ok(), "{}", p.name);
        }
        assert_eq!(s.params, Params::default());
    }

    #[test]
    fn every_row_reads_back_what_it_writes_and_touches_nothing_else() {
        for p in PARAMETERS {
            let (lo, hi) = p.slider.unwrap_or((p.min.max(1.0), p.min.max(1.0) + 1.0));
            let v = if p.kind == Kind::Switch {
                0.0
            } else {
                0.5 * (lo + hi)
            };
            let v = if p.kind == Kind::Count { v.round() } else { v };
            let mut s = Settings::default();
            s.set(p.name, v).unwrap();
            assert_eq!(s.get(p.name), Some(v), "{}", p.name);
            for other in PARAMETERS.iter().filter(|o| o.name != p.name) {
                assert_eq!(
                    s.get(other.name),
                    Some(other.default),
                    "{} moved {}",
                    p.name,
                    other.name
                );
            }
        }
    }

    #[test]
    fn every_slider_lies_within_its_range_and_is_finite() {
        for p in PARAMETERS {
            let Some((lo, hi)) = p.slider else { continue };
            assert!(lo.is_finite() && hi.is_finite() && lo < hi, "{}", p.name);
            assert!(p.check(lo).is_ok() && p.check(hi).is_ok(), "{}", p.name);
            assert!(!p.log_scale || lo > 0.0, "{}: a log slider from 0", p.name);
        }
    }

    #[test]
    fn the_paper_means_one_tree_and_its_temperature_rate() {
        let mut s = Settings::default();
        s.apply_paper();
        assert!(!s.params.bidirectional);
        assert_eq!(
            s.params.temperature_rate,
            super::super::trrt::PAPER_TEMPERATURE_RATE
        );
    }

    #[test]
    fn set_checks_ranges_and_names() {
        let mut s = Settings::default();
        assert!(s.set("step", 0.2).is_ok());
        assert_eq!(s.params.step, 0.2);
        let e = s.set("step", 0.0).unwrap_err();
        assert!(e.to_string().contains("within [0.0001, inf)"), "{e}");
        assert!(
            s.set("edge_resolution", 1e-9).is_err(),
            "a resolution that would never finish"
        );
        assert!(s.set("goal_bias", 1.5).is_err());
        assert!(s.set("max_cost", f64::INFINITY).is_ok());
        assert!(s.set("step", f64::INFINITY).is_err());
        assert!(s.set("max_expansions", 2.5).is_err());
        assert!(s.set("bidirectional", 0.0).is_ok());
        assert!(!s.params.bidirectional);
        assert!(s.set("bidirectional", 2.0).is_err());
        assert!(s.set("nope", 1.0).unwrap_err().to_string().contains("step"));
        s.set("max_expansions", 1000.0).unwrap();
        assert_eq!(s.limits().max_expansions, Some(1000));
    }

    #[test]
    fn parse_reads_numbers_infinity_and_switches() {
        let p = |n| parameter(n).unwrap();
        assert_eq!(p("bidirectional").parse("false"), Ok(0.0));
        assert_eq!(p("max_cost").parse(" inf "), Ok(f64::INFINITY));
        assert_eq!(p("step").parse("0.25"), Ok(0.25));
        assert!(matches!(
            p("step").parse("abc"),
            Err(ParameterError::NotNumeric(_))
        ));
        assert!(matches!(
            p("goal_bias").parse("nan"),
            Err(ParameterError::NaN)
        ));
    }
}
