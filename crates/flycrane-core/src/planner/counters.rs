//! What a planner counts ([`Counters`]): the three counters every planner shares (its
//! expansions X, the nodes it added, the extensions or samples that were invalid) and the ones
//! it names itself (T-RRT's `downhill`, `uphill_rejected`, …; a roadmap's `edges_refused`).
//! The tools show them all by name, in the planner's order: `plan`'s summary, the path JSON's
//! `stats.counters`, `runs.csv`, the viewer's side panel. No tool knows which planner counted
//! what.
//!
//! A planner names its counters once, as a list of names, and bumps one by its place in the
//! list ([`Counter::at`]): an array index, as cheap as a struct field in the expansion loop.

use serde::ser::{Serialize, SerializeMap, Serializer};
use std::ops::{Index, IndexMut};

/// The most counters of its own a planner may name.
pub const MAX_OWN: usize = 16;

/// The counters every planner has, by the names the tools show them under.
pub const SHARED: [&str; 3] = ["expansions", "added", "invalid"];

/// One of a planner's own counters: its place in the list of names the planner gave
/// [`Counters::named`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Counter(usize);

impl Counter {
    /// The counter at place `i` of the planner's list (below [`MAX_OWN`]).
    pub const fn at(i: usize) -> Self {
        assert!(i < MAX_OWN, "a planner names at most MAX_OWN counters");
        Self(i)
    }
}

/// Counters of what a planner has done so far.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Counters {
    /// Iterations of the main loop (X): each step counts one.
    pub expansions: u64,
    /// Nodes added (the roots excluded).
    pub added: u64,
    /// Extensions, edges or samples found invalid.
    pub invalid: u64,
    names: &'static [&'static str],
    own: [u64; MAX_OWN],
}

impl Default for Counters {
    /// The shared counters alone, at zero.
    fn default() -> Self {
        Self::named(&[])
    }
}

impl Counters {
    /// Every counter at zero, with the planner's own under `names` (lower-case, distinct, not
    /// one of [`SHARED`], at most [`MAX_OWN`]; a planner's own test checks its list with
    /// [`Counters::check_names`]).
    pub const fn named(names: &'static [&'static str]) -> Self {
        assert!(
            names.len() <= MAX_OWN,
            "a planner names at most MAX_OWN counters"
        );
        Self {
            expansions: 0,
            added: 0,
            invalid: 0,
            names,
            own: [0; MAX_OWN],
        }
    }

    /// Why `names` cannot name a planner's counters, if it cannot: too many, a name that is
    /// empty, not lower-case snake case, shared or given twice.
    pub fn check_names(names: &[&str]) -> Result<(), String> {
        if names.len() > MAX_OWN {
            return Err(format!("{} counters: at most {MAX_OWN}", names.len()));
        }
        for (i, name) in names.iter().enumerate() {
            let snake = !name.is_empty()
                && name
                    .chars()
                    .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_');
            if !snake {
                return Err(format!(
                    "counter `{name}`: not a lower-case snake_case name"
                ));
            }
            if SHARED.contains(name) || names[..i].contains(name) {
                return Err(format!("counter `{name}` is named twice"));
            }
        }
        Ok(())
    }

    /// The planner's own counters, in its order, with their values.
    pub fn own(&self) -> impl Iterator<Item = (&'static str, u64)> + '_ {
        self.names.iter().copied().zip(self.own.iter().copied())
    }

    /// Every counter, the shared ones first, with their values.
    pub fn all(&self) -> impl Iterator<Item = (&'static str, u64)> + '_ {
        let shared = [self.expansions, self.added, self.invalid];
        SHARED.into_iter().zip(shared).chain(self.own())
    }

    /// The counter named `name`, if the planner has it.
    pub fn get(&self, name: &str) -> Option<u64> {
        self.all().find(|&(n, _)| n == name).map(|(_, v)| v)
    }
}

impl Index<Counter> for Counters {
    type Output = u64;

    fn index(&self, c: Counter) -> &u64 {
        &self.own[c.0]
    }
}

impl IndexMut<Counter> for Counters {
    fn index_mut(&mut self, c: Counter) -> &mut u64 {
        &mut self.own[c.0]
    }
}

/// One object, every counter by name (the path JSON's `stats.counters`).
impl Serialize for Counters {
    fn serialize<Z: Serializer>(&self, serializer: Z) -> Result<Z::Ok, Z::Error> {
        let mut map = serializer.serialize_map(Some(SHARED.len() + self.names.len()))?;
        for (name, value) in self.all() {
            map.serialize_entry(name, &value)?;
        }
        map.end()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const NAMES: &[&str] = &["hops", "skips"];
    const SKIPS: Counter = Counter::at(1);

    #[test]
    fn own_counters_are_named_bumped_and_listed_after_the_shared_ones() {
        let mut c = Counters::named(NAMES);
        c.expansions = 3;
        c[SKIPS] += 2;
        let all: Vec<_> = c.all().collect();
        let expected = [
            ("expansions", 3),
            ("added", 0),
            ("invalid", 0),
            ("hops", 0),
            ("skips", 2),
        ];
        assert_eq!(all, expected);
        assert_eq!(
            (c.get("skips"), c.get("expansions"), c.get("jumps")),
            (Some(2), Some(3), None)
        );
    }

    #[test]
    fn the_json_is_one_object_in_the_planners_order() {
        let mut c = Counters::named(NAMES);
        c.added = 1;
        c[Counter::at(0)] = 5;
        let json = serde_json::to_string(&c).unwrap();
        assert_eq!(
            json,
            r#"{"expansions":0,"added":1,"invalid":0,"hops":5,"skips":0}"#
        );
        assert_eq!(
            serde_json::to_string(&Counters::default())
                .unwrap()
                .matches(':')
                .count(),
            3
        );
    }

    #[test]
    fn bad_names_are_refused() {
        assert!(Counters::check_names(NAMES).is_ok());
        assert!(Counters::check_names(crate::planner::COUNTER_NAMES).is_ok());
        for bad in [
            &["Hops"][..],
            &["hops", "hops"],
            &["added"],
            &[""],
            &["a-b"],
        ] {
            assert!(Counters::check_names(bad).is_err(), "{bad:?}");
        }
        assert!(Counters::check_names(&["x"; MAX_OWN + 1]).is_err());
    }

    #[test]
    fn equal_counts_compare_equal() {
        let (mut a, mut b) = (Counters::named(NAMES), Counters::named(NAMES));
        a[SKIPS] += 1;
        assert_ne!(a, b);
        b[SKIPS] += 1;
        assert_eq!(a, b);
    }
}
