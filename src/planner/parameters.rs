//! The one table of planner parameters (name, default, range, unit, help) that serves the
//! scene's `[planner]` keys, the command line's `--set NAME=VALUE`, the viewer's sliders and
//! the reports; and [`Settings`], the parameters plus the run limits, read and written by name.

use super::observer::Limits;
use super::trrt::Params;
use std::time::Duration;

/// One tunable parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Parameter {
    /// The key in a scene's `[planner]` table and in `--set`.
    pub name: &'static str,
    /// The paper's symbol, or a short label.
    pub symbol: &'static str,
    /// The default.
    pub default: f64,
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
    /// Unit, empty for dimensionless.
    pub unit: &'static str,
    /// A slider should move on a log scale.
    pub log_scale: bool,
    /// The span of a slider (within the allowed range; where the range is unbounded, the
    /// values worth trying). A value typed outside it is still checked against the range.
    pub slider: (f64, f64),
    /// Takes effect on a running planner (otherwise when the next one is made).
    pub live: bool,
    /// One line of help.
    pub help: &'static str,
}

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

const fn real(
    name: &'static str,
    symbol: &'static str,
    default: f64,
    (min, min_inclusive): (f64, bool),
    max: f64,
    unit: &'static str,
    help: &'static str,
) -> Parameter {
    Parameter {
        name,
        symbol,
        default,
        min,
        min_inclusive,
        max,
        infinite: false,
        kind: Kind::Real,
        unit,
        log_scale: false,
        slider: (min, max),
        live: true,
        help,
    }
}

