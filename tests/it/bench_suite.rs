//! `bench --suite DIR`: a suite's problems benched with their families; the per-family
//! report (families.md, families.csv) and its two pictures; OMPL's log one experiment per
//! problem; the Slurm job scripts' shards merging to the same report; a resume after SIGINT or `kill -9` giving
//! the uninterrupted result; a changed family refused on resume; a bad suite refused (exit
//! 2) naming the file. The suites are written here from cost-map scenes, so each bench
//! takes a moment; one small size-1 suite of narrow passages, made by `flycrane suite`, is
//! benched in full (the narrow-passage regression guard of issue 39).

use crate::bench_store::{finished_rows, interrupt_then_resume, rows};
use crate::common::{describe, flycrane, manifest_dir, text};
use assert_cmd::cargo::cargo_bin;
use std::path::{Path, PathBuf};
use std::time::Duration;

/// Writes a suite into `dir`: per problem its family and the repository's scene file it is
/// a copy of (as `<family>/<family>-<index:03>.toml`), and `suite.json`.
fn write_suite(dir: &Path, problems: &[(&str, &str)]) -> PathBuf {
    let mut listed = Vec::new();
    for (family, scene) in problems {
        let index = listed
            .iter()
            .filter(|p: &&serde_json::Value| p["family"] == *family)
            .count();
        let file = format!("{family}/{family}-{index:03}.toml");
        std::fs::create_dir_all(dir.join(family)).unwrap();
        std::fs::copy(manifest_dir().join(scene), dir.join(&file)).unwrap();
        listed.push(serde_json::json!({
            "family": family, "size": 0.5, "index": index, "seed": 100 + listed.len(), "file": file
        }));
    }
    let manifest = serde_json::json!({"version": 1, "seed": 1, "problems": listed});
    std::fs::write(dir.join("suite.json"), manifest.to_string()).unwrap();
    dir.to_path_buf()
}

/// Two families of two problems; the walled-off one no planner solves.
const SMALL: [(&str, &str); 4] = [
    ("valley", "scenes/narrow_valley.toml"),
    ("valley", "scenes/ridges.toml"),
    ("walled", "scenes/ridges.toml"),
    ("walled", "tests/fixtures/walled_off_costmap.toml"),
];

/// A small bench's flags: fast limits, three planners.
const FLAGS: [&str; 9] = [
    "--runs",
    "3",
    "--planners",
    "rrt,trrt,atrrt",
    "--max-time",
    "1",
    "--max-expansions",
    "3000",
    "-q",
];

/// families.csv's rows without the columns that depend on the clock.
fn report_rows(dir: &Path) -> Vec<String> {
    let csv = std::fs::read_to_string(dir.join("families.csv")).expect("families.csv");
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().expect("a header").split(',').collect();
    let timed = |h: &str| h.starts_with("solved_by_") || h.contains("time");
    lines
        .map(|l| {
            let fields = l.split(',').zip(&header).filter(|(_, h)| !timed(h));
            fields.map(|(f, _)| f).collect::<Vec<_>>().join(",")
        })
        .collect()
}

fn bench(suite: &Path, out: &Path, extra: &[&str]) -> std::process::Output {
    flycrane()
        .arg("bench")
        .arg("--suite")
        .arg(suite)
        .args(FLAGS)
        .args(extra)
        .arg("--out")
        .arg(out)
        .output()
        .expect("flycrane runs")
}

