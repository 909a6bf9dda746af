//! A benchmark's folder (`bench --out DIR`), kept so that no finished run is lost.
//!
//! - `bench.json`: the [`Bench`] definition, written whole when the benchmark begins.
//! - `records.jsonl`: one JSON line per finished run, everything it produced (its Fig. 6
//!   profile and its best cost over time included): the folder's truth, read back by
//!   `--resume` and `bench merge`.
//! - `runs.csv`: one whole CSV row per finished run, appended as it finishes, rewritten in
//!   run-list order when the benchmark ends.
//!
//! Each run's two lines are appended with one write each, the JSON line first, under one
//! lock. A process killed at any moment leaves whole lines, bar (on some file systems) a
//! write cut inside its page boundary; reopening drops such a torn last line, and rewrites
//! `runs.csv` from the records, so the two files always agree after a resume.

use super::definition::{Bench, FORMAT};
use super::runs::RunId;
use super::{Record, csv_header, csv_row};
use std::collections::HashSet;
use std::fs::{File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// The definition's file.
pub const MANIFEST: &str = "bench.json";
/// The records' file.
pub const RECORDS: &str = "records.jsonl";
/// The CSV of runs.
pub const RUNS_CSV: &str = "runs.csv";

/// Why a benchmark folder cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum StoreError {
    /// Reading or writing a file failed.
    #[error("{}: {error}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// Why.
        error: std::io::Error,
    },
    /// A file written whole could not be written.
    #[error(transparent)]
    Output(#[from] flycrane_core::output::OutputError),
    /// A fresh benchmark aimed at a folder that holds one.
    #[error(
        "{} holds a benchmark already ({runs} runs finished): add --resume to finish it, or choose another --out",
        dir.display()
    )]
    Occupied {
        /// The folder.
        dir: PathBuf,
        /// Its finished runs.
        runs: usize,
    },
    /// `--resume` with another definition.
    #[error(
        "cannot resume the benchmark in {}: {difference}; start a new one in another folder",
        dir.display()
    )]
    Changed {
        /// The folder.
        dir: PathBuf,
        /// What differs, in words.
        difference: String,
    },
    /// A file that is not what this program writes.
    #[error("{}: {why}", path.display())]
    Corrupt {
        /// The file (with its line where there is one).
        path: PathBuf,
        /// What is wrong.
        why: String,
    },
}

fn io(path: &Path) -> impl Fn(std::io::Error) -> StoreError + '_ {
    move |error| StoreError::Io {
        path: path.to_path_buf(),
        error,
    }
}

/// A benchmark folder open for appending.
pub struct Folder {
    dir: PathBuf,
    bench: Bench,
    checkpoints: Vec<f64>,
    files: Mutex<(File, File)>,
}

impl Folder {
    /// Opens `dir` for `bench` (created if missing) with the runs it holds already.
    /// Without `resume`, a folder holding a benchmark is refused; with it, the folder's
    /// definition must equal `bench` (a folder with none starts afresh).
    pub fn open(
        dir: &Path,
        bench: &Bench,
        resume: bool,
    ) -> Result<(Self, Vec<Record>), StoreError> {
        std::fs::create_dir_all(dir).map_err(io(dir))?;
        let manifest = dir.join(MANIFEST);
        let mut held = Vec::new();
        if manifest.exists() {
            let (old, records) = read(dir)?;
            if !resume {
                return Err(StoreError::Occupied {
                    dir: dir.to_path_buf(),
                    runs: records.len(),
                });
            }
            if let Some(difference) = old.difference(bench, true) {
                return Err(StoreError::Changed {
                    dir: dir.to_path_buf(),
                    difference,
                });
            }
            held = records;
        } else {
            let text = serde_json::to_string_pretty(bench).map_err(|e| StoreError::Corrupt {
                path: manifest.clone(),
                why: e.to_string(),
            })?;
            whole(&manifest, text.as_bytes())?;
        }
        let checkpoints = bench.checkpoints();
        let records_path = dir.join(RECORDS);
        rewrite_records(&records_path, &held)?;
        let csv_path = dir.join(RUNS_CSV);
        write_csv(&csv_path, bench, &checkpoints, &held)?;
        let append = |p: &Path| OpenOptions::new().append(true).open(p).map_err(io(p));
        let files = (append(&records_path)?, append(&csv_path)?);
        Ok((
            Self {
                dir: dir.to_path_buf(),
                bench: bench.clone(),
                checkpoints,
                files: Mutex::new(files),
            },
            held,
        ))
    }

