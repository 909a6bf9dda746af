//! The per-family report's maths, on hand-made records.

use super::*;
use crate::{BenchScene, First};
use flycrane_core::planner::metrics::PathMetrics;
use flycrane_core::planner::parameters::Settings;
use flycrane_core::planner::{Algorithm, Improvement};
use flycrane_core::planning::Job;

fn entry(name: &str) -> Entry {
    let settings = Settings {
        max_time_s: 60.0,
        ..Settings::default()
    };
    Entry {
        name: name.into(),
        job: Job::new(settings, Algorithm::Trrt, 1),
        swept: Vec::new(),
    }
}

fn bench(families: &[&str], entries: &[&str]) -> Bench {
    let scene = |k: usize, f: &str| BenchScene {
        name: format!("{f}-{k:03}"),
        source: format!("suite/{f}/{f}-{k:03}.toml"),
        contents: String::new(),
        length_unit: "m".into(),
        limits: None,
        entries: entries.iter().map(|e| entry(e)).collect(),
        family: Some(f.to_string()),
    };
    Bench {
        format: crate::definition::FORMAT,
        runs: 2,
        scenes: families
            .iter()
            .enumerate()
            .map(|(k, f)| scene(k, f))
            .collect(),
        swept: Vec::new(),
        shard: None,
    }
}

/// A run of scene `scene`, entry `entry`, seed `seed`: its first path at `first` s
/// with final MW `mw` (`None`: unsolved), improving `falls` times.
fn run(id: (usize, usize, u64), first: Option<f64>, mw: f64, falls: usize) -> Record {
    let (scene, entry, seed) = id;
    let fall = |k: usize| Improvement {
        time_s: first.unwrap_or(0.0) + k as f64,
        expansions: 0,
        nodes: 0,
        cost: mw + (falls - k) as f64,
    };
    Record {
        scene,
        entry,
        seed,
        solved: first.is_some(),
        time_s: 60.0,
        nodes: 10,
        expansions: 100,
        metrics: first.map(|_| PathMetrics {
            mechanical_work: mw,
            ..PathMetrics::default()
        }),
        profile: Vec::new(),
        settings: Settings::default(),
        first: first.map(|time_s| First {
            time_s,
            expansions: 10,
            mechanical_work: 2.0 * mw,
            smoothed_mechanical_work: Some(1.5 * mw),
        }),
        raw_mechanical_work: first.map(|_| mw),
        best_cost: first.map(|_| mw),
        progress: if first.is_some() {
            (0..=falls).map(fall).collect()
        } else {
            Vec::new()
        },
        counters: vec![("expansions".into(), 100)],
    }
}

/// Family `a` (two problems) and `b` (one), T-RRT and AT-RRT, seeds 1 and 2.
fn records() -> Vec<Record> {
    vec![
        run((0, 0, 1), Some(0.5), 4.0, 0),
        run((0, 0, 2), Some(5.0), 8.0, 0),
        run((1, 0, 1), Some(30.0), 2.0, 0),
        run((1, 0, 2), None, 0.0, 0),
        run((0, 1, 1), Some(0.2), 1.0, 3),
        run((0, 1, 2), Some(0.9), 2.0, 5),
        run((1, 1, 1), Some(20.0), 2.0, 1),
        run((1, 1, 2), Some(50.0), 1.0, 2),
        run((2, 0, 1), None, 0.0, 0),
        run((2, 0, 2), None, 0.0, 0),
        run((2, 1, 1), None, 0.0, 0),
        run((2, 1, 2), None, 0.0, 0),
    ]
}

fn of<'a>(report: &'a Report, family: &str, planner: &str) -> &'a FamilyRow {
    let found = report
        .rows
        .iter()
        .find(|r| r.family == family && r.planner == planner);
    found.expect("a row")
}

#[test]
fn solved_fractions_and_first_times_count_unsolved_runs() {
    let b = bench(&["a", "a", "b"], &["trrt", "atrrt"]);
    let report = report(&b, &records()).expect("families");
    assert_eq!(report.checkpoints, [1.0, 10.0, 60.0]);
    let trrt = of(&report, "a", "trrt");
    assert_eq!((trrt.problems, trrt.runs, trrt.solved), (2, 4, 3));
    assert_eq!(trrt.solved_at, [0.25, 0.5, 0.75]);
    // 0.5, 5, 30 and an unsolved run as +inf: the median is between 5 and 30.
    assert_eq!(trrt.median_first_s, 17.5);
    let atrrt = of(&report, "a", "atrrt");
    assert_eq!(atrrt.solved_at, [0.5, 0.5, 1.0]);
    assert_eq!(atrrt.improvements, Some(2.5));
    let b_row = of(&report, "b", "trrt");
    assert_eq!(b_row.median_first_s, f64::INFINITY);
    assert_eq!((b_row.final_mw, b_row.ratio), (None, None));
    let all = of(&report, ALL, "trrt");
    assert_eq!((all.problems, all.runs, all.solved), (3, 6, 3));
    assert_eq!(all.median_first_s, f64::INFINITY, "half the runs unsolved");
    let with_limit = |limit: f64| {
        let mut b = b.clone();
        for s in &mut b.scenes {
            for e in &mut s.entries {
                e.job.settings.max_time_s = limit;
            }
        }
        super::report(&b, &records()).expect("families").checkpoints
    };
    assert_eq!(with_limit(10.0), [1.0, 10.0]);
    assert!(with_limit(0.5).is_empty());
}

