//! Benchmarks that lose nothing: SIGINT and `kill -9` at random moments, then `--resume`,
//! give the runs of an uninterrupted benchmark; a changed scene is refused; sweeps run the
//! product of their values; shards merge into the whole, and a missing shard is named.

use crate::common::{describe, flycrane, manifest_dir, run, text};
use assert_cmd::cargo::cargo_bin;
use rand::{RngExt, SeedableRng};
use std::collections::BTreeSet;
use std::path::Path;
use std::process::{Child, Stdio};
use std::time::{Duration, Instant};

/// A benchmark of two fast cost-map scenes that takes a couple of seconds on two threads.
const BENCH: [&str; 9] = [
    "bench",
    "scenes/narrow_valley.toml",
    "scenes/ridges.toml",
    "--runs",
    "150",
    "--planners",
    "rrt,trrt",
    "--threads",
    "2",
];

/// runs.csv's columns that depend on the clock, not on the seed.
fn timed(column: &str) -> bool {
    column.contains("time") || column.starts_with("best_cost_at_")
}

/// runs.csv's rows without their clock columns, as a set (order aside); every line checked
/// to be whole (the header's number of fields, and the file ending with a newline).
pub fn rows(dir: &Path) -> BTreeSet<String> {
    let csv = std::fs::read_to_string(dir.join("runs.csv")).expect("runs.csv");
    assert!(csv.is_empty() || csv.ends_with('\n'), "a torn last line");
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().expect("a header").split(',').collect();
    lines
        .map(|l| {
            let fields: Vec<&str> = l.split(',').collect();
            assert_eq!(fields.len(), header.len(), "a partial row: {l}");
            fields
                .iter()
                .zip(&header)
                .filter(|(_, h)| !timed(h))
                .map(|(f, _)| *f)
                .collect::<Vec<_>>()
                .join(",")
        })
        .collect()
}

/// `flycrane ARGS --out DIR`, run to its end, which must be a success; the rows of its
/// runs.csv ([`rows`]).
pub fn finished_rows(args: &[&str], dir: &Path) -> BTreeSet<String> {
    let out = flycrane()
        .args(args)
        .arg("--out")
        .arg(dir)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", describe(&out));
    rows(dir)
}

fn spawn(args: &[&str], out: &Path) -> Child {
    std::process::Command::new(cargo_bin("flycrane"))
        .current_dir(manifest_dir())
        .args(args)
        .arg("--out")
        .arg(out)
        .arg("--quiet")
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("flycrane starts")
}

fn signal(child: &Child, name: &str) {
    let ok = std::process::Command::new("kill")
        .args([name, &child.id().to_string()])
        .status()
        .expect("kill runs");
    assert!(ok.success());
}

/// Waits until the benchmark in `dir` has stored its first run, or `child` has ended.
fn started(child: &mut Child, dir: &Path) {
    let t = Instant::now();
    while std::fs::metadata(dir.join("records.jsonl")).map_or(true, |m| m.len() == 0) {
        if child.try_wait().expect("wait").is_some() {
            return;
        }
        assert!(
            t.elapsed() < Duration::from_secs(60),
            "the benchmark does not start"
        );
        std::thread::sleep(Duration::from_millis(5));
    }
}

/// Waits for `child`, at most a minute; its exit code (`None`: killed by a signal).
fn wait(child: &mut Child) -> (Option<i32>, String) {
    let t = Instant::now();
    loop {
        if let Some(status) = child.try_wait().expect("wait") {
            let mut err = String::new();
            if let Some(mut e) = child.stderr.take() {
                let _ = std::io::Read::read_to_string(&mut e, &mut err);
            }
            return (status.code(), err);
        }
        assert!(t.elapsed() < Duration::from_secs(60), "the benchmark hangs");
        std::thread::sleep(Duration::from_millis(10));
    }
}

#[test]
fn interrupted_benchmarks_resume_to_the_uninterrupted_result() {
    let tmp = tempfile::tempdir().expect("a temporary folder");
    let want = finished_rows(
        &[&BENCH[..], &["-q"]].concat(),
        &tmp.path().join("reference"),
    );
    assert_eq!(want.len(), 600);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(18);
    for (trial, how) in ["-INT", "-KILL", "-INT", "-KILL", "-TERM", "twice"]
        .iter()
        .enumerate()
    {
        let dir = tmp.path().join(format!("trial{trial}"));
        let pause = Duration::from_millis(rng.random_range(0..900));
        interrupt_then_resume(&BENCH, &dir, how, pause, &want);
    }
}

