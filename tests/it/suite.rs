//! The problem suite (`flycrane suite`, `flycrane::suite`): generators are deterministic per
//! seed, every problem of every family is valid at every size, a problem's file loads back
//! to the scene that was drawn, and the command writes, refuses and names its errors.

use crate::common::{describe, flycrane, text};
use flycrane::kinds::{self, Kind, Visit};
use flycrane::model::{CraneParams, Vec3};
use flycrane::scene::load::DiskAssets;
use flycrane::scene::{Body, Scene, Shape};
use flycrane::suite::spec::{
    BodySpec, CostMapSpec, FlyCraneSpec, Platform, SceneBody, ShapeSpec, Wrench,
};
use flycrane::suite::{FAMILIES, Manifest, generate_problem};
use proptest::prelude::*;
use std::path::Path;

fn no_assets() -> DiskAssets {
    DiskAssets {
        dir: Default::default(),
    }
}

/// The ends' validity, judged through the library as `flycrane check` judges it.
struct EndsValid;

impl Visit for EndsValid {
    type Output = Result<(), String>;

    fn visit<K: Kind>(self, problem: K) -> Result<(), String> {
        for (label, end) in ["start", "goal"].iter().zip(problem.ends()) {
            let v = problem.verdict(&end);
            if !v.valid {
                return Err(format!("{label}: {:?}", v.violations));
            }
        }
        Ok(())
    }
}

/// Loads `text` and checks its ends are valid and it has no warnings.
fn assert_valid(text: &str, what: &str) {
    let scene = kinds::load_any_str(text, what, None, &no_assets())
        .unwrap_or_else(|e| panic!("{what} does not load: {e}\n{text}"));
    assert!(
        scene.warnings().is_empty(),
        "{what}: {:?}",
        scene.warnings()
    );
    if let kinds::SceneFile::FlyCrane(s) = &scene {
        assert!(
            s.bounds.contains(&s.start) && s.bounds.contains(&s.goal),
            "{what}"
        );
    }
    kinds::dispatch(scene, EndsValid)
        .expect("a problem")
        .unwrap_or_else(|e| panic!("{what}: invalid end: {e}\n{text}"));
}

#[test]
fn generators_are_deterministic_per_seed() {
    for f in FAMILIES {
        let a = generate_problem(*f, 0.5, 7, 2).unwrap();
        let b = generate_problem(*f, 0.5, 7, 2).unwrap();
        assert_eq!(a.text, b.text, "{}", f.name());
        let c = generate_problem(*f, 0.5, 8, 2).unwrap();
        assert_ne!(
            a.text,
            c.text,
            "{}: another seed, the same problem",
            f.name()
        );
        let d = generate_problem(*f, 0.5, 7, 3).unwrap();
        assert_ne!(a.entry.seed, d.entry.seed);
        assert_eq!(a.name, format!("{}-002", f.name()));
        assert!(a.text.contains(&format!("name = \"{}-002\"", f.name())));
    }
}

#[test]
fn every_family_writes_valid_problems_at_every_size() {
    for f in FAMILIES {
        for size in [0.0, 0.5, 1.0] {
            for seed in [1, 2, 3] {
                for index in 0..2 {
                    let p = generate_problem(*f, size, seed, index).unwrap();
                    let what = format!("{} size {size} seed {seed} #{index}", f.name());
                    assert_valid(&p.text, &what);
                    assert!(p.costs.iter().all(|c| c.is_finite() && *c > 0.0), "{what}");
                }
            }
        }
    }
}

#[test]
fn open_generic_starts_often_cost_more_than_their_goals() {
    let f = flycrane::suite::families::family("open_generic").unwrap();
    let costlier = (0..10)
        .filter(|&i| {
            let p = generate_problem(f, 0.5, 1, i).unwrap();
            p.costs[0] > p.costs[1]
        })
        .count();
    assert!((4..10).contains(&costlier), "{costlier} of 10");
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * (1.0 + a.abs().max(b.abs()))
}

fn close3(a: &Vec3, b: [f64; 3]) -> bool {
    (0..3).all(|k| close(a[k], b[k]))
}