/// Every parameter, in the order reports list them.
pub const PARAMETERS: &[Parameter] = &[
    Parameter {
        slider: (0.02, 1.5),
        ..real(
            "step",
            "δ",
            0.3,
            (1e-4, true),
            f64::MAX,
            "m",
            "largest extension of a tree, in the configuration distance",
        )
    },
    Parameter {
        slider: (0.005, 0.3),
        ..real(
            "edge_resolution",
            "res",
            0.05,
            (1e-4, true),
            f64::MAX,
            "m",
            "spacing of the configurations checked along an edge and sampled for metrics",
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
    ),
    Parameter {
        slider: (0.0, 5.0),
        ..real(
            "temperature_rate",
            "T_rate",
            1.0,
            (0.0, true),
            f64::MAX,
            "",
            "on a rejected uphill move T is multiplied by 2^T_rate (the paper: 0.1)",
        )
    },
    Parameter {
        log_scale: true,
        live: false,
        slider: (1e-9, 1e-1),
        ..real(
            "initial_temperature",
            "T_init",
            1e-6,
            (0.0, false),
            f64::MAX,
            "cost",
            "the temperature T each tree starts with",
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
    ),
    Parameter {
        infinite: true,
        log_scale: true,
        slider: (1e-4, 1e4),
        ..real(
            "max_cost",
            "c_max",
            f64::INFINITY,
            (0.0, false),
            f64::INFINITY,
            "cost",
            "configurations costlier than c_max are rejected (inf: none)",
        )
    },
    Parameter {
        kind: Kind::Switch,
        live: false,
        ..real(
            "bidirectional",
            "trees",
            1.0,
            (0.0, true),
            1.0,
            "",
            "grow a second tree from the goal, each tree with its own temperature (0: the paper's one tree)",
        )
    },
    Parameter {
        infinite: true,
        slider: (1.0, 600.0),
        ..real(
            "max_time_s",
            "t_max",
            60.0,
            (0.0, false),
            f64::INFINITY,
            "s",
            "wall-clock limit of one run (inf: none)",
        )
    },
    Parameter {
        infinite: true,
        kind: Kind::Count,
        slider: (100.0, 1e6),
        ..real(
            "max_expansions",
            "X_max",
            f64::INFINITY,
            (1.0, true),
            f64::INFINITY,
            "",
            "limit on expansion attempts X (inf: none)",
        )
    },
];

/// The parameter called `name`.
pub fn parameter(name: &str) -> Option<&'static Parameter> {
    PARAMETERS.iter().find(|p| p.name == name)
}

impl Parameter {
    /// `v` if it is in range, or why not.
    pub fn check(&self, v: f64) -> Result<f64, String> {
        if v.is_nan() {
            return Err("is not a number".into());
        }
        if v.is_infinite() && !self.infinite {
            return Err(format!("must be finite, got {v}"));
        }
        let low_ok = v > self.min || (self.min_inclusive && v == self.min);
        let whole = match self.kind {
            Kind::Real => true,
            Kind::Count => v.is_infinite() || v.fract() == 0.0,
            Kind::Switch => v == 0.0 || v == 1.0,
        };
        if !low_ok || v > self.max || !whole {
            return Err(format!("must be {}, got {v}", self.range_text()));
        }
        Ok(v)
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
    fn default() -> Self {
        let mut s = Self {
            params: Params::default(),
            max_time_s: 0.0,
            max_expansions: 0.0,
        };
        for p in PARAMETERS {
            s.store(p.name, p.default);
        }
        s
    }
}

impl Settings {
    /// The value of parameter `name`.
    pub fn get(&self, name: &str) -> Option<f64> {
        let p = &self.params;
        Some(match name {
            "step" => p.step,
            "edge_resolution" => p.edge_resolution,
            "goal_bias" => p.goal_bias,
            "temperature_rate" => p.temperature_rate,
            "initial_temperature" => p.initial_temperature,
            "refinement_ratio" => p.refinement_ratio,
            "max_cost" => p.max_cost,
            "bidirectional" => f64::from(u8::from(p.bidirectional)),
            "max_time_s" => self.max_time_s,
            "max_expansions" => self.max_expansions,
            _ => return None,
        })
    }

    /// Sets parameter `name` to `v`, checked against the table; the message says why not.
    pub fn set(&mut self, name: &str, v: f64) -> Result<(), String> {
        let spec = parameter(name).ok_or_else(|| {
            let names: Vec<&str> = PARAMETERS.iter().map(|p| p.name).collect();
            format!(
                "unknown planner parameter `{name}` (known: {})",
                names.join(", ")
            )
        })?;
        let v = spec.check(v)?;
        self.store(name, v);
        Ok(())
    }

    fn store(&mut self, name: &str, v: f64) {
        let p = &mut self.params;
        match name {
            "step" => p.step = v,
            "edge_resolution" => p.edge_resolution = v,
            "goal_bias" => p.goal_bias = v,
            "temperature_rate" => p.temperature_rate = v,
            "initial_temperature" => p.initial_temperature = v,
            "refinement_ratio" => p.refinement_ratio = v,
            "max_cost" => p.max_cost = v,
            "bidirectional" => p.bidirectional = v != 0.0,
            "max_time_s" => self.max_time_s = v,
            "max_expansions" => self.max_expansions = v,
            _ => {}
        }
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
    fn every_slider_lies_within_its_range_and_is_finite() {
        for p in PARAMETERS {
            let (lo, hi) = p.slider;
            assert!(lo.is_finite() && hi.is_finite() && lo < hi, "{}", p.name);
            assert!(p.check(lo).is_ok() && p.check(hi).is_ok(), "{}", p.name);
            assert!(!p.log_scale || lo > 0.0, "{}: a log slider from 0", p.name);
        }
    }

    #[test]
    fn set_checks_ranges_and_names() {
        let mut s = Settings::default();
        assert!(s.set("step", 0.2).is_ok());
        assert_eq!(s.params.step, 0.2);
        assert!(
            s.set("step", 0.0)
                .unwrap_err()
                .contains("within [0.0001, inf)")
        );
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
        assert!(s.set("nope", 1.0).unwrap_err().contains("step"));
        s.set("max_expansions", 1000.0).unwrap();
        assert_eq!(s.limits().max_expansions, Some(1000));
    }
}
