//! `flycrane fly`'s files for flying the robots (issue 42, "Flying it"): `--frame` puts every
//! file in the motion-capture frame, `--takeoff-height` adds ramps at rest at both ends,
//! `--yaw along` faces each robot along its motion in its yaw polynomial, `crazyflies.yaml`
//! names the robots for Crazyswarm2; a malformed value exits 2 naming its flag.

use crate::common::{describe, run, text};
use std::path::Path;

const SCENE: &str = "scenes/rescue.toml";
const PATH: &str = "tests/fixtures/paths/rescue_trrt_1.json";

/// `fly` on Rescue's pinned T-RRT path with `extra`, into a new folder (it must succeed).
fn fly(extra: &[&str]) -> (tempfile::TempDir, String) {
    fly_on(SCENE, PATH, extra)
}

/// `fly` on `scene`'s `path` with `extra`, into a new folder (it must succeed).
fn fly_on(scene: &str, path: &str, extra: &[&str]) -> (tempfile::TempDir, String) {
    let out = tempfile::tempdir().unwrap();
    let dir = out.path().to_str().unwrap().to_string();
    let mut args = vec!["fly", scene, path, "--out", &dir];
    args.extend(extra);
    let r = run(&args);
    assert!(r.status.success(), "{}", describe(&r));
    (out, text(&r.stdout))
}

