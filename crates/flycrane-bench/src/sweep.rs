//! Parameter sweeps (`--sweep NAME=V1,V2,...`): any row of the parameter table over a list of
//! values, several sweeps making their cartesian product. Each combination is applied over
//! an entry's settings, after every other flag, so a benchmark's entries are its planners ×
//! the combinations.

use flycrane_core::planner::parameters::{Parameter, ParameterError, Settings, lookup};

/// One swept parameter and its values, in the order given.
#[derive(Clone, Debug)]
pub struct Sweep {
    /// The row.
    pub parameter: &'static Parameter,
    /// Its values, each checked against the row's range.
    pub values: Vec<f64>,
}

/// Why a `--sweep` was refused.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SweepError {
    /// Not `NAME=V1,V2,...`.
    #[error("expected NAME=V1,V2,..., got \"{0}\"")]
    Form(String),
    /// An unknown name or a value out of range.
    #[error("{name}: {error}")]
    Value {
        /// The name as given.
        name: String,
        /// Why.
        error: ParameterError,
    },
    /// The same parameter swept twice.
    #[error("{0} is swept twice: give all its values in one --sweep")]
    Twice(String),
    /// The same value twice in one sweep.
    #[error("{name}: the value {value} is given twice")]
    Repeated {
        /// The parameter.
        name: String,
        /// The value.
        value: String,
    },
}

impl Sweep {
    /// `NAME=V1,V2,...` as a sweep.
    pub fn parse(text: &str) -> Result<Self, SweepError> {
        let (name, values) = text
            .split_once('=')
            .ok_or_else(|| SweepError::Form(text.to_string()))?;
        let name = name.trim();
        let wrap = |error| SweepError::Value {
            name: name.to_string(),
            error,
        };
        let parameter = lookup(name).map_err(wrap)?;
        let mut parsed = Vec::new();
        for v in values.split(',') {
            if v.trim().is_empty() {
                return Err(SweepError::Form(text.to_string()));
            }
            let x = parameter.parse(v).map_err(wrap)?;
            if parsed.contains(&x) {
                return Err(SweepError::Repeated {
                    name: name.to_string(),
                    value: v.trim().to_string(),
                });
            }
            parsed.push(x);
        }
        Ok(Self {
            parameter,
            values: parsed,
        })
    }

    /// Every `--sweep` given, checked for a parameter swept twice.
    pub fn parse_all(texts: &[String]) -> Result<Vec<Self>, SweepError> {
        let mut sweeps: Vec<Self> = Vec::new();
        for t in texts {
            let s = Self::parse(t)?;
            if sweeps.iter().any(|o| o.parameter.name == s.parameter.name) {
                return Err(SweepError::Twice(s.parameter.name.to_string()));
            }
            sweeps.push(s);
        }
        Ok(sweeps)
    }
}

/// One combination of swept values: (parameter name, value) in sweep order.
pub type Combination = Vec<(&'static str, f64)>;

/// The cartesian product of `sweeps`, the first sweep varying slowest; one empty
/// combination when nothing is swept.
pub fn combinations(sweeps: &[Sweep]) -> Vec<Combination> {
    sweeps.iter().fold(vec![Vec::new()], |acc, s| {
        acc.iter()
            .flat_map(|c| {
                s.values.iter().map(move |&v| {
                    let mut c = c.clone();
                    c.push((s.parameter.name, v));
                    c
                })
            })
            .collect()
    })
}

/// `combinations` as a planner that reads only the rows `reads` accepts sees them: the values
/// of the other rows dropped, and each combination that then repeats kept once (in order).
/// A sweep over a row a planner does not read runs that planner once, not once per value.
pub fn read_by(
    combinations: &[Combination],
    reads: impl Fn(&Parameter) -> bool,
) -> Vec<Combination> {
    let mut out: Vec<Combination> = Vec::new();
    for c in combinations {
        let kept: Combination = c
            .iter()
            .copied()
            .filter(|&(name, _)| lookup(name).is_ok_and(&reads))
            .collect();
        if !out.contains(&kept) {
            out.push(kept);
        }
    }
    out
}

/// `settings` with `combination` applied (its values were checked when parsed).
pub fn apply(mut settings: Settings, combination: &Combination) -> Settings {
    for &(name, v) in combination {
        if let Ok(p) = lookup(name) {
            p.put(&mut settings, v);
        }
    }
    settings
}

/// A swept value as reports write it (`true`/`false` for a switch).
pub fn shown(name: &str, v: f64) -> String {
    lookup(name).map_or_else(|_| v.to_string(), |p| p.format(v))
}

/// A combination as reports label it: `temperature_rate=0.5 goal_bias=0.2`.
pub fn label(combination: &[(String, f64)]) -> String {
    combination
        .iter()
        .map(|(n, v)| format!("{n}={}", shown(n, *v)))
        .collect::<Vec<_>>()
        .join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;
    use flycrane_core::planner::Algorithm;

    #[test]
    fn a_planner_runs_once_per_combination_of_the_rows_it_reads() {
        let sweeps = Sweep::parse_all(&[
            "temperature_rate=0.1,0.5,1".to_string(),
            "goal_bias=0.05,0.2".to_string(),
        ])
        .unwrap();
        let all = combinations(&sweeps);
        let trrt = read_by(&all, |p| p.is_read_by(Algorithm::Trrt));
        assert_eq!(trrt, all, "T-RRT reads both");
        let rrt = read_by(&all, |p| p.is_read_by(Algorithm::Rrt));
        assert_eq!(
            rrt,
            vec![vec![("goal_bias", 0.05)], vec![("goal_bias", 0.2)]],
            "RRT reads no temperature"
        );
        let none = read_by(&all, |_| false);
        assert_eq!(none, vec![Vec::new()], "once, with no swept value");
    }

    #[test]
    fn product_of_values() {
        let sweeps = Sweep::parse_all(&[
            "temperature_rate=0.1,0.5,1".to_string(),
            "goal_bias=0,0.1".to_string(),
        ])
        .unwrap();
        let c = combinations(&sweeps);
        assert_eq!(c.len(), 6);
        assert_eq!(c[0], vec![("temperature_rate", 0.1), ("goal_bias", 0.0)]);
        assert_eq!(c[1], vec![("temperature_rate", 0.1), ("goal_bias", 0.1)]);
        assert_eq!(c[5], vec![("temperature_rate", 1.0), ("goal_bias", 0.1)]);
        let s = apply(Settings::default(), &c[3]);
        assert_eq!(s.get("temperature_rate"), Some(0.5));
        assert_eq!(s.get("goal_bias"), Some(0.1));
        assert_eq!(combinations(&[]), vec![Vec::new()]);
    }

    #[test]
    fn refusals_name_the_parameter() {
        let e = Sweep::parse("no_such=1").unwrap_err().to_string();
        assert!(e.contains("no_such") && e.contains("known"), "{e}");
        let e = Sweep::parse("goal_bias=0.1,7").unwrap_err().to_string();
        assert!(e.starts_with("goal_bias:") && e.contains('7'), "{e}");
        assert!(matches!(
            Sweep::parse("goal_bias"),
            Err(SweepError::Form(_))
        ));
        assert!(matches!(
            Sweep::parse("goal_bias=0.1,,0.2"),
            Err(SweepError::Form(_))
        ));
        assert!(matches!(
            Sweep::parse("goal_bias=0.1,0.1"),
            Err(SweepError::Repeated { .. })
        ));
        assert!(matches!(
            Sweep::parse_all(&["goal_bias=0.1".into(), "goal_bias=0.2".into()]),
            Err(SweepError::Twice(_))
        ));
    }
}
