//! Smoothing and path optimisation never raise a path's cost: cost-aware shortcuts and the
//! anytime planners' local moves, over random valid paths on a cost map and on a FlyCrane
//! problem (property tests); an anytime planner's best cost, after its optimised paths have
//! joined its tree, is its path's cost recomputed from scratch.

use flycrane_core::planner::metrics::path_metrics;
use flycrane_core::planner::path_cost::path_cost;
use flycrane_core::planner::path_optimisation::{Moves, PathOptimiser};
use flycrane_core::planner::smoothing::{Smoothing, shortcut};
use flycrane_core::planner::{Algorithm, Params, Space, TreePlanner};
use flycrane_core::spaces::FlyCraneSpace;
use proptest::prelude::*;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// The open FlyCrane problem whose start costs more than its goal.
fn downhill() -> (FlyCraneSpace, [flycrane_core::model::Configuration; 2]) {
    let path = crate::common::manifest_dir().join("tests/fixtures/open_generic_downhill.toml");
    let scene = flycrane_core::scene::load_file(&path).expect("the fixture loads");
    (FlyCraneSpace::new(&scene), [scene.start, scene.goal])
}

/// A path from `a` to `b` through `inner` random states, each drawn `reach` of the way from
/// the straight line's point toward a sample; `None` where an edge is invalid.
fn random_path<S: Space>(
    space: &S,
    [a, b]: [&S::State; 2],
    inner: usize,
    reach: f64,
    seed: u64,
) -> Option<Vec<S::State>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut path = vec![a.clone()];
    for k in 1..=inner {
        let on_line = space.interpolate(a, b, k as f64 / (inner + 1) as f64);
        path.push(space.interpolate(&on_line, &space.sample(&mut rng), reach));
    }
    path.push(b.clone());
    path.windows(2)
        .all(|w| space.edge_valid(&w[0], &w[1], 0.05))
        .then_some(path)
}

/// Over a random valid path: cost smoothing never raises its MW, and every local move of the
/// optimiser leaves a path whose cost, recomputed, is the optimiser's and no higher.
fn never_raised<S: Space>(space: &S, path: &[S::State], seed: u64) -> Result<(), TestCaseError> {
    let res = 0.05;
    let before = path_metrics(space, path, res).mechanical_work;
    let smooth = shortcut(space, path, res, Smoothing::Cost, 60, seed);
    let after = path_metrics(space, &smooth, res).mechanical_work;
    prop_assert!(
        after <= before,
        "cost smoothing raised MW {before} to {after}"
    );
    let moves = Moves {
        resolution: res,
        weight: 1e-5,
        step: 0.3,
    };
    let mut o = PathOptimiser::new(space, path, &moves).expect("a valid path");
    let first = path_cost(space, path, res, moves.weight).expect("valid");
    prop_assert_eq!(o.cost().to_bits(), first.to_bits());
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for _ in 0..40 {
        let last = o.cost();
        o.attempt(space, &mut rng, &moves);
        prop_assert!(o.cost() <= last);
    }
    let recomputed = path_cost(space, o.path(), res, moves.weight).expect("valid");
    prop_assert_eq!(recomputed.to_bits(), o.cost().to_bits());
    let ends = |p: &[S::State]| {
        let d = |a: Option<&S::State>, b: Option<&S::State>| match (a, b) {
            (Some(a), Some(b)) => space.distance(a, b),
            _ => f64::INFINITY,
        };
        d(p.first(), path.first()) + d(p.last(), path.last())
    };
    prop_assert!(ends(o.path()) == 0.0, "the ends moved");
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn smoothing_and_local_moves_never_raise_a_cost_map_paths_cost(
        seed in 0u64..1_000_000, inner in 1usize..8, reach in 0.0f64..0.6,
    ) {
        let space = crate::planner::map();
        let path = random_path(&space, [&[1.0, 5.0], &[9.0, 2.0]], inner, reach, seed);
        prop_assume!(path.is_some());
        never_raised(&space, &path.unwrap_or_default(), seed)?;
    }

    #[test]
    fn smoothing_and_local_moves_never_raise_a_flycrane_paths_cost(
        seed in 0u64..1_000_000, inner in 1usize..4, reach in 0.0f64..0.3,
    ) {
        let (space, [a, b]) = downhill();
        let path = random_path(&space, [&a, &b], inner, reach, seed);
        prop_assume!(path.is_some());
        never_raised(&space, &path.unwrap_or_default(), seed)?;
    }
}

#[test]
fn optimised_paths_join_the_tree_and_the_best_cost_is_the_paths_recomputed() {
    let (space, [a, b]) = downhill();
    let space = std::sync::Arc::new(space);
    for algorithm in [Algorithm::RrtStar, Algorithm::TrrtStar, Algorithm::AtRrt] {
        let mut params = Params::default();
        // Uniform targets before the first path too: what is counted is what the path
        // optimisation does after it, from the first path these runs were written for.
        params.sampling.guided = 0.0;
        let mut p = TreePlanner::new(std::sync::Arc::clone(&space), a, b, (algorithm, params), 2)
            .expect("valid ends");
        for _ in 0..1500 {
            p.step();
        }
        let what = format!("{algorithm:?}");
        assert!(
            p.counters().get("grafts") >= Some(1),
            "{what}: no optimised path joined the tree"
        );
        let progress = p.progress();
        assert!(
            progress.len() >= 3,
            "{what}: {} improvements",
            progress.len()
        );
        let best = p.best_cost().expect("a path");
        let path = p.path().expect("a path");
        let (res, w) = (p.params().edge_resolution, p.params().length_weight);
        let cost = path_cost(&space, &path, res, w).expect("a valid path");
        assert_eq!(cost.to_bits(), best.to_bits(), "{what}: {cost} vs {best}");
    }
}

#[test]
fn without_path_optimisation_the_published_planner_runs_and_says_so() {
    let (space, [a, b]) = downhill();
    let params = Params {
        path_optimisation: 0.0,
        ..Params::default()
    };
    assert_eq!(Algorithm::AtRrt.report_name(&params), "atrrt-published");
    let mut p = TreePlanner::new(space, a, b, (Algorithm::AtRrt, params), 2).expect("valid ends");
    for _ in 0..500 {
        p.step();
    }
    assert!(p.best_cost().is_some());
    let c = p.counters();
    assert_eq!((c.get("path_moves"), c.get("grafts")), (Some(0), Some(0)));
}
