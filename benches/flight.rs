//! Criterion benchmarks of `flycrane fly`'s schedule (docs/performance.md §Flight): the
//! spline, its validity, the constraints at every grid point and TOPP-RA, from the path's
//! waypoints to the profile.
//!
//! - `schedule/rescue_13_waypoints`: the pinned T-RRT path of Rescue, seed 1 (smoothed).
//! - `schedule/rescue_50_waypoints`: the first 50 waypoints of Rescue's unsmoothed T-RRT path,
//!   seed 3 — target under 0.2 s.
//! - `sample_1khz/rescue_13_waypoints`: the same flight sampled every millisecond (what the
//!   report and the polynomials' check read).

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test or a benchmark: a failure should stop it, naming what failed"
)]

use criterion::{Criterion, criterion_group, criterion_main};
use flycrane::flight::Schedule;
use flycrane::kinds::FlyCraneProblem;
use flycrane::model::Configuration;
use flycrane::planner::Smoothing;
use flycrane::planner::Unobserved;
use flycrane::planning::{Job, read_path, run};
use flycrane::scene;
use flycrane::validity::Validator;
use std::hint::black_box;
use std::path::Path;

fn benches(c: &mut Criterion) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let scene =
        scene::load_file(&root.join("scenes/rescue.toml")).expect("scenes/rescue.toml loads");
    let problem = FlyCraneProblem::new(scene.clone());
    let validator = Validator::new(&scene);
    let text = std::fs::read_to_string(root.join("tests/fixtures/paths/rescue_trrt_1.json"))
        .expect("the pinned path");
    let pinned = read_path(&problem, &text).expect("a path JSON");
    let mut job = Job::for_problem(&problem, flycrane::planner::Algorithm::Trrt, 3);
    job.smoothing = Smoothing::None;
    let planned = run(&problem, &job, &mut Unobserved).expect("the planner starts");
    let raw: Vec<Configuration> = planned
        .path
        .expect("Rescue is solved")
        .into_iter()
        .take(50)
        .collect();
    assert_eq!(raw.len(), 50);
    let kappa = scene.dynamics.kappa;
    let mut group = c.benchmark_group("schedule");
    group.sample_size(20);
    for (name, path) in [
        ("rescue_13_waypoints", &pinned),
        ("rescue_50_waypoints", &raw),
    ] {
        group.bench_function(name, |b| {
            b.iter(|| {
                black_box(Schedule::new(&scene, &validator, path, kappa).expect("a schedule"))
            })
        });
    }
    group.finish();
    let schedule = Schedule::new(&scene, &validator, &pinned, kappa).expect("a schedule");
    let mut group = c.benchmark_group("sample_1khz");
    group.sample_size(10);
    group.bench_function("rescue_13_waypoints", |b| {
        b.iter(|| black_box(schedule.samples(&scene, 1000.0).len()))
    });
    group.finish();
}

criterion_group!(flight, benches);
criterion_main!(flight);