/// A CSV's rows of numbers (the header dropped; NaN for a word).
fn rows(file: &Path) -> Vec<Vec<f64>> {
    let body = std::fs::read_to_string(file).unwrap();
    body.lines()
        .skip(1)
        .map(|l| {
            l.split(',')
                .map(|c| c.parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect()
}

fn header(file: &Path) -> Vec<String> {
    let body = std::fs::read_to_string(file).unwrap();
    body.lines()
        .next()
        .unwrap()
        .split(',')
        .map(String::from)
        .collect()
}

#[test]
fn malformed_values_exit_2_naming_the_flag() {
    let cases: [(&[&str], &str); 10] = [
        (&["--frame", "1,2,3"], "--frame"),
        (&["--frame", "a,b,c,d"], "--frame"),
        (&["--frame", "1,2,3,nan"], "--frame"),
        (&["--yaw", "sideways"], "--yaw"),
        (&["--yaw", "fixed:north"], "--yaw"),
        (&["--takeoff-height", "low"], "--takeoff-height"),
        (&["--takeoff-height", "3"], "--takeoff-height"),
        (
            &["--takeoff-height", "0.6", "--landing-height", "9"],
            "--landing-height",
        ),
        (&["--landing-height", "soon"], "--landing-height"),
        // Between Rescue's roofs, the landing would put the load into the buildings.
        (&["--takeoff-height", "0.6"], "landing ramp touches"),
    ];
    for (extra, flag) in cases {
        let out = tempfile::tempdir().unwrap();
        let dir = out.path().to_str().unwrap().to_string();
        let mut args = vec!["fly", SCENE, PATH, "--out", &dir];
        args.extend(extra);
        let r = run(&args);
        assert_eq!(r.status.code(), Some(2), "{extra:?}: {}", describe(&r));
        let err = text(&r.stderr);
        assert!(err.contains(flag), "{extra:?}: {err}");
        assert!(
            std::fs::read_dir(out.path()).unwrap().next().is_none(),
            "{extra:?}: files written"
        );
    }
}

#[test]
fn the_frame_moves_every_robot_file_and_the_yaml_names_the_robots() {
    let (plain, _) = fly(&[]);
    let (framed, stdout) = fly(&["--frame", "1,2,0.5,90"]);
    assert!(stdout.contains("motion-capture frame"), "{stdout}");
    for k in 1..=3 {
        let name = format!("robot{k}.csv");
        let (a, b) = (
            rows(&plain.path().join(&name)),
            rows(&framed.path().join(&name)),
        );
        assert_eq!(a.len(), b.len());
        for (p, m) in a.iter().zip(&b) {
            // Rz(−90°) (p − o): the frame's x is the scene's y.
            let expect = [p[2] - 2.0, -(p[1] - 1.0), p[3] - 0.5, p[5], -p[4], p[6]];
            for (e, got) in expect.iter().zip(&m[1..7]) {
                assert!((e - got).abs() < 1e-9, "robot {k}: {expect:?} vs {m:?}");
            }
        }
        // The polynomials and uploads are fitted in the frame: their first point is the CSV's.
        let poly = rows(&framed.path().join(format!("robot{k}_poly.csv")));
        assert!((poly[0][1] - b[0][1]).abs() < 1e-9 && (poly[0][9] - b[0][2]).abs() < 1e-9);
    }
    let trajectory = rows(&framed.path().join("trajectory.csv"));
    let first = rows(&plain.path().join("trajectory.csv"));
    assert!((trajectory[0][2] - (first[0][3] - 2.0)).abs() < 1e-9);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(framed.path().join("uploads.json")).unwrap())
            .unwrap();
    assert!(
        json["frame"]
            .as_str()
            .unwrap()
            .contains("--frame 1,2,0.5,90")
    );
    let yaml = std::fs::read_to_string(framed.path().join("crazyflies.yaml")).unwrap();
    assert!(yaml.contains("\nrobots:\n"), "{yaml}");
    for k in 1..=3 {
        let r = rows(&framed.path().join(format!("robot{k}.csv")));
        let entry = format!(
            "  cf{k}:\n    enabled: true\n    uri: radio://0/80/2M/E7E7E7E70{k}\n    \
             initial_position: [{:.4}, {:.4}, 0.0]\n    type: cf21",
            r[0][1], r[0][2]
        );
        assert!(yaml.contains(&entry), "{entry}\n{yaml}");
    }
}

#[test]
fn the_ramps_start_and_end_at_rest_at_the_hover_height() {
    let open = ("scenes/open.toml", "tests/fixtures/paths/open_trrt_1.json");
    let (plain, _) = fly_on(open.0, open.1, &[]);
    let (ramped, stdout) = fly_on(open.0, open.1, &["--takeoff-height", "0.6"]);
    assert!(
        stdout.contains("take-off ramp: P from z 0.600 to 1.500 m"),
        "{stdout}"
    );
    assert!(
        stdout.contains("landing ramp: P from z 2.500 to 0.600 m"),
        "{stdout}"
    );
    // Rescue: a take-off ramp alone.
    let (_, rescue) = fly(&["--takeoff-height", "0.6", "--landing-height", "off"]);
    assert!(
        rescue.contains("take-off ramp") && !rescue.contains("landing ramp"),
        "{rescue}"
    );
    let schedule: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(ramped.path().join("schedule.json")).unwrap(),
    )
    .unwrap();
    let ramps = schedule["ramps"].as_array().unwrap();
    assert_eq!(ramps.len(), 2);
    let (up, down) = (
        ramps[0]["duration_s"].as_f64().unwrap(),
        ramps[1]["duration_s"].as_f64().unwrap(),
    );
    let trajectory = rows(&ramped.path().join("trajectory.csv"));
    let (first, last) = (&trajectory[0], trajectory.last().unwrap());
    assert!((first[4] - 0.6).abs() < 1e-9 && (last[4] - 0.6).abs() < 1e-9);
    let plain_last = rows(&plain.path().join("trajectory.csv")).pop().unwrap();
    let total = schedule["duration_s"].as_f64().unwrap();
    assert!(
        (total - (up + plain_last[0] + down)).abs() < 1e-6,
        "{total}"
    );
    for k in 1..=3 {
        let r = rows(&ramped.path().join(format!("robot{k}.csv")));
        for row in [&r[0], r.last().unwrap()] {
            assert!(
                row[4..10].iter().all(|v| v.abs() < 1e-9),
                "robot {k}: {row:?}"
            );
        }
        // Straight up during the take-off: x and y stay.
        let rising: Vec<_> = r.iter().filter(|row| row[0] < up).collect();
        assert!(rising.iter().all(|row| (row[1] - r[0][1]).abs() < 1e-9));
        assert!(rising.windows(2).all(|w| w[1][3] >= w[0][3] - 1e-12));
        // The polynomials cover the ramps too.
        let pieces: f64 = rows(&ramped.path().join(format!("robot{k}_poly.csv")))
            .iter()
            .map(|p| p[0])
            .sum();
        assert!((pieces - total).abs() < 1e-6);
    }
}

#[test]
fn yaw_along_faces_the_motion_in_the_yaw_polynomial() {
    let (out, _) = fly(&["--yaw", "along", "--rate", "1000"]);
    for k in 1..=3 {
        let file = out.path().join(format!("robot{k}.csv"));
        assert_eq!(header(&file).last().unwrap(), "yaw_deg");
        let r = rows(&file);
        let mut checked = 0;
        for row in &r {
            let (vx, vy) = (row[4], row[5]);
            if vx.hypot(vy) < 0.2 {
                continue;
            }
            // Facing the motion (the smoothing lags it a little where it turns).
            let off = (vy.atan2(vx).to_degrees() - row[10]).rem_euclid(360.0);
            assert!(
                off.min(360.0 - off) < 25.0,
                "robot {k} at {}: {off}",
                row[0]
            );
            checked += 1;
        }
        assert!(checked > 100, "robot {k}: only {checked} fast samples");
        let poly = rows(&out.path().join(format!("robot{k}_poly.csv")));
        assert!(
            poly.iter()
                .any(|p| p[25..33].iter().any(|c| c.abs() > 1e-3))
        );
        // The yaw polynomials follow robotK.csv's yaw within a degree.
        let mut start = 0.0;
        let mut j = 0;
        for row in &r {
            while j + 1 < poly.len() && row[0] > start + poly[j][0] {
                start += poly[j][0];
                j += 1;
            }
            let tau = row[0] - start;
            let yaw: f64 = (0..8).map(|c| poly[j][25 + c] * tau.powi(c as i32)).sum();
            assert!(
                (yaw.to_degrees() - row[10]).abs() < 1.01,
                "robot {k} at {}",
                row[0]
            );
        }
    }
    // The compressed format stores it as a curve of its own, 59 bytes a piece.
    let (small, _) = fly(&["--yaw", "along", "--upload-format", "compressed"]);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(small.path().join("uploads.json")).unwrap())
            .unwrap();
    assert_eq!(json["yaw_stored"], "curve");
    assert_eq!(json["capacity_pieces"], (4096 - 8) / 59);
    for r in json["uploads"][0]["robots"].as_array().unwrap() {
        assert_eq!(r["bytes"], 8 + 59 * r["pieces"].as_u64().unwrap());
        assert!(r["max_yaw_error_deg"].as_f64().unwrap() <= 1.0 + 1e-9);
    }
    let (fixed, _) = fly(&["--yaw", "fixed:45"]);
    let poly = rows(&fixed.path().join("robot1_poly.csv"));
    assert!(
        poly.iter()
            .all(|p| (p[25] - 45f64.to_radians()).abs() < 1e-12)
    );
}