/// The crane, bounds and ends of `s` are those of `spec`.
fn assert_flycrane_equal(s: &Scene, spec: &FlyCraneSpec) {
    let p = s.crane.params();
    let c = &spec.crane;
    let attachments = match &c.platform {
        Platform::Side(side) => {
            assert_eq!(s.platform_side, Some(*side));
            CraneParams::octahedral_attachments(*side).map(|v| [v.x, v.y, v.z])
        }
        Platform::Attachments(a) => *a,
    };
    for (k, (got, want)) in p.attachments.iter().zip(attachments).enumerate() {
        assert!(close3(got, want), "attachment {k}");
    }
    assert_eq!(p.cable_lengths, c.cable_lengths);
    assert_eq!(p.tension_min, c.tension_min);
    assert_eq!(p.tension_max, c.tension_max);
    assert_eq!(
        (p.load_mass, p.robot_mass, p.max_thrust),
        (c.load_mass, c.robot_mass, c.max_thrust)
    );
    assert!(close3(&p.load_com, c.load_com));
    let e = p.wrench.matrix();
    let want = match &c.wrench {
        Wrench::SemiAxes(a) => {
            let mut m = [[0.0; 6]; 6];
            for (k, row) in m.iter_mut().enumerate() {
                row[k] = 1.0 / (a[k] * a[k]);
            }
            m
        }
        Wrench::Matrix(m) => *m,
    };
    for i in 0..6 {
        for j in 0..6 {
            assert!(
                close(e[(i, j)], want[i][j]),
                "E[{i}][{j}] {} {}",
                e[(i, j)],
                want[i][j]
            );
        }
    }
    let b = &s.bounds;
    assert!(close3(&b.position_min, spec.bounds.position_min));
    assert!(close3(&b.position_max, spec.bounds.position_max));
    assert!(close(b.tilt_max, spec.bounds.tilt_max_deg.to_radians()));
    assert!(close(b.alpha[0], spec.bounds.alpha_deg[0].to_radians()));
    assert!(close(b.alpha[1], spec.bounds.alpha_deg[1].to_radians()));
    for (q, e) in [(&s.start, &spec.start), (&s.goal, &spec.goal)] {
        let want = flycrane::model::Configuration::from_degrees(
            e.position,
            e.tilt_torsion_deg,
            e.alpha_deg,
        );
        assert_eq!(*q, want);
    }
    assert_eq!(s.load.is_some(), spec.load.is_some());
    if let (Some(l), Some(ls)) = (&s.load, &spec.load) {
        assert_body_equal(l, ls);
    }
    assert_eq!(s.obstacles.len(), spec.obstacles.len());
    for (o, os) in s.obstacles.iter().zip(&spec.obstacles) {
        assert_body_equal(o, os);
    }
}

fn assert_body_equal(b: &Body, spec: &BodySpec) {
    assert!(close3(&b.translation, spec.translation), "{}", spec.comment);
    let r = flycrane::scene::euler_xyz_deg(spec.rotation_deg);
    assert!((b.rotation - r).abs().max() < 1e-12, "{}", spec.comment);
    match (&b.shape, &spec.shape) {
        (Shape::Box { half_extents }, ShapeSpec::Box(h)) => assert!(close3(half_extents, *h)),
        (
            Shape::Cylinder {
                radius,
                half_height,
            },
            ShapeSpec::Cylinder {
                radius: r,
                half_height: h,
            },
        ) => assert!(close(*radius, *r) && close(*half_height, *h)),
        (shape, spec) => panic!("{} for {spec:?}", shape.kind()),
    }
}

fn assert_costmap_equal(s: &flycrane::scene::CostMapScene, spec: &CostMapSpec) {
    let m = &s.map;
    assert_eq!(
        [m.min, m.max],
        [
            [spec.bounds[0][0], spec.bounds[1][0]],
            [spec.bounds[0][1], spec.bounds[1][1]]
        ]
    );
    assert_eq!((m.base, m.floor), (spec.base, spec.floor));
    assert_eq!(m.hills.len(), spec.hills.len());
    for (h, hs) in m.hills.iter().zip(&spec.hills) {
        assert_eq!(
            (h.centre, h.height, h.sigma),
            (hs.centre, hs.height, hs.sigma)
        );
    }
    assert_eq!(m.discs, spec.discs);
    assert_eq!((s.start, s.goal), (spec.start, spec.goal));
    assert_eq!(s.planner.get("temperature_rate"), spec.temperature_rate);
}