/// Starts `args`'s benchmark in `dir`, stops it `pause` after its first stored run (`how`:
/// a signal for `kill`, or `twice` for two SIGINTs), checks what it kept, then resumes it
/// and checks that its rows are `want`, the uninterrupted benchmark's.
pub fn interrupt_then_resume(
    args: &[&str],
    dir: &Path,
    how: &str,
    pause: Duration,
    want: &BTreeSet<String>,
) {
    let mut child = spawn(args, dir);
    // Once a run is stored, the benchmark watches for signals (before, a signal finds
    // the program starting up); then a moment of the rest.
    started(&mut child, dir);
    std::thread::sleep(pause);
    match how {
        "twice" => {
            signal(&child, "-INT");
            std::thread::sleep(Duration::from_millis(20));
            signal(&child, "-INT");
        }
        s => signal(&child, s),
    }
    let (code, err) = wait(&mut child);
    match (how, code) {
        (_, Some(0)) => {} // it had finished
        ("-KILL", c) => assert_eq!(c, None, "{err}"),
        (_, c) => {
            assert_eq!(c, Some(130), "{how}: {err}");
            if how != "twice" {
                assert!(err.contains("runs missing"), "{err}");
                assert!(dir.join("table.md").exists());
            }
        }
    }
    let partial = rows(dir);
    assert!(partial.is_subset(want), "{how}: rows that no full run has");
    let resumed = finished_rows(&[args, &["--resume", "-q"]].concat(), dir);
    assert_eq!(&resumed, want, "{how}: resumed ≠ uninterrupted");
}

#[test]
fn a_changed_scene_or_parameter_is_refused_on_resume() {
    let tmp = tempfile::tempdir().unwrap();
    let scene = tmp.path().join("ridges.toml");
    let original = std::fs::read_to_string(manifest_dir().join("scenes/ridges.toml")).unwrap();
    std::fs::write(&scene, &original).unwrap();
    let dir = tmp.path().join("b");
    let (s, d) = (scene.to_str().unwrap(), dir.to_str().unwrap());
    let out = run(&["bench", s, "--runs", "3", "--out", d, "-q"]);
    assert!(out.status.success(), "{}", describe(&out));
    let again = run(&["bench", s, "--runs", "3", "--out", d, "-q"]);
    assert_eq!(again.status.code(), Some(2));
    assert!(
        text(&again.stderr).contains("--resume"),
        "{}",
        describe(&again)
    );
    let other = run(&[
        "bench",
        s,
        "--runs",
        "3",
        "--out",
        d,
        "-q",
        "--resume",
        "--goal-bias",
        "0.2",
    ]);
    assert_eq!(other.status.code(), Some(2));
    assert!(
        text(&other.stderr).contains("goal_bias"),
        "{}",
        describe(&other)
    );
    std::fs::write(&scene, format!("{original}\n# edited\n")).unwrap();
    let changed = run(&["bench", s, "--runs", "3", "--out", d, "-q", "--resume"]);
    assert_eq!(changed.status.code(), Some(2), "{}", describe(&changed));
    assert!(
        text(&changed.stderr).contains("is not the file it was"),
        "{}",
        describe(&changed)
    );
    assert_eq!(rows(&dir).len(), 6, "a refused resume touched the runs");
}