#[test]
fn a_suite_bench_reports_per_family_with_pictures() {
    let tmp = tempfile::tempdir().unwrap();
    let suite = write_suite(&tmp.path().join("suite"), &SMALL);
    let out = tmp.path().join("out");
    let log = tmp.path().join("bench.log");
    let done = bench(&suite, &out, &["--ompl-log", log.to_str().unwrap()]);
    assert!(done.status.success(), "{}", describe(&done));
    let stdout = text(&done.stdout);
    assert!(stdout.contains("| valley-000 | rrt |"), "{stdout}");
    assert!(stdout.contains("Per family"), "{stdout}");
    let md = std::fs::read_to_string(out.join("families.md")).unwrap();
    for want in ["| valley | trrt | 2 | 6 |", "| **all** | atrrt | 4 | 12 |"] {
        assert!(md.contains(want), "{want} in {md}");
    }
    assert!(md.contains("Problems no planner solved (1)"), "{md}");
    assert!(
        md.contains("walled/walled-001.toml (walled, 9 runs)"),
        "{md}"
    );
    assert_eq!(
        report_rows(&out).len(),
        3 * 3,
        "(2 families + all) × 3 planners"
    );
    for (name, width) in [("suite_success.png", 800), ("suite_mw.png", 900)] {
        let png = image::open(out.join(name)).expect(name);
        assert!(png.width() >= width, "{name}");
    }
    let definition = std::fs::read_to_string(out.join("bench.json")).unwrap();
    assert!(definition.contains("\"family\": \"walled\""));
    for problem in ["valley_000", "valley_001", "walled_000", "walled_001"] {
        let experiment = tmp.path().join(format!("bench_{problem}.log"));
        assert!(experiment.exists(), "{}", experiment.display());
    }
}

/// The small size-1 suite bench CI runs (issue 39): the tightest problem of each narrow
/// passage family the guide solves within a few seconds here, T-RRT racing two planners
/// (`--race 2`), every run bounded by expansions (not the clock), so the verdict is the same
/// on any machine. A planner change that loses a passage fails here.
#[test]
fn a_small_size_1_suite_of_narrow_passages_is_solved_racing_two_planners() {
    let tmp = tempfile::tempdir().unwrap();
    let suite = tmp.path().join("suite");
    let families = "window,slot,low_ceiling,forest,rubble";
    let made = flycrane()
        .args(["suite", "--size", "1", "--problems", "1", "--seed", "1"])
        .args(["--families", families, "--out"])
        .arg(&suite)
        .output()
        .expect("flycrane runs");
    assert!(made.status.success(), "{}", describe(&made));
    let out = tmp.path().join("out");
    let done = flycrane()
        .args(["bench", "--suite"])
        .arg(&suite)
        .args([
            "--planners",
            "trrt",
            "--runs",
            "1",
            "--race",
            "2",
            "--threads",
            "1",
        ])
        .args([
            "--max-expansions",
            "300000",
            "--max-time",
            "120",
            "-q",
            "--out",
        ])
        .arg(&out)
        .output()
        .expect("flycrane runs");
    assert!(done.status.success(), "{}", describe(&done));
    let csv = std::fs::read_to_string(out.join("families.csv")).expect("families.csv");
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().expect("a header").split(',').collect();
    let column = |name: &str| header.iter().position(|h| *h == name).expect(name);
    let (family, planner, solved) = (column("family"), column("planner"), column("solved"));
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    for f in families.split(',') {
        let row = rows
            .iter()
            .find(|r| r[family] == f)
            .unwrap_or_else(|| panic!("no row for {f} in {csv}"));
        assert_eq!(row[planner], "trrt-race2", "{csv}");
        assert_eq!(
            row[solved], "1",
            "{f} not solved in 300,000 expansions: {csv}"
        );
    }
}

/// Runs Slurm job script `script` (of scripts/slurm) as the task `task` of `tasks` would,
/// with `OUT` set to `out`.
fn job(script: &str, out: &Path, (task, tasks): (u32, u32), args: &[&str]) {
    let done = std::process::Command::new(manifest_dir().join("scripts/slurm").join(script))
        .current_dir(manifest_dir())
        .env("OUT", out)
        .env("FLYCRANE", cargo_bin("flycrane"))
        .env("SLURM_ARRAY_TASK_ID", task.to_string())
        .env("SLURM_ARRAY_TASK_COUNT", tasks.to_string())
        .args(args)
        .output()
        .expect("the job script runs");
    assert!(done.status.success(), "{script}: {}", describe(&done));
}

