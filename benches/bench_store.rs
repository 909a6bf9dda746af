//! Criterion benchmark of what keeping a benchmark's runs costs (`cargo bench --bench
//! bench_store`): appending one finished run (its JSON line with a 100-step Fig. 6 profile
//! and its CSV row, one write each; target ≤ 1 ms), and reading back a folder of 1,000 runs
//! as `--resume` and `bench merge` do.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test or a benchmark: a failure should stop it, naming what failed"
)]

use criterion::{Criterion, criterion_group, criterion_main};
use flycrane::bench::definition::FORMAT;
use flycrane::bench::store::{self, Folder};
use flycrane::bench::{Bench, BenchScene, Entry, First, PROFILE_STEPS, Ranges, Record};
use flycrane::planner::metrics::PathMetrics;
use flycrane::planner::parameters::Settings;
use flycrane::planner::{Algorithm, Improvement};
use flycrane::planning::Job;
use std::hint::black_box;

/// A benchmark of one scene and one planner, 1,000 runs.
fn definition() -> Bench {
    let job = Job::new(Settings::default(), Algorithm::Trrt, 1);
    Bench {
        format: FORMAT,
        runs: 1000,
        scenes: vec![BenchScene {
            name: "Slot".into(),
            source: "scenes/slot.toml".into(),
            contents: String::new(),
            length_unit: "m".into(),
            limits: None,
            entries: vec![Entry {
                name: job.planner_name(),
                job,
                swept: Vec::new(),
            }],
            family: None,
        }],
        swept: Vec::new(),
        shard: None,
    }
}

/// A solved FlyCrane run as the bench records it.
fn record(seed: u64) -> Record {
    let x = seed as f64;
    Record {
        scene: 0,
        entry: 0,
        seed,
        solved: true,
        time_s: 1.17 + x * 1e-3,
        nodes: 26_669,
        expansions: 189_805,
        metrics: Some(PathMetrics {
            avg_cost: 2.3147e8,
            max_cost: 1.7328e9,
            mechanical_work: 1.6572e9 + x,
            integral_cost: 2.0824e9,
            length: 9.56,
        }),
        profile: (0..PROFILE_STEPS)
            .map(|k| Ranges::from([1.0 + k as f64 / 7.0, 9.5, 3.2, 18.7 - x * 1e-3]))
            .collect(),
        settings: Settings::default(),
        first: Some(First {
            time_s: 1.17,
            expansions: 189_805,
            mechanical_work: 1.6572e9,
            smoothed_mechanical_work: Some(1.6572e9),
        }),
        raw_mechanical_work: Some(1.6572e9),
        best_cost: Some(1.6572e9),
        progress: vec![Improvement {
            time_s: 1.17,
            expansions: 189_805,
            nodes: 26_669,
            cost: 1.6572e9,
        }],
        counters: vec![("expansions".into(), 189_805), ("added".into(), 26_667)],
    }
}

fn benches(c: &mut Criterion) {
    let bench = definition();
    let dir = tempfile::tempdir().expect("a temporary folder");
    let (folder, _) = Folder::open(dir.path(), &bench, false).expect("the folder opens");
    let one = record(1);
    c.bench_function("store/append one run", |b| {
        b.iter(|| folder.append(black_box(&one)).expect("appended"))
    });
    let full = tempfile::tempdir().expect("a temporary folder");
    let (folder, _) = Folder::open(full.path(), &bench, false).expect("the folder opens");
    for seed in 1..=1000 {
        folder.append(&record(seed)).expect("appended");
    }
    c.bench_function("store/read 1000 runs", |b| {
        b.iter(|| store::read(black_box(full.path())).expect("read"))
    });
}

criterion_group!(store_benches, benches);
criterion_main!(store_benches);
