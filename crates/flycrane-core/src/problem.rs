//! One problem abstraction: everything a subcommand or the viewer needs of a kind of scene,
//! behind the [`Problem`] trait. A problem is a loaded scene with its planning space, start
//! and goal, its parameter defaults (the scene's `[planner]` over the table), the state
//! parsed from command-line text, the `inspect` report, the path JSON's waypoints, the
//! validity verdict with its violations, the cost and Fig. 6's ranges the plots show. What a
//! kind looks like (its frames and camera) is no part of the core: the program's `views`
//! layer adds it.
//!
//! This module holds the trait and the types every kind shares; the kinds themselves (the
//! FlyCrane, the 2-D cost map) each live in their own module under `kinds`, which is also
//! the one place that picks the kind of a loaded scene. `plan`, `bench`, `check`, `inspect`,
//! `view` and `--render` are written once, generic over the trait. This module imports
//! nothing of `kinds`.

use crate::planner::Space;
use crate::planner::parameters::Settings;
use crate::ranges::{RangeLimits, Ranges};
use serde::Serialize;
use serde::de::DeserializeOwned;
use std::sync::Arc;

/// A planning state of problem `P`.
pub type StateOf<P> = <<P as Problem>::Space as Space>::State;

/// Whether one state is valid, its cost, and what it violates.
#[derive(Clone, Debug, PartialEq)]
pub struct Verdict {
    /// Valid: the planner may stand there.
    pub valid: bool,
    /// c(q) where the cost is defined (a colliding FlyCrane configuration still has one).
    pub cost: Option<f64>,
    /// Each failed constraint, in words (empty where valid).
    pub violations: Vec<String>,
    /// What the cost is made of, a line each (the FlyCrane's tightest margins).
    pub factors: Vec<String>,
    /// The same as numbers: the tightest margin of each kind of limit.
    pub margins: Vec<Margin>,
}

/// How close one state is to one limit: the tightest of a kind (the FlyCrane's tightest
/// cable or robot), a factor of its cost.
#[derive(Clone, Debug, PartialEq)]
pub struct Margin {
    /// What is limited (`cable`, `robot`).
    pub what: &'static str,
    /// Which one, from 1.
    pub index: usize,
    /// The quantity that comes near its limit (`lowest tension`, `thrust`).
    pub quantity: &'static str,
    /// Its value.
    pub value: f64,
    /// The limit's scene key (`tension_min`).
    pub limit_key: &'static str,
    /// The limit's value.
    pub limit: f64,
    /// How far the value is from the limit, on the safe side (positive where it holds).
    pub margin: f64,
    /// The unit of value, limit and margin.
    pub unit: &'static str,
}

/// What [`Problem::evaluate`] says of one state, besides its named quantities.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Evaluation {
    /// Valid: the planner may stand there (as `inspect`'s `valid`).
    pub valid: bool,
    /// The cost as `inspect` reports it, where it has one.
    pub cost: Option<f64>,
    /// Something touches (a FlyCrane's contact, a cost map's obstacle).
    pub collides: bool,
}

/// One named quantity [`Problem::evaluate`] writes per state (the FlyCrane's six tensions).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quantity {
    /// Its name (`tensions`).
    pub name: &'static str,
    /// How many numbers it has per state.
    pub width: usize,
    /// Its unit (`N`).
    pub unit: &'static str,
    /// What it is, in words.
    pub doc: &'static str,
}

/// Command-line text that is no state of the problem.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum StateError {
    /// The wrong number of comma-separated numbers.
    #[error("expected {expected} comma-separated numbers {syntax}, got {got}")]
    Count {
        /// How many the problem's states have.
        expected: usize,
        /// Their names, e.g. `x,y`.
        syntax: &'static str,
        /// How many were given.
        got: usize,
    },
    /// An item that is no finite number.
    #[error("item {item} (\"{text}\") is not a finite number")]
    NotFinite {
        /// 1-based.
        item: usize,
        /// As typed.
        text: String,
    },
}

/// `v` as `N` finite numbers named `syntax`.
pub fn exact_numbers<const N: usize>(
    v: &[f64],
    syntax: &'static str,
) -> Result<[f64; N], StateError> {
    let array: [f64; N] = v.try_into().map_err(|_| StateError::Count {
        expected: N,
        syntax,
        got: v.len(),
    })?;
    match array.iter().position(|x| !x.is_finite()) {
        Some(k) => Err(StateError::NotFinite {
            item: k + 1,
            text: array[k].to_string(),
        }),
        None => Ok(array),
    }
}

/// `text` as `N` comma-separated finite numbers named `syntax`.
pub fn parse_numbers<const N: usize>(
    text: &str,
    syntax: &'static str,
) -> Result<[f64; N], StateError> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    if parts.len() != N {
        return Err(StateError::Count {
            expected: N,
            syntax,
            got: parts.len(),
        });
    }
    let mut v = [0.0; N];
    for (k, p) in parts.iter().enumerate() {
        v[k] = p
            .parse()
            .ok()
            .filter(|x: &f64| x.is_finite())
            .ok_or_else(|| StateError::NotFinite {
                item: k + 1,
                text: p.to_string(),
            })?;
    }
    Ok(v)
}

