//! The Slurm job array, for real: a one-node Slurm (`scripts/slurm/one-node.sh`: Debian's
//! slurm-wlm and munge, as root) runs a 4-shard array of a small benchmark and the merge
//! job that depends on it (`scripts/slurm/submit.sh`), and the merged runs equal a
//! single-process benchmark of the same runs. The daemons are stopped at the end. Skipped
//! unless `FLYCRANE_SLURM=1` (`.ci/run` sets it).

use crate::bench_store::rows;
use crate::common::{describe, flycrane, manifest_dir, text};
use assert_cmd::cargo::cargo_bin;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

/// The one-node cluster, stopped when dropped.
struct Cluster {
    dir: PathBuf,
}

impl Cluster {
    fn start(dir: &Path) -> Self {
        let out = Command::new(manifest_dir().join("scripts/slurm/one-node.sh"))
            .arg("start")
            .arg(dir)
            .output()
            .expect("one-node.sh runs");
        let cluster = Self {
            dir: dir.to_path_buf(),
        };
        assert!(
            out.status.success(),
            "Slurm did not start: {}",
            describe(&out)
        );
        cluster
    }

    fn conf(&self) -> PathBuf {
        self.dir.join("slurm.conf")
    }

    /// `squeue`'s state of job `id` ("" once it has left the queue).
    fn state(&self, id: &str) -> String {
        let out = Command::new("squeue")
            .env("SLURM_CONF", self.conf())
            .args(["-h", "-o", "%T %r", "-j", id])
            .output()
            .expect("squeue runs");
        text(&out.stdout).trim().to_string()
    }
}

impl Drop for Cluster {
    fn drop(&mut self) {
        let _ = Command::new(manifest_dir().join("scripts/slurm/one-node.sh"))
            .arg("stop")
            .arg(&self.dir)
            .status();
    }
}

#[test]
fn a_job_array_of_shards_and_its_merge_equal_one_process() {
    if std::env::var("FLYCRANE_SLURM").as_deref() != Ok("1") {
        eprintln!("skipped: set FLYCRANE_SLURM=1 (root, slurm-wlm and munge installed)");
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let bench = [
        "scenes/ridges.toml",
        "scenes/narrow_valley.toml",
        "--runs",
        "10",
        "--planners",
        "rrt,trrt",
    ];
    let reference = tmp.path().join("reference");
    let started = Instant::now();
    let out = flycrane()
        .arg("bench")
        .args(bench)
        .args(["--threads", "2", "-q", "--out"])
        .arg(&reference)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", describe(&out));
    let single = started.elapsed();
    let cluster = Cluster::start(&tmp.path().join("cluster"));
    let results = tmp.path().join("slurm");
    let started = Instant::now();
    let submit = Command::new(manifest_dir().join("scripts/slurm/submit.sh"))
        .current_dir(manifest_dir())
        .env("SLURM_CONF", cluster.conf())
        .env("FLYCRANE", cargo_bin("flycrane"))
        .arg("4")
        .arg(&results)
        .args(bench)
        .output()
        .unwrap();
    assert!(submit.status.success(), "{}", describe(&submit));
    let ids = text(&submit.stdout);
    let (array, merge) = ids.trim().split_once(' ').expect("two job ids");
    loop {
        let (a, m) = (cluster.state(array), cluster.state(merge));
        if a.is_empty() && m.is_empty() {
            break;
        }
        assert!(
            !m.contains("DependencyNeverSatisfied"),
            "a shard failed: see {}",
            results.join("logs").display()
        );
        assert!(
            started.elapsed() < Duration::from_secs(180),
            "the jobs hang: array {a}, merge {m}"
        );
        std::thread::sleep(Duration::from_millis(200));
    }
    let cluster_time = started.elapsed();
    for k in 1..=4 {
        assert!(
            results.join(format!("shard-{k}/bench.json")).exists(),
            "shard {k} did not run"
        );
    }
    let merged = results.join("merged");
    assert!(
        merged.join("table.md").exists(),
        "the merge job did not run: see {}",
        results.join("logs").display()
    );
    assert_eq!(rows(&merged), rows(&reference));
    eprintln!(
        "one process (2 threads): {single:.2?}; 4 shards on Slurm, merged: {cluster_time:.2?}"
    );
}