#[test]
fn sweeps_run_the_product_and_shards_merge_into_the_whole() {
    let tmp = tempfile::tempdir().unwrap();
    let args = [
        "bench",
        "scenes/ridges.toml",
        "--runs",
        "4",
        "--planners",
        "rrt,trrt",
        "--sweep",
        "goal_bias=0,0.1,0.3",
        "--sweep",
        "step=0.2,0.4",
        "-q",
    ];
    let whole = tmp.path().join("whole");
    let all = finished_rows(&args, &whole);
    assert_eq!(
        all.len(),
        2 * 3 * 2 * 4,
        "planners × values × values × runs"
    );
    let table = std::fs::read_to_string(whole.join("table.md")).unwrap();
    assert!(
        table.starts_with("| scene | planner | goal_bias | step |"),
        "{table}"
    );
    assert_eq!(
        table
            .lines()
            .filter(|l| l.starts_with("| Ridges |"))
            .count(),
        2 * 12
    );
    for name in ["sweep_goal_bias.png", "sweep_step.png"] {
        let png = image::open(whole.join(name)).expect(name);
        assert!(png.width() > 500);
    }
    let shards: Vec<_> = (1..=3)
        .map(|k| tmp.path().join(format!("shard{k}")))
        .collect();
    for (k, dir) in shards.iter().enumerate() {
        let shard = format!("{}/3", k + 1);
        let out = flycrane()
            .args(args)
            .args(["--shard", &shard, "--out"])
            .arg(dir)
            .output()
            .unwrap();
        assert!(out.status.success(), "{}", describe(&out));
    }
    let sizes: Vec<usize> = shards.iter().map(|d| rows(d).len()).collect();
    assert_eq!(sizes, [16, 16, 16]);
    let merged = tmp.path().join("merged");
    let gap = flycrane()
        .args(["bench", "merge"])
        .args([&shards[0], &shards[2]])
        .arg("--out")
        .arg(&merged)
        .output()
        .unwrap();
    assert_eq!(gap.status.code(), Some(2), "{}", describe(&gap));
    let e = text(&gap.stderr);
    assert!(
        e.contains("16 of 48 runs are missing") && e.contains("shard 2/3"),
        "{e}"
    );
    assert!(
        e.contains("Ridges, rrt goal_bias=0 step=0.2, seed 2"),
        "{e}"
    );
    let overlap = flycrane()
        .args(["bench", "merge"])
        .args([&shards[0], &shards[1], &shards[2], &whole])
        .arg("--out")
        .arg(tmp.path().join("twice"))
        .output()
        .unwrap();
    assert_eq!(overlap.status.code(), Some(2));
    assert!(
        text(&overlap.stderr).contains("is in both"),
        "{}",
        describe(&overlap)
    );
    let out = flycrane()
        .args(["bench", "merge"])
        .args(&shards)
        .arg("--out")
        .arg(&merged)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", describe(&out));
    assert_eq!(rows(&merged), all);
    let without_times = |dir: &Path| {
        let t = std::fs::read_to_string(dir.join("table.md")).unwrap();
        t.lines()
            .take_while(|l| !l.is_empty())
            .map(|l| l.split('|').take(9).collect::<Vec<_>>().join("|"))
            .collect::<Vec<_>>()
    };
    assert_eq!(without_times(&merged), without_times(&whole));
}

#[test]
fn a_torn_last_record_is_dropped_and_a_bad_one_named() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("b");
    let d = dir.to_str().unwrap();
    let args = [
        "bench",
        "scenes/ridges.toml",
        "--runs",
        "4",
        "--planners",
        "trrt",
        "-q",
        "--out",
        d,
    ];
    let out = run(&args);
    assert!(out.status.success(), "{}", describe(&out));
    let want = rows(&dir);
    let records = dir.join("records.jsonl");
    let text_of = std::fs::read_to_string(&records).unwrap();
    let lines: Vec<&str> = text_of.lines().collect();
    // A kill in the middle of the last write: half a line, no newline.
    let torn = format!(
        "{}\n{}",
        lines[..3].join("\n"),
        &lines[3][..lines[3].len() / 2]
    );
    std::fs::write(&records, torn).unwrap();
    let resumed = run(&[&args[..], &["--resume"]].concat());
    assert!(resumed.status.success(), "{}", describe(&resumed));
    assert!(
        text(&resumed.stderr).contains("3 of 4 runs done"),
        "{}",
        describe(&resumed)
    );
    assert_eq!(rows(&dir), want);
    // A line that is no record, not at the end: refused, naming the file and line.
    let text_of = std::fs::read_to_string(&records).unwrap();
    let mut lines: Vec<&str> = text_of.lines().collect();
    lines[1] = "{\"scene\": \"oops\"}";
    std::fs::write(&records, lines.join("\n") + "\n").unwrap();
    let refused = run(&[&args[..], &["--resume"]].concat());
    assert_eq!(refused.status.code(), Some(2), "{}", describe(&refused));
    assert!(
        text(&refused.stderr).contains("records.jsonl:2"),
        "{}",
        describe(&refused)
    );
}
