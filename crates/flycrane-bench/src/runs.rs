//! The run list of a benchmark: every (scene, entry, seed) in one fixed order, and the
//! deterministic 1/N of it that a shard runs (`--shard K/N`). The order depends only on the
//! benchmark's definition, so a shard holds the same runs however often it is resumed, and
//! the shards of one benchmark hold every run exactly once.

use std::fmt;
use std::str::FromStr;

/// One run: which scene, which entry (a planner with one combination of swept values) and
/// which seed.
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize, serde::Deserialize,
)]
pub struct RunId {
    /// Index of the scene in the benchmark.
    pub scene: usize,
    /// Index of the entry in the scene's entries.
    pub entry: usize,
    /// The seed (1..=runs).
    pub seed: u64,
}

/// Every run of `scenes` scenes × `entries` entries × seeds `1..=runs`, scene by scene,
/// entry by entry, seed by seed.
pub fn run_list(scenes: usize, entries: usize, runs: u64) -> Vec<RunId> {
    (0..scenes)
        .flat_map(|scene| {
            (0..entries)
                .flat_map(move |entry| (1..=runs).map(move |seed| RunId { scene, entry, seed }))
        })
        .collect()
}

/// Shard `index` of `count` (`--shard K/N`, K counting from 1 as `sbatch --array=1-N`
/// does): the runs whose position in the run list is `K - 1` modulo `N`. Dealt round-robin,
/// so every shard gets a share of every scene and planner and the shards take about equally
/// long.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Shard {
    /// K, 1..=count.
    pub index: u32,
    /// N.
    pub count: u32,
}

impl Shard {
    /// Whether the run at `position` of the run list is this shard's.
    pub fn holds(&self, position: usize) -> bool {
        position % self.count as usize == (self.index - 1) as usize
    }

    /// This shard's runs of `list`, in order.
    pub fn select(&self, list: &[RunId]) -> Vec<RunId> {
        list.iter()
            .enumerate()
            .filter(|(k, _)| self.holds(*k))
            .map(|(_, r)| *r)
            .collect()
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

/// Why `--shard` text was refused.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ShardError {
    /// Not `K/N`.
    #[error("expected K/N (e.g. 2/8), got \"{0}\"")]
    Form(String),
    /// K or N out of range.
    #[error(
        "K must be within 1..=N and N at least 1 (K counts from 1, as sbatch --array=1-N does), got {0}"
    )]
    Range(String),
}

impl FromStr for Shard {
    type Err = ShardError;

    fn from_str(s: &str) -> Result<Self, ShardError> {
        let form = || ShardError::Form(s.to_string());
        let (k, n) = s.split_once('/').ok_or_else(form)?;
        let index: u32 = k.trim().parse().map_err(|_| form())?;
        let count: u32 = n.trim().parse().map_err(|_| form())?;
        if count == 0 || index == 0 || index > count {
            return Err(ShardError::Range(s.to_string()));
        }
        Ok(Self { index, count })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_partition_the_run_list() {
        let list = run_list(2, 3, 7);
        assert_eq!(list.len(), 42);
        for n in 1..=5u32 {
            let mut all: Vec<RunId> = (1..=n)
                .flat_map(|k| Shard { index: k, count: n }.select(&list))
                .collect();
            all.sort();
            let mut want = list.clone();
            want.sort();
            assert_eq!(all, want, "{n} shards");
        }
    }

    #[test]
    fn shard_text() {
        assert_eq!("2/8".parse(), Ok(Shard { index: 2, count: 8 }));
        assert!(matches!("0/8".parse::<Shard>(), Err(ShardError::Range(_))));
        assert!(matches!("9/8".parse::<Shard>(), Err(ShardError::Range(_))));
        assert!(matches!("2".parse::<Shard>(), Err(ShardError::Form(_))));
        assert!(matches!("a/b".parse::<Shard>(), Err(ShardError::Form(_))));
    }
}