#[test]
fn mechanical_work_is_over_the_solved_runs_after_smoothing() {
    let b = bench(&["a", "a", "b"], &["trrt", "atrrt"]);
    let report = report(&b, &records()).expect("families");
    let trrt = of(&report, "a", "trrt");
    let spread = |median, mean| Some(Spread { median, mean });
    assert_eq!(trrt.final_mw, spread(4.0, 14.0 / 3.0));
    assert_eq!(trrt.first_mw, spread(6.0, 7.0));
    let mut old = records();
    for r in &mut old {
        if let Some(f) = &mut r.first {
            f.smoothed_mechanical_work = None;
        }
    }
    let report = super::report(&b, &old).expect("families");
    assert_eq!(of(&report, "a", "trrt").first_mw, None);
    assert!(markdown(&report).contains("| - | - |"));
}

#[test]
fn the_ratio_pairs_problems_and_seeds_both_solved() {
    let b = bench(&["a", "a", "b"], &["trrt", "atrrt"]);
    let report = report(&b, &records()).expect("families");
    let ratio = of(&report, "a", "atrrt").ratio.expect("pairs");
    // Pairs: 1/4, 2/8, 2/2 (scene 1 seed 2: T-RRT has no path).
    assert_eq!(ratio.pairs, 3);
    assert_eq!(ratio.median, 0.25);
    assert_eq!(ratio.of_means, 5.0 / 14.0);
    let own = of(&report, "a", "trrt").ratio.expect("pairs");
    assert_eq!((own.median, own.of_means, own.pairs), (1.0, 1.0, 3));
    assert_eq!(of(&report, "a", "atrrt").reference, "trrt");
}

#[test]
fn without_trrt_the_first_entry_is_the_reference() {
    let entries = [entry("rrt"), entry("atrrt"), entry("trrt")];
    assert_eq!(reference(&entries, 1), 2);
    assert_eq!(reference(&entries[..2], 1), 0);
    assert_eq!(divide(0.0, 0.0), 1.0);
    assert_eq!(divide(1.0, 0.0), f64::INFINITY);
}

#[test]
fn problems_no_planner_solved_are_listed_by_file() {
    let b = bench(&["a", "a", "b"], &["trrt", "atrrt"]);
    let report = report(&b, &records()).expect("families");
    let listed = Unsolved {
        family: "b".into(),
        file: "suite/b/b-002.toml".into(),
        runs: 4,
    };
    assert_eq!(report.unsolved, [listed]);
    let md = markdown(&report);
    assert!(md.contains("- suite/b/b-002.toml (b, 4 runs)"), "{md}");
    let header = md
        .lines()
        .find(|l| l.starts_with("| family"))
        .expect("a header");
    let columns = header.matches('|').count();
    for line in md.lines().filter(|l| l.starts_with('|')) {
        assert_eq!(line.matches('|').count(), columns, "{line}");
    }
    let csv = csv(&report);
    let width = csv.lines().next().expect("a header").split(',').count();
    assert!(csv.lines().all(|l| l.split(',').count() == width), "{csv}");
    assert_eq!(csv.lines().count(), 1 + 3 * 2);
}

#[test]
fn a_bench_without_families_has_no_report() {
    let mut b = bench(&["a"], &["trrt"]);
    b.scenes[0].family = None;
    assert!(report(&b, &[]).is_none());
    assert!(groups(&b).is_empty());
}

#[test]
fn runs_at_the_lower_bound_and_the_work_above_it_are_reported() {
    let b = bench(&["a", "a", "b"], &["trrt", "atrrt"]);
    let bounds = [Some(1.0), Some(1.0), None];
    let report = report_with_bounds(&b, &records(), &bounds).expect("families");
    let (trrt, atrrt) = (of(&report, "a", "trrt"), of(&report, "a", "atrrt"));
    // Above the bound: T-RRT 3, 7, 1; AT-RRT 0, 1, 1 and 0 (below it counts as at it).
    assert_eq!((trrt.at_bound, atrrt.at_bound), (Some(0.0), Some(0.5)));
    let excess = atrrt.excess_ratio.expect("pairs");
    assert_eq!(
        (excess.median, excess.of_means, excess.pairs),
        (1.0 / 7.0, 2.0 / 11.0, 3)
    );
    assert_eq!(of(&report, "b", "atrrt").at_bound, None);
    assert!(markdown(&report).contains("| 0.50 | 0.143 | 0.182 |"));
    assert_eq!(
        report_with_bounds(&b, &records(), &[]).map(|r| r.rows[1].at_bound),
        Some(None)
    );
}

#[test]
fn an_interrupted_benchmark_does_not_claim_the_problems_it_did_not_run() {
    let b = bench(&["a", "a", "b"], &["trrt", "atrrt"]);
    // Only the two problems of family a ran, and both were solved.
    let ran: Vec<Record> = records().into_iter().filter(|r| r.scene < 2).collect();
    let report = report(&b, &ran).expect("families");
    assert!(report.unsolved.is_empty());
    assert_eq!(report.not_run.len(), 1);
    assert_eq!(report.not_run[0].family, "b");
    let md = markdown(&report);
    assert!(!md.contains("Every problem was solved"), "{md}");
    assert!(md.contains("Every problem that ran was solved"), "{md}");
    assert!(md.contains("Not run (1 problem,"), "{md}");
    assert!(md.contains("families b."), "{md}");
}