#[test]
fn the_slurm_jobs_shard_a_suite_and_merge_to_the_same_report() {
    let tmp = tempfile::tempdir().unwrap();
    let suite = write_suite(&tmp.path().join("suite"), &SMALL);
    let whole = tmp.path().join("whole");
    assert!(bench(&suite, &whole, &[]).status.success());
    let results = tmp.path().join("slurm");
    let mut args = vec!["--suite", suite.to_str().unwrap()];
    args.extend(FLAGS.iter().filter(|&&f| f != "-q"));
    for task in 1..=2 {
        job("bench-array.sbatch", &results, (task, 2), &args);
    }
    job("merge.sbatch", &results, (1, 1), &[]);
    let merged = results.join("merged");
    assert_eq!(rows(&merged), rows(&whole));
    assert_eq!(report_rows(&merged), report_rows(&whole));
    assert!(merged.join("suite_mw.png").exists());
}

#[test]
fn an_interrupted_suite_bench_resumes_to_the_uninterrupted_result() {
    let tmp = tempfile::tempdir().unwrap();
    let suite = write_suite(
        &tmp.path().join("suite"),
        &[
            ("valley", "scenes/narrow_valley.toml"),
            ("valley", "scenes/narrow_valley.toml"),
            ("ridges", "scenes/ridges.toml"),
            ("ridges", "scenes/ridges.toml"),
        ],
    );
    let suite = suite.to_str().unwrap();
    let args = [
        "bench",
        "--suite",
        suite,
        "--runs",
        "75",
        "--planners",
        "rrt,trrt",
        "--threads",
        "2",
    ];
    let reference = tmp.path().join("reference");
    let want = finished_rows(&[&args[..], &["-q"]].concat(), &reference);
    assert_eq!(want.len(), 4 * 2 * 75);
    for (how, pause) in [("-INT", 300), ("-KILL", 150)] {
        let dir = tmp.path().join(how.trim_start_matches('-'));
        interrupt_then_resume(&args, &dir, how, Duration::from_millis(pause), &want);
        assert_eq!(report_rows(&dir), report_rows(&reference), "{how}");
    }
}

#[test]
fn a_changed_family_is_refused_on_resume() {
    let tmp = tempfile::tempdir().unwrap();
    let suite = write_suite(&tmp.path().join("suite"), &SMALL[..2]);
    let out = tmp.path().join("out");
    assert!(bench(&suite, &out, &[]).status.success());
    let manifest = suite.join("suite.json");
    let renamed = std::fs::read_to_string(&manifest)
        .unwrap()
        .replace("\"family\":\"valley\"", "\"family\":\"gorge\"");
    std::fs::write(&manifest, renamed).unwrap();
    let refused = bench(&suite, &out, &["--resume"]);
    assert_eq!(refused.status.code(), Some(2), "{}", describe(&refused));
    let e = text(&refused.stderr);
    assert!(e.contains("family valley there, family gorge here"), "{e}");
}

#[test]
fn a_bad_suite_is_refused_naming_the_file() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    let empty = tmp.path().join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let refused = |suite: &Path, extra: &[&str], want: &str| {
        let r = bench(suite, &out, extra);
        assert_eq!(r.status.code(), Some(2), "{}", describe(&r));
        let e = text(&r.stderr);
        assert!(e.contains(want), "{want} in {e}");
        assert!(!out.join("bench.json").exists(), "nothing is begun");
    };
    let manifest = empty.join("suite.json").display().to_string();
    refused(&empty, &[], &manifest);
    std::fs::write(
        empty.join("suite.json"),
        "{\"version\": 1, \"problems\": 3}",
    )
    .unwrap();
    refused(&empty, &[], &format!("{manifest}: not a suite manifest"));
    std::fs::write(
        empty.join("suite.json"),
        "{\"version\": 1, \"seed\": 1, \"problems\": []}",
    )
    .unwrap();
    refused(&empty, &[], "lists no problems");
    let suite = write_suite(&tmp.path().join("suite"), &SMALL);
    std::fs::remove_file(suite.join("walled/walled-000.toml")).unwrap();
    let missing = suite.join("walled/walled-000.toml").display().to_string();
    refused(&suite, &[], &format!("{missing}, which is missing"));
    refused(&suite, &["scenes/ridges.toml"], "cannot be used with");
}
