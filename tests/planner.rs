//! RRT and T-RRT on a 2-D cost map: determinism, valid paths, and T-RRT's better paths.

use flycrane::planner::metrics::{PathMetrics, path_metrics};
use flycrane::planner::{Algorithm, Expansion, Params, Planner, Space};
use flycrane::spaces::{CostMap, Hill};

/// A 10 × 10 plain with a high hill between start and goal and a valley curving around it.
fn map() -> CostMap {
    CostMap {
        min: [0.0, 0.0],
        max: [10.0, 10.0],
        base: 2.0,
        hills: vec![
            Hill {
                centre: [5.0, 5.0],
                height: 30.0,
                sigma: 1.6,
            },
            Hill {
                centre: [5.0, 1.2],
                height: -1.5,
                sigma: 1.5,
            },
        ],
        discs: vec![([5.0, 8.8], 0.8)],
        floor: 0.2,
    }
}

fn params(algorithm: Algorithm) -> Params {
    Params {
        algorithm,
        step: 0.4,
        edge_resolution: 0.05,
        ..Params::default()
    }
}

fn solve(algorithm: Algorithm, seed: u64) -> (Vec<[f64; 2]>, u64) {
    let mut p = Planner::new(map(), [1.0, 5.0], [9.0, 5.0], params(algorithm), seed).unwrap();
    while !p.is_solved() {
        p.step();
        assert!(
            p.expansions() < 200_000,
            "{algorithm:?} seed {seed}: not solved"
        );
    }
    (p.path().unwrap(), p.expansions())
}

#[test]
fn one_seed_gives_one_tree_and_one_path() {
    for algorithm in [Algorithm::Rrt, Algorithm::Trrt] {
        let (a, xa) = solve(algorithm, 7);
        let (b, xb) = solve(algorithm, 7);
        assert_eq!(a, b);
        assert_eq!(xa, xb);
        let (c, _) = solve(algorithm, 8);
        assert_ne!(a, c, "different seeds should differ");
    }
}

#[test]
fn paths_join_start_to_goal_with_valid_steps_no_longer_than_delta() {
    let space = map();
    for algorithm in [Algorithm::Rrt, Algorithm::Trrt] {
        for seed in 0..5 {
            let (path, _) = solve(algorithm, seed);
            assert_eq!(path.first(), Some(&[1.0, 5.0]));
            assert_eq!(path.last(), Some(&[9.0, 5.0]));
            for w in path.windows(2) {
                assert!(space.distance(&w[0], &w[1]) <= 0.4 + 1e-12);
                assert!(space.edge_valid(&w[0], &w[1], 0.05));
            }
        }
    }
}

#[test]
fn trrt_paths_have_less_mechanical_work_and_integral_cost_than_rrt_paths() {
    let space = map();
    let mean = |algorithm| {
        let ms: Vec<PathMetrics> = (0..20)
            .map(|seed| path_metrics(&space, &solve(algorithm, seed).0, 0.05))
            .collect();
        let n = ms.len() as f64;
        (
            ms.iter().map(|m| m.mechanical_work).sum::<f64>() / n,
            ms.iter().map(|m| m.integral_cost).sum::<f64>() / n,
        )
    };
    let (rrt_mw, rrt_ic) = mean(Algorithm::Rrt);
    let (trrt_mw, trrt_ic) = mean(Algorithm::Trrt);
    eprintln!(
        "20 seeds, mean MW: RRT {rrt_mw:.2}, T-RRT {trrt_mw:.2}; mean IC: RRT {rrt_ic:.2}, T-RRT {trrt_ic:.2}"
    );
    assert!(trrt_mw < rrt_mw, "MW: T-RRT {trrt_mw} vs RRT {rrt_mw}");
    assert!(trrt_ic < rrt_ic, "IC: T-RRT {trrt_ic} vs RRT {rrt_ic}");
}

#[test]
fn parameters_change_between_steps_and_refinement_control_bites() {
    let mut p = Planner::new(map(), [1.0, 5.0], [9.0, 5.0], params(Algorithm::Trrt), 3).unwrap();
    for _ in 0..300 {
        p.step();
    }
    // With ρ = 0, any refinement node in the tree makes every short expansion a refusal.
    let mut strict = *p.params();
    strict.refinement_ratio = 0.0;
    strict.goal_bias = 0.0;
    p.set_params(strict);
    assert!(p.tree().refinement_nodes() > 0);
    let refused = (0..2000)
        .filter(|_| p.step() == Expansion::RefinementRejected)
        .count();
    assert!(refused > 0);
    assert_eq!(p.params().refinement_ratio, 0.0);
}

#[test]
fn a_walled_off_goal_is_never_reached() {
    let mut space = map();
    // The goal stays valid, but a ring of overlapping discs walls it off.
    for k in 0..24 {
        let a = std::f64::consts::TAU * k as f64 / 24.0;
        space
            .discs
            .push(([9.0 + 0.6 * a.cos(), 5.0 + 0.6 * a.sin()], 0.12));
    }
    let mut p = Planner::new(space, [1.0, 5.0], [9.0, 5.0], params(Algorithm::Rrt), 1).unwrap();
    for _ in 0..5000 {
        p.step();
    }
    assert!(!p.is_solved());
}