#[test]
fn a_problem_file_loads_back_to_the_scene_drawn() {
    for f in FAMILIES {
        for size in [0.0, 1.0] {
            let p = generate_problem(*f, size, 11, 0).unwrap();
            let scene = kinds::load_any_str(&p.text, "x.toml", None, &no_assets()).unwrap();
            assert_eq!(scene.name(), p.name);
            match (&scene, &p.scene.body) {
                (kinds::SceneFile::FlyCrane(s), SceneBody::FlyCrane(spec)) => {
                    assert!(
                        s.description
                            .starts_with(&format!("{} family, size {size}, seed", f.name()))
                    );
                    assert_flycrane_equal(s, spec)
                }
                (kinds::SceneFile::CostMap(s), SceneBody::CostMap(spec)) => {
                    assert_costmap_equal(s, spec)
                }
                _ => panic!("{}: another kind of scene", f.name()),
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    #[test]
    fn any_seed_and_size_gives_valid_problems(seed in any::<u64>(), size in 0.0..=1.0f64, k in 0usize..9, index in 0usize..50) {
        let f = FAMILIES[k % FAMILIES.len()];
        let p = generate_problem(f, size, seed, index).unwrap();
        assert_valid(&p.text, &format!("{} size {size} seed {seed} #{index}", f.name()));
    }
}

fn suite_cmd(dir: &Path, extra: &[&str]) -> std::process::Output {
    let d = dir.display().to_string();
    let mut args = vec!["suite", "--out", d.as_str()];
    args.extend_from_slice(extra);
    flycrane().args(&args).output().expect("flycrane runs")
}

fn files_under(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap().flatten() {
            let path = e.path();
            if path.is_dir() {
                stack.push(path);
            } else {
                let rel = path.strip_prefix(dir).unwrap().display().to_string();
                out.push((rel, std::fs::read(&path).unwrap()));
            }
        }
    }
    out.sort();
    out
}

#[test]
fn the_command_writes_a_suite_the_same_way_twice_and_refuses_a_full_folder() {
    let tmp = tempfile::tempdir().unwrap();
    let (a, b) = (tmp.path().join("a"), tmp.path().join("b"));
    let args = [
        "--families",
        "window,costmap_valley",
        "--problems",
        "2",
        "--size",
        "0.3",
        "--seed",
        "4",
    ];
    let out = suite_cmd(&a, &args);
    assert!(out.status.success(), "{}", describe(&out));
    let stdout = text(&out.stdout);
    assert!(
        stdout.contains("window") && stdout.contains("costmap_valley"),
        "{stdout}"
    );
    let manifest = Manifest::read(&a).unwrap();
    assert_eq!((manifest.seed, manifest.problems.len()), (4, 4));
    assert_eq!(manifest.families(), ["window", "costmap_valley"]);
    for p in &manifest.problems {
        assert_eq!(p.size, 0.3);
        let file = a.join(&p.file);
        let check = flycrane().arg("check").arg(&file).output().unwrap();
        assert!(check.status.success(), "{}", describe(&check));
    }
    assert!(a.join("window/window-001.toml").is_file());
    assert!(suite_cmd(&b, &args).status.success());
    assert_eq!(
        files_under(&a),
        files_under(&b),
        "the same arguments, other files"
    );

    let again = suite_cmd(&a, &args);
    assert_eq!(again.status.code(), Some(2), "{}", describe(&again));
    let err = text(&again.stderr);
    assert!(
        err.contains("--out") && err.contains("not empty") && err.contains("--force"),
        "{err}"
    );
    let forced = [
        "--families",
        "window,costmap_valley",
        "--problems",
        "1",
        "--size",
        "0.3",
        "--force",
    ];
    let out = suite_cmd(&a, &forced);
    assert!(out.status.success(), "{}", describe(&out));
    assert!(
        !a.join("window/window-001.toml").exists(),
        "an old problem file left behind"
    );
}

#[test]
fn bad_arguments_exit_2_naming_them() {
    let tmp = tempfile::tempdir().unwrap();
    let out = suite_cmd(tmp.path(), &["--families", "window,slit"]);
    assert_eq!(out.status.code(), Some(2), "{}", describe(&out));
    let err = text(&out.stderr);
    assert!(
        err.contains("--families") && err.contains("\"slit\""),
        "{err}"
    );
    for f in FAMILIES {
        assert!(err.contains(f.name()), "{err}");
    }
    assert!(
        std::fs::read_dir(tmp.path()).unwrap().next().is_none(),
        "wrote something"
    );
    let out = suite_cmd(tmp.path(), &["--size", "1.5"]);
    assert_eq!(out.status.code(), Some(2), "{}", describe(&out));
    assert!(text(&out.stderr).contains("--size"));
    let out = flycrane().args(["suite"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2), "{}", describe(&out));
    assert!(text(&out.stderr).contains("--out"));
}

#[test]
fn list_names_every_family() {
    let out = flycrane().args(["suite", "--list"]).output().unwrap();
    assert!(out.status.success(), "{}", describe(&out));
    let stdout = text(&out.stdout);
    for f in FAMILIES {
        assert!(
            stdout.contains(f.name()) && stdout.contains(f.summary()),
            "{stdout}"
        );
    }
}

#[test]
fn verify_plans_each_problem_and_writes_its_report() {
    let tmp = tempfile::tempdir().unwrap();
    let args = [
        "--families",
        "costmap_valley",
        "--problems",
        "2",
        "--verify",
        "5",
        "--threads",
        "1",
    ];
    let out = suite_cmd(tmp.path(), &args);
    assert!(out.status.success(), "{}", describe(&out));
    assert!(
        text(&out.stdout).contains("T-RRT solved"),
        "{}",
        describe(&out)
    );
    let report: flycrane::suite::VerifyReport =
        serde_json::from_str(&std::fs::read_to_string(tmp.path().join("verify.json")).unwrap())
            .unwrap();
    assert_eq!(
        (report.planner.as_str(), report.problems.len()),
        ("trrt", 2)
    );
    let unsolved: Vec<_> = report
        .problems
        .iter()
        .filter(|e| !e.solved)
        .map(|e| e.file.clone())
        .collect();
    assert_eq!(report.unsolved, unsolved);
}
