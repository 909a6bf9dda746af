//! `flycrane bench merge`: the folders of one benchmark's shards (or of any split of its
//! runs) made into the one benchmark a single machine would have run. They must share one
//! definition (shards aside), hold no run twice, and together hold every run; otherwise
//! the merge is refused, naming the folder that differs, the run held twice, or the runs
//! and shards missing.

use super::Record;
use super::definition::Bench;
use super::runs::RunId;
use std::collections::{BTreeSet, HashMap};
use std::path::PathBuf;

/// Runs named in full in a message before the rest are counted.
const NAMED: usize = 10;

/// Why folders cannot be merged.
#[derive(Debug, thiserror::Error)]
pub enum MergeError {
    /// Nothing to merge.
    #[error("name at least one benchmark folder to merge")]
    Nothing,
    /// A folder of another benchmark.
    #[error("{} is not part of the benchmark in {}: {difference}", dir.display(), first.display())]
    Different {
        /// The first folder.
        first: PathBuf,
        /// The folder that differs.
        dir: PathBuf,
        /// How, in words.
        difference: String,
    },
    /// A run in two folders.
    #[error("run ({run}) is in both {} and {}: merge each run once", a.display(), b.display())]
    Overlap {
        /// The run.
        run: String,
        /// One folder.
        a: PathBuf,
        /// The other.
        b: PathBuf,
    },
    /// Runs no folder holds.
    #[error("{count} of {total} runs are missing{shards}: {named}")]
    Missing {
        /// How many.
        count: usize,
        /// Runs in the benchmark.
        total: usize,
        /// The shards no folder was given for, in words (empty when not known).
        shards: String,
        /// The first few, named.
        named: String,
    },
}

/// Merges `parts` (each folder's path, definition and records): the benchmark without a
/// shard, and every record in run-list order.
pub fn merge(
    parts: Vec<(PathBuf, Bench, Vec<Record>)>,
) -> Result<(Bench, Vec<Record>), MergeError> {
    let Some((first_dir, first, _)) = parts.first() else {
        return Err(MergeError::Nothing);
    };
    let (first_dir, mut bench) = (first_dir.clone(), first.clone());
    for (dir, b, _) in &parts[1..] {
        if let Some(difference) = bench.difference(b, false) {
            return Err(MergeError::Different {
                first: first_dir,
                dir: dir.clone(),
                difference,
            });
        }
    }
    let shards: Vec<_> = parts.iter().map(|(_, b, _)| b.shard).collect();
    let mut owner: HashMap<RunId, PathBuf> = HashMap::new();
    let mut records = Vec::new();
    for (dir, _, rs) in parts {
        for r in rs {
            if let Some(a) = owner.insert(r.id(), dir.clone()) {
                return Err(MergeError::Overlap {
                    run: bench.describe(r.id()),
                    a,
                    b: dir,
                });
            }
            records.push(r);
        }
    }
    let all = bench.all_runs();
    let missing: Vec<RunId> = all
        .iter()
        .copied()
        .filter(|id| !owner.contains_key(id))
        .collect();
    if !missing.is_empty() {
        let mut named: Vec<String> = missing
            .iter()
            .take(NAMED)
            .map(|&id| bench.describe(id))
            .collect();
        if missing.len() > NAMED {
            named.push(format!("and {} more", missing.len() - NAMED));
        }
        return Err(MergeError::Missing {
            count: missing.len(),
            total: all.len(),
            shards: missing_shards(&shards),
            named: named.join("; "),
        });
    }
    records.sort_by_key(Record::id);
    bench.shard = None;
    Ok((bench, records))
}

/// The shards of N that no folder was, in words (` (shards 2/4, 3/4 not given)`), when
/// every folder is a shard of the same N.
fn missing_shards(shards: &[Option<super::Shard>]) -> String {
    let Some(Some(first)) = shards.first() else {
        return String::new();
    };
    if shards
        .iter()
        .any(|s| s.map(|s| s.count) != Some(first.count))
    {
        return String::new();
    }
    let given: BTreeSet<u32> = shards.iter().flatten().map(|s| s.index).collect();
    let absent: Vec<String> = (1..=first.count)
        .filter(|k| !given.contains(k))
        .map(|k| format!("{k}/{}", first.count))
        .collect();
    match absent.len() {
        0 => String::new(),
        1 => format!(" (shard {} not given)", absent[0]),
        _ => format!(" (shards {} not given)", absent.join(", ")),
    }
}