    /// Appends a finished run: its JSON line, then its CSV row, one write each.
    pub fn append(&self, record: &Record) -> Result<(), StoreError> {
        let mut json = serde_json::to_string(record).map_err(|e| StoreError::Corrupt {
            path: self.dir.join(RECORDS),
            why: e.to_string(),
        })?;
        json.push('\n');
        let row = csv_row(&self.bench, record, &self.checkpoints);
        let mut files = self.files.lock().unwrap_or_else(|e| e.into_inner());
        files
            .0
            .write_all(json.as_bytes())
            .map_err(io(&self.dir.join(RECORDS)))?;
        files
            .1
            .write_all(row.as_bytes())
            .map_err(io(&self.dir.join(RUNS_CSV)))?;
        Ok(())
    }

    /// Holds the files still (no append can start or be cut) until the process exits: for
    /// a second Ctrl-C, which ends the program at once.
    pub fn hold(&self) -> std::sync::MutexGuard<'_, (File, File)> {
        self.files.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Rewrites `runs.csv` whole from `records`, in run-list order.
    pub fn finish(&self, records: &[Record]) -> Result<(), StoreError> {
        let _held = self.hold();
        write_csv(
            &self.dir.join(RUNS_CSV),
            &self.bench,
            &self.checkpoints,
            records,
        )
    }
}

/// The definition and the records of the benchmark in `dir` (records in run-list order,
/// each with its entry's settings; a torn last line dropped, a run held twice kept once).
pub fn read(dir: &Path) -> Result<(Bench, Vec<Record>), StoreError> {
    let manifest = dir.join(MANIFEST);
    let text = std::fs::read_to_string(&manifest).map_err(io(&manifest))?;
    let bench: Bench = serde_json::from_str(&text).map_err(|e| StoreError::Corrupt {
        path: manifest.clone(),
        why: format!("not a benchmark definition: {e}"),
    })?;
    if bench.format != FORMAT {
        return Err(StoreError::Corrupt {
            path: manifest,
            why: format!("format {} (this program reads {FORMAT})", bench.format),
        });
    }
    let records = read_records(&dir.join(RECORDS), &bench)?;
    Ok((bench, records))
}

/// The records in `path` that belong to `bench`'s shard.
fn read_records(path: &Path, bench: &Bench) -> Result<Vec<Record>, StoreError> {
    let text = match std::fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => String::new(),
        Err(e) => return Err(io(path)(e)),
    };
    let mine: HashSet<RunId> = bench.my_runs().into_iter().collect();
    let mut seen = HashSet::new();
    let mut records = Vec::new();
    let lines: Vec<&str> = text.split_inclusive('\n').collect();
    for (k, line) in lines.iter().enumerate() {
        let last = k + 1 == lines.len();
        if last && !line.ends_with('\n') {
            break; // torn by a kill
        }
        let mut r: Record = match serde_json::from_str(line) {
            Ok(r) => r,
            Err(_) if last => break,
            Err(e) => {
                return Err(StoreError::Corrupt {
                    path: PathBuf::from(format!("{}:{}", path.display(), k + 1)),
                    why: e.to_string(),
                });
            }
        };
        let id = r.id();
        if !mine.contains(&id) {
            return Err(StoreError::Corrupt {
                path: PathBuf::from(format!("{}:{}", path.display(), k + 1)),
                why: format!("run ({}) is not one of this folder's", bench.describe(id)),
            });
        }
        if seen.insert(id) {
            r.settings = bench.scenes[id.scene].entries[id.entry].job.settings;
            records.push(r);
        }
    }
    records.sort_by_key(Record::id);
    Ok(records)
}

/// `records.jsonl` as exactly `records` (whole, through a temporary file).
fn rewrite_records(path: &Path, records: &[Record]) -> Result<(), StoreError> {
    let mut text = String::new();
    for r in records {
        let line = serde_json::to_string(r).map_err(|e| StoreError::Corrupt {
            path: path.to_path_buf(),
            why: e.to_string(),
        })?;
        text.push_str(&line);
        text.push('\n');
    }
    whole(path, text.as_bytes())
}

/// `runs.csv` as the header and `records`' rows (whole, through a temporary file).
fn write_csv(
    path: &Path,
    bench: &Bench,
    checkpoints: &[f64],
    records: &[Record],
) -> Result<(), StoreError> {
    let mut text = csv_header(checkpoints);
    for r in records {
        text.push_str(&csv_row(bench, r, checkpoints));
    }
    whole(path, text.as_bytes())
}

fn whole(path: &Path, bytes: &[u8]) -> Result<(), StoreError> {
    Ok(flycrane_core::output::write_whole(path, "--out", bytes)?)
}
