//! Uploads that fit (issue 42): a long unsmoothed RRT path's flight, each robot's pieces
//! split into uploads of at most a Crazyflie 2.x's 31 `Poly4D` pieces (4096 bytes), all
//! robots handing over at the same instant; the uploads played one after the other reproduce
//! the samples within the tolerance, and the trajectory goes on unbroken (position, velocity,
//! acceleration) across each hand-over, where the next upload starts from the state the one
//! before ended in. The compressed format holds the same flight in one upload.

use flycrane_core::flight::Schedule;
use flycrane_core::flight::polynomial::{self, Piece, State};
use flycrane_core::flight::upload::{self, Format, Memory};
use flycrane_core::kinds::FlyCraneProblem;
use flycrane_core::planning;
use flycrane_core::validity::Validator;

const TOLERANCE: f64 = 0.005;

/// Each robot's trajectory at 1 kHz along Puzzle's unsmoothed RRT path, seed 2 (52
/// waypoints, a flight of about 97 s): `tests/fixtures/puzzle_rrt_2_unsmoothed.json`, made by
/// `flycrane plan scenes/puzzle.toml --planner rrt --seed 2 --smooth none --out …` (planning
/// it here takes 20 s).
fn long_rrt_flight() -> Vec<Vec<State>> {
    let root = crate::common::manifest_dir();
    let scene = flycrane_core::scene::load_file(&root.join("scenes/puzzle.toml")).expect("Puzzle");
    let problem = FlyCraneProblem::new(scene.clone());
    let text = std::fs::read_to_string(root.join("tests/fixtures/puzzle_rrt_2_unsmoothed.json"))
        .expect("the fixture");
    let path = planning::read_path(&problem, &text).expect("a path JSON");
    assert_eq!(path.len(), 52, "the unsmoothed path's waypoints");
    let validator = Validator::new(&scene);
    let schedule =
        Schedule::new(&scene, &validator, &path, scene.dynamics.kappa).expect("a flight");
    let samples = schedule.samples(&scene, 1000.0);
    (0..3)
        .map(|k| {
            samples
                .iter()
                .map(|s| {
                    (
                        s.t,
                        s.robots[k][0],
                        s.robots[k][1],
                        s.robots[k][2],
                        [0.0; 3],
                    )
                })
                .collect()
        })
        .collect()
}

#[test]
fn a_long_rrt_flight_splits_into_uploads_of_31_pieces_that_reproduce_it() {
    let robots = long_rrt_flight();
    let memory = Memory::new(upload::DEFAULT_MEMORY, Format::Poly4d).unwrap();
    assert_eq!(memory.capacity(), 31);
    let uploads = upload::split(&robots, TOLERANCE, &memory).unwrap();
    let total: usize = (0..3)
        .map(|k| uploads.iter().map(|u| u.pieces[k].len()).sum::<usize>())
        .max()
        .unwrap();
    assert!(
        uploads.len() >= 2 && total > 31,
        "the flight fits one upload ({total} pieces): the test needs a longer path"
    );
    let end = robots[0].last().unwrap().0;
    assert_eq!(uploads[0].t.0, 0.0);
    assert_eq!(uploads.last().unwrap().t.1, end);
    assert!(uploads[0].starts_at_rest() && uploads.last().unwrap().ends_at_rest());
    for (k, states) in robots.iter().enumerate() {
        for u in &uploads {
            assert!(!u.pieces[k].is_empty() && u.pieces[k].len() <= 31);
            assert!(u.bytes(k) <= 4096);
        }
        // Played one after the other from the start, the uploads are the trajectory.
        let all: Vec<Piece> = uploads.iter().flat_map(|u| u.pieces[k].clone()).collect();
        let error = polynomial::max_error(&all, states);
        assert!(error <= TOLERANCE + 1e-9, "robot {}: {error} m off", k + 1);
        let played: f64 = all.iter().map(|p| p.duration).sum();
        assert!((played - end).abs() < 1e-9, "{played} s played of {end}");
    }
    for w in uploads.windows(2) {
        let (before, after) = (&w[0], &w[1]);
        assert_eq!(before.t.1, after.t.0, "the robots hand over together");
        for (k, states) in robots.iter().enumerate() {
            // The last piece ends in the hand-over state, the next upload's first starts in
            // it, and the trajectory's own state is that state.
            let last = before.pieces[k].last().unwrap();
            let ended = last.state(last.duration);
            let started = after.pieces[k][0].state(0.0);
            let i = states.partition_point(|s| s.0 < after.t.0);
            let here = &states[i];
            for (d, (e, s)) in ended.iter().zip(&started).enumerate() {
                let scale = [1e-9, 1e-7, 1e-5][d];
                assert!(
                    (e - s).norm() < scale,
                    "robot {} derivative {d}: {e} vs {s}",
                    k + 1
                );
                assert!((after.start[k][d] - s).norm() < scale);
                assert!((before.end[k][d] - e).norm() < scale);
            }
            assert_eq!(after.start[k], [here.1, here.2, here.3]);
        }
    }
    // In the compressed format (90 pieces in 4 KB) the same flight is one upload, and the
    // pieces its rounded numbers make still keep within the tolerance.
    let memory = Memory::new(upload::DEFAULT_MEMORY, Format::Compressed).unwrap();
    let uploads = upload::split(&robots, TOLERANCE, &memory).unwrap();
    assert_eq!(uploads.len(), 1);
    for (k, states) in robots.iter().enumerate() {
        assert!(uploads[0].bytes(k) <= 4096);
        let error = polynomial::max_error(&uploads[0].flown(k), states);
        assert!(
            error <= TOLERANCE,
            "robot {} compressed: {error} m off",
            k + 1
        );
    }
}