/// A kind of scene, loaded: what every subcommand and the viewer plan on and draw.
pub trait Problem: Send + Sync + 'static {
    /// The planning space (shared by the worker, the smoothing thread and the UI).
    type Space: Space + 'static;
    /// `inspect`'s JSON for one state.
    type Report: Serialize;
    /// One waypoint of the path JSON (read back to play a saved path).
    type Waypoint: Serialize + DeserializeOwned;

    /// The scene's name.
    fn name(&self) -> &str;

    /// Where the scene came from (file or built-in name).
    fn source(&self) -> &str;

    /// The scene's file as the user named it; `None` for a scene read from no file (its
    /// source in angle brackets: `<built-in NAME>`, Python's `<string>` and `<numpy>`).
    fn file(&self) -> Option<&str> {
        let s = self.source();
        (!(s.starts_with('<') && s.ends_with('>'))).then_some(s)
    }

    /// The fingerprint of what a path's validity depends on (the path JSON's `scene_hash`,
    /// `crate::scene::fingerprint`).
    fn fingerprint(&self) -> &str;

    /// The scene's one-line description (may be empty).
    fn description(&self) -> &str;

    /// What `check` says the scene holds, a line each, after its name.
    fn summary(&self) -> Vec<String>;

    /// A word on the kind after `check`'s "loaded" (the cost map's), if any.
    fn kind_note(&self) -> Option<&'static str> {
        None
    }

    /// The cost's name in summaries (`normalized`, `paper`, the map's).
    fn cost_kind(&self) -> &'static str;

    /// What the cost's numbers mean, in one line, for summaries' legends (none by default).
    fn cost_meaning(&self) -> &'static str {
        ""
    }

    /// The planning space.
    fn space(&self) -> &Arc<Self::Space>;

    /// The scene's start and goal.
    fn ends(&self) -> [StateOf<Self>; 2];

    /// The table's defaults with the scene's `[planner]` values applied.
    fn settings(&self) -> Settings;

    /// The names of a state's numbers on the command line, e.g. `x,y`.
    fn state_syntax(&self) -> &'static str;

    /// A state from command-line text (`inspect --config`).
    fn parse_state(&self, text: &str) -> Result<StateOf<Self>, StateError>;

    /// `s` as the command line's numbers (`--config`'s order and units: degrees for angles),
    /// as many as [`Problem::state_syntax`] names.
    fn state_numbers(&self, s: &StateOf<Self>) -> Vec<f64>;

    /// The state whose command-line numbers are `v` (the inverse of
    /// [`Problem::state_numbers`]); an error where `v` has the wrong length or an item that is
    /// not finite.
    fn state_from_numbers(&self, v: &[f64]) -> Result<StateOf<Self>, StateError>;

    /// The quantities [`Problem::evaluate`] writes, in order (none by default).
    fn quantities(&self) -> &'static [Quantity] {
        &[]
    }

    /// Whether `s` is valid, its cost and whether it collides, with each of
    /// [`Problem::quantities`] written into `values` one after the other (NaN where it is not
    /// defined): the numbers of `inspect`'s report, without its words, and no allocation.
    /// `values` holds the quantities' widths summed.
    fn evaluate(&self, s: &StateOf<Self>, values: &mut [f64]) -> Evaluation;

    /// `inspect`'s report on `s`.
    fn inspect(&self, s: &StateOf<Self>) -> Self::Report;

    /// Whether `s` is valid, its cost and why not.
    fn verdict(&self, s: &StateOf<Self>) -> Verdict;

    /// `s` as a waypoint of the path JSON.
    fn waypoint(&self, s: &StateOf<Self>) -> Self::Waypoint;

    /// The state a waypoint of the path JSON describes.
    fn state_of(&self, w: &Self::Waypoint) -> StateOf<Self>;

    /// The cost the plots and the playback show at `s` (the FlyCrane's c(q) of its statics,
    /// collisions aside, as the paper's Fig. 6); `None` where it has none.
    fn cost(&self, s: &StateOf<Self>) -> Option<f64>;

    /// The tension and force ranges at `s`, where the problem has them (the FlyCrane's).
    fn ranges(&self, s: &StateOf<Self>) -> Option<Ranges>;

    /// The limits Fig. 6 draws the ranges against, where the problem has ranges.
    fn range_limits(&self) -> Option<RangeLimits>;

    /// The constraints `s` violates, in words (empty where it is valid).
    fn violations(&self, s: &StateOf<Self>) -> Vec<String> {
        self.verdict(s).violations
    }

    /// The unit of the space's distance, as the sliders and summaries show it (δ, the edge
    /// resolution, the path's length): metres for the FlyCrane, none for a cost map.
    fn length_unit(&self) -> &'static str {
        "m"
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_numbers_counts_and_checks_each_item() {
        assert_eq!(parse_numbers::<2>(" 1, -2.5 ", "x,y"), Ok([1.0, -2.5]));
        assert!(matches!(
            parse_numbers::<2>("1,2,3", "x,y"),
            Err(StateError::Count { got: 3, .. })
        ));
        let e = parse_numbers::<2>("1,inf", "x,y").unwrap_err();
        assert_eq!(e.to_string(), "item 2 (\"inf\") is not a finite number");
    }
}
