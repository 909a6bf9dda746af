//! The shipped scenes pose the problems their descriptions claim: every one (FlyCrane or cost
//! map) loads with a valid start and goal, and the geometry of Rescue and Puzzle forces the rotations the paper's
//! problems need (checked on grids of poses against the collision world alone).

use crate::common;

use common::manifest_dir;
use flycrane_core::collision::CollisionWorld;
use flycrane_core::kinds::{self, Kind, Visit, load_any_file};
use flycrane_core::model::{Configuration, CraneState, TiltTorsion, Vec3};
use flycrane_core::scene::{Scene, load_file};
use std::path::Path;

fn scene(file: &str) -> Scene {
    load_file(&manifest_dir().join("scenes").join(file)).expect("the shipped scene loads")
}

/// Checks a shipped scene's start and goal and description, whatever its kind.
struct EndsAreValid<'a>(&'a Path);

impl Visit for EndsAreValid<'_> {
    type Output = ();

    fn visit<K: Kind>(self, problem: K) {
        for (which, s) in ["start", "goal"].into_iter().zip(problem.ends()) {
            let verdict = problem.verdict(&s);
            assert!(
                verdict.valid,
                "{}: {which} is invalid: {:?}",
                self.0.display(),
                verdict.violations
            );
        }
        assert!(!problem.description().is_empty(), "{}", self.0.display());
    }
}

#[test]
fn every_shipped_scene_has_a_valid_start_and_goal() {
    let mut seen = 0;
    for entry in std::fs::read_dir(manifest_dir().join("scenes")).expect("scenes/ is readable") {
        let path = entry.expect("a directory entry").path();
        if path.extension().and_then(|e| e.to_str()) != Some("toml") {
            continue;
        }
        let scene = load_any_file(&path).expect("the shipped scene loads");
        kinds::dispatch(scene, EndsAreValid(&path)).expect("the shipped scene is a problem");
        seen += 1;
    }
    assert!(seen >= 4, "{seen} scenes");
}

/// The poses of a level-ish crane (α = 55° each) that put `point` (platform frame) at each of
/// `centres`, over tilts `tilts_deg` (each at azimuths every 30°) and torsions every `step_deg`;
/// returns, for the collision-free ones, the yaw of the platform's X axis in degrees, folded
/// into [0°, 90°] (0: along the world X axis, 90: along Y).
fn free_yaws(
    scene: &Scene,
    point: Vec3,
    centres: &[Vec3],
    tilts_deg: &[f64],
    step_deg: f64,
) -> Vec<f64> {
    let world = CollisionWorld::from_scene(scene);
    let mut yaws = Vec::new();
    let torsions = (0..(360.0 / step_deg) as usize).map(|k| -180.0 + k as f64 * step_deg);
    let torsions: Vec<f64> = torsions.collect();
    for &tilt in tilts_deg {
        let azimuths: &[f64] = if tilt == 0.0 {
            &[0.0]
        } else {
            &[
                0.0, 30.0, 60.0, 90.0, 120.0, 150.0, 180.0, 210.0, 240.0, 270.0, 300.0, 330.0,
            ]
        };
        for &phi in azimuths {
            for &sigma in &torsions {
                let tt = TiltTorsion::from_degrees(phi, tilt, sigma);
                let r = tt.rotation();
                for c in centres {
                    let q = Configuration {
                        position: c - r * point,
                        tilt_torsion: tt,
                        alpha: [55f64.to_radians(); 3],
                    };
                    if world.is_free(&CraneState::new(&scene.crane, &q)) {
                        let x = r * Vec3::x();
                        let yaw = x.y.atan2(x.x).to_degrees().abs();
                        yaws.push(if yaw > 90.0 { 180.0 - yaw } else { yaw });
                    }
                }
            }
        }
    }
    yaws
}

fn grid(x: (f64, f64, f64), y: (f64, f64, f64), z: (f64, f64, f64)) -> Vec<Vec3> {
    let axis = |(lo, hi, step): (f64, f64, f64)| {
        let n = ((hi - lo) / step).round() as usize;
        (0..=n).map(move |k| lo + k as f64 * step)
    };
    let mut out = Vec::new();
    for a in axis(x) {
        for b in axis(y) {
            for c in axis(z) {
                out.push(Vec3::new(a, b, c));
            }
        }
    }
    out
}

/// Puzzle: with the bar's centre inside the plate (z = 1.97 m), no pose tilted under 8° is
/// free (the part of the bar inside the plate is longer than the hole), some poses tilted 15°
/// are, and every free one has the bar turned within 45° of the hole's axis (X): from the
/// start (bar along Y) the bar must turn about the vertical and tilt, then undo both.
#[test]
fn the_puzzle_hole_forces_a_turn_and_a_tilt() {
    let scene = scene("puzzle.toml");
    let bar_centre = Vec3::new(0.0, 0.0, -1.2);
    let centres = grid((-0.7, 0.7, 0.05), (-0.25, 0.25, 0.05), (1.97, 1.97, 1.0));
    let level = free_yaws(&scene, bar_centre, &centres, &[0.0, 4.0, 7.0], 10.0);
    assert!(
        level.is_empty(),
        "{} free poses tilted under 8°",
        level.len()
    );
    let tilted = free_yaws(&scene, bar_centre, &centres, &[15.0], 5.0);
    assert!(!tilted.is_empty(), "no free pose tilted 15°");
    let widest = tilted.iter().copied().fold(0.0, f64::max);
    assert!(
        widest <= 45.0,
        "a free pose with the bar turned {widest}° from the hole"
    );
    let start_yaw = {
        let x = scene.start.rotation() * Vec3::x();
        x.y.atan2(x.x).to_degrees().abs()
    };
    assert!(
        (start_yaw - 90.0).abs() < 1e-6,
        "the start's bar lies along Y"
    );
}

/// Rescue: with the bridge's centre between the towers (y from −2.5 to −1.0 m) and below their
/// tops (7.6 m), every free pose of the crane inside the X bounds has the 3 m bridge turned at
/// least 25° from the X axis (the gap is 2.6 m; turned less, its ends would have to reach past
/// the towers' 1.5 m depth), and some are free; the bridge starts and ends along X.
#[test]
fn the_rescue_towers_force_the_bridge_to_turn_and_turn_back() {
    let scene = scene("rescue.toml");
    let bridge = Vec3::new(0.0, 0.0, -0.6);
    let b = &scene.bounds;
    let centres: Vec<Vec3> = grid(
        (b.position_min.x, b.position_max.x, 0.15),
        (-2.2, -1.3, 0.45),
        (1.0, 7.3, 0.3),
    )
    .into_iter()
    // The bridge's centre; the platform point is 0.6 m above it and must be in the bounds.
    .filter(|c| c.z + 0.6 <= b.position_max.z)
    .collect();
    let free = free_yaws(&scene, bridge, &centres, &[0.0, 10.0], 6.0);
    assert!(!free.is_empty(), "no free pose between the towers");
    let narrowest = free.iter().copied().fold(90.0, f64::min);
    assert!(
        narrowest >= 25.0,
        "a free pose with the bridge at {narrowest}° from X"
    );
    for q in [scene.start, scene.goal] {
        let x = q.rotation() * Vec3::x();
        assert!(
            x.y.abs() < 1e-9,
            "the bridge lies along X at the start and the goal"
        );
    }
}
