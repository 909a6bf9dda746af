//! The FlyCrane planning space: its distance is the RMS point displacement and Euclidean on
//! its embedding, interpolation ends where it should, samples respect the bounds, and RRT finds
//! a valid path on the built-in Rescue scene's open street.

use flycrane_core::model::{Configuration, CraneState, TiltTorsion};
use flycrane_core::planner::{Algorithm, Params, Space, TreePlanner};
use flycrane_core::scene::builtin;
use flycrane_core::spaces::FlyCraneSpace;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

fn space() -> FlyCraneSpace {
    FlyCraneSpace::new(&builtin::rescue().unwrap())
}

#[test]
fn distance_is_rms_point_displacement_and_euclidean_on_the_embedding() {
    let s = space();
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    let mut ea = vec![0.0; s.embedding_dim()];
    let mut eb = vec![0.0; s.embedding_dim()];
    assert_eq!(
        s.embedding_dim(),
        18,
        "octahedral: 3 attachment points + 3 robots"
    );
    for _ in 0..100 {
        let (a, b) = (s.sample(&mut rng), s.sample(&mut rng));
        s.embed(&a, &mut ea);
        s.embed(&b, &mut eb);
        let e: f64 = ea
            .iter()
            .zip(&eb)
            .map(|(x, y)| (x - y).powi(2))
            .sum::<f64>()
            .sqrt();
        assert!((s.distance(&a, &b) - e).abs() < 1e-9);
        assert!(s.distance(&a, &a) < 1e-12);
    }
    // A pure translation by 1 m moves every point by 1 m.
    let a = Configuration::from_degrees([0.0, -5.0, 1.0], [0.0, 0.0, 90.0], [55.0; 3]);
    let mut b = a;
    b.position.z += 1.0;
    assert!((s.distance(&a, &b) - 1.0).abs() < 1e-12);
    // Equal rotations written differently are at distance zero.
    let c = Configuration {
        tilt_torsion: TiltTorsion::from_degrees(77.0, 0.0, 90.0),
        ..a
    };
    assert!(s.distance(&a, &c) < 1e-12);
}

#[test]
fn interpolation_starts_and_ends_at_its_endpoints() {
    let s = space();
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    for _ in 0..50 {
        let (a, b) = (s.sample(&mut rng), s.sample(&mut rng));
        assert!(s.distance(&s.interpolate(&a, &b, 0.0), &a) < 1e-9);
        assert!(s.distance(&s.interpolate(&a, &b, 1.0), &b) < 1e-9);
        let mid = s.interpolate(&a, &b, 0.5);
        // The midpoint is no further than the whole edge from either end.
        assert!(s.distance(&a, &mid) <= s.distance(&a, &b) + 1e-9);
    }
}

#[test]
fn samples_respect_the_bounds() {
    let scene = builtin::rescue().unwrap();
    let s = FlyCraneSpace::new(&scene);
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let mut valid = 0;
    for _ in 0..2000 {
        let q = s.sample(&mut rng);
        assert!(scene.bounds.contains(&q), "{q:?}");
        valid += s.cost(&q).is_some() as usize;
        let _ = CraneState::new(&scene.crane, &q);
    }
    assert!(valid > 0, "some samples must be valid");
}

/// RRT only for now: the paper's T-RRT on the FlyCrane's cost scale (normalized cruise cost
/// ~1e8, T_init = 1e-6) is the open work of issue 3.
#[test]
fn rrt_crosses_the_open_street_on_valid_edges() {
    let s = space();
    let start = Configuration::from_degrees([0.0, -5.5, 1.5], [0.0, 0.0, 90.0], [55.0; 3]);
    let goal = Configuration::from_degrees([-1.5, -5.0, 2.5], [0.0, 0.0, 60.0], [55.0; 3]);
    for algorithm in [Algorithm::Rrt] {
        let params = (algorithm, Params::default());
        let mut p = TreePlanner::new(space(), start, goal, params, 1).unwrap();
        while !p.is_solved() && p.expansions() < 50_000 {
            p.step();
        }
        let path = p.path().unwrap_or_else(|| panic!("{algorithm:?}: no path"));
        let v = s.validator();
        for q in &path {
            assert!(v.inspect(q).valid, "{algorithm:?}: invalid waypoint");
        }
        for w in path.windows(2) {
            assert!(s.edge_valid(&w[0], &w[1], 0.05));
        }
    }
}

#[test]
fn a_uniform_draw_near_a_configuration_stays_within_the_radius() {
    let s = space();
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    for _ in 0..200 {
        let q = s.sample(&mut rng);
        let near = s.sample_uniform_near(&q, 0.5, &mut rng);
        let d = s.distance(&q, &near);
        assert!(d <= 0.5 * (1.0 + 1e-6), "{d}");
    }
}