#[test]
fn the_ramps_keep_every_limit_recomputed_from_their_samples() {
    // Independently of the schedule's own check: finite differences of trajectory.csv's
    // configurations at 1 kHz through a separate statics model (tests/it/flight.rs).
    use crate::flight::{SLACK, csv_configurations, recomputed_shares, scene};
    let (out, _) = fly_on(
        "scenes/open.toml",
        "tests/fixtures/paths/open_trrt_1.json",
        &["--takeoff-height", "0.6", "--rate", "1000"],
    );
    let schedule: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.path().join("schedule.json")).unwrap())
            .unwrap();
    let up = schedule["ramps"][0]["duration_s"].as_f64().unwrap();
    let down = schedule["ramps"][1]["duration_s"].as_f64().unwrap();
    let (ts, qs) = csv_configurations(&out.path().join("trajectory.csv"));
    let end = ts[ts.len() - 1];
    let open = scene("open");
    for (what, range) in [("take-off", (0.0, up)), ("landing", (end - down, end))] {
        let inside: Vec<_> = ts
            .iter()
            .zip(&qs)
            .filter(|(t, _)| **t >= range.0 - 1e-9 && **t <= range.1 + 1e-9)
            .map(|(_, q)| *q)
            .collect();
        assert!(inside.len() > 100, "{what}: {} samples", inside.len());
        let shares = recomputed_shares(&open, open.dynamics.kappa, &inside, 1e-3);
        for (limit, share) in ["wrench", "tension", "thrust", "speed", "acceleration"]
            .iter()
            .zip(shares)
        {
            assert!(share <= 1.0 + SLACK, "{what}: {limit} at {share}");
        }
        // As short as the limits allow: one of them binds.
        assert!(shares.iter().any(|&s| s > 0.95), "{what}: {shares:?}");
    }
}
