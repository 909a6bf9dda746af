//! The optimal planners (RRT*, T-RRT*, AT-RRT) from first principles: every node's
//! cost-to-come is its path's cost after every rewire, the best cost never rises, a target
//! cost stops the run, on a ramp whose optimum is known in closed form the best cost
//! approaches it as the tree grows, AT-RRT is T-RRT until its first path, T-RRT* with two
//! trees rewires the goal tree by cost to go until they meet, and the same seed gives the
//! same run.

use flycrane_core::planner::path_cost::path_cost;
use flycrane_core::planner::{Algorithm, Limits, Outcome, Params, Space, TreePlanner, Unobserved};
use rand::RngExt;
use rand_chacha::ChaCha8Rng;

const OPTIMAL: [Algorithm; 3] = [Algorithm::RrtStar, Algorithm::TrrtStar, Algorithm::AtRrt];

/// The unit square with cost c(x, y) = x, and a wall with a gap.
struct Ramp {
    wall: bool,
}

impl Space for Ramp {
    type State = [f64; 2];
    fn sample(&self, rng: &mut ChaCha8Rng) -> [f64; 2] {
        [rng.random_range(0.0..1.0), rng.random_range(0.0..1.0)]
    }
    fn distance(&self, a: &[f64; 2], b: &[f64; 2]) -> f64 {
        (a[0] - b[0]).hypot(a[1] - b[1])
    }
    fn interpolate(&self, a: &[f64; 2], b: &[f64; 2], t: f64) -> [f64; 2] {
        [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t]
    }
    fn cost(&self, p: &[f64; 2]) -> Option<f64> {
        let inside = (0.0..=1.0).contains(&p[0]) && (0.0..=1.0).contains(&p[1]);
        let walled = self.wall && (p[0] - 0.5).abs() < 0.03 && p[1] < 0.7;
        (inside && !walled).then_some(p[0])
    }
    fn embedding_dim(&self) -> usize {
        2
    }
    fn embed(&self, p: &[f64; 2], out: &mut [f64]) {
        out.copy_from_slice(p);
    }
}

/// tests/it/planner.rs's landscape: a hill, a valley and two pillars.
fn hills() -> flycrane_core::spaces::CostMap {
    crate::planner::map()
}

/// A planner on [`hills`] from (1, 5) to (9, 5).
fn on_hills(
    algorithm: Algorithm,
    params: Params,
    seed: u64,
) -> TreePlanner<flycrane_core::spaces::CostMap> {
    TreePlanner::new(hills(), [1.0, 5.0], [9.0, 5.0], (algorithm, params), seed)
        .expect("valid ends")
}

fn params(step: f64, weight: f64) -> Params {
    Params {
        step,
        edge_resolution: step / 8.0,
        length_weight: weight,
        ..Params::default()
    }
}

/// Every node's cost-to-come equals its path's cost from the root, recomputed edge by edge;
/// in a goal tree that keeps costs to go (T-RRT* with two trees), every node's cost to go
/// equals its path's cost to the goal. Returns how many trees keep costs.
fn assert_costs_consistent<S: Space>(p: &TreePlanner<S>, what: &str) -> usize {
    let (res, w) = (p.params().edge_resolution, p.params().length_weight);
    let mut kept = 0;
    for (t, tree) in p.trees().iter().enumerate() {
        if p.tree_cost(t, 0).is_none() {
            continue;
        }
        kept += 1;
        for i in 0..tree.len() as u32 {
            let mut path: Vec<S::State> = tree.path_to(i).into_iter().cloned().collect();
            assert!(path.len() <= tree.len(), "{what}: a cycle above node {i}");
            if t == 1 {
                path.reverse();
            }
            let expected = path_cost(p.space(), &path, res, w).expect("tree edges are valid");
            let g = p
                .tree_cost(t, i)
                .expect("a kept tree keeps every node's cost");
            assert!(
                (g - expected).abs() <= 1e-9 * expected.max(1.0),
                "{what}: node {i} of tree {t} has g {g}, its path costs {expected}"
            );
        }
    }
    assert!(kept > 0, "{what}: an optimal planner keeps g");
    kept
}

/// The optimal planners with their default tree counts, and T-RRT* with one tree.
fn optimal_variants() -> Vec<(Algorithm, bool)> {
    let mut v: Vec<(Algorithm, bool)> = OPTIMAL.into_iter().map(|a| (a, true)).collect();
    v.push((Algorithm::TrrtStar, false));
    v
}

#[test]
fn costs_to_come_stay_consistent_after_every_rewire() {
    for (algorithm, bidirectional) in optimal_variants() {
        for seed in 1..=3 {
            let what = format!("{algorithm:?} (two trees: {bidirectional}) seed {seed}");
            let p = Params {
                bidirectional,
                ..params(0.6, 1e-3)
            };
            let mut p = on_hills(algorithm, p, seed);
            let mut checked = 0;
            for k in 0..1500 {
                p.step();
                if !p.last_rewired().is_empty() && (k % 7 == 0 || checked < 5) {
                    assert_costs_consistent(&p, &format!("{what} step {k}"));
                    checked += 1;
                }
            }
            assert!(checked > 5, "{what}: only {checked} steps rewired");
            let kept = assert_costs_consistent(&p, &format!("{what} at the end"));
            let c = p.counters();
            assert!(c.get("rewired") > Some(0) && c.get("parents_chosen") > Some(0));
            let two_tree_star = algorithm == Algorithm::TrrtStar && bidirectional;
            assert_eq!(kept, if two_tree_star { 2 } else { 1 }, "{what}");
        }
    }
}

#[test]
fn two_tree_t_rrt_star_rewires_its_goal_tree_by_cost_to_go_until_the_trees_meet() {
    let mut goal_tree = 0;
    for seed in 1..=3 {
        let mut p = TreePlanner::new(
            Ramp { wall: true },
            [0.1, 0.2],
            [0.9, 0.2],
            (Algorithm::TrrtStar, params(0.05, 1e-2)),
            seed,
        )
        .expect("valid ends");
        let mut after = 0;
        for k in 0..6000 {
            let solved = p.is_solved();
            p.step();
            let rewired = p.last_rewired();
            goal_tree += rewired.iter().filter(|r| r.tree == 1).count();
            after += rewired.iter().filter(|r| solved && r.tree == 1).count();
            if !solved && p.is_solved() {
                // The first path is the two halves, each already rewired, joined.
                assert_costs_consistent(&p, &format!("seed {seed} at the join, step {k}"));
                let path = p.path().expect("the path");
                let (res, w) = (p.params().edge_resolution, p.params().length_weight);
                let cost = path_cost(p.space(), &path, res, w).expect("valid");
                let best = p.best_cost().expect("a best cost");
                assert!(
                    (best - cost).abs() <= 1e-9 * cost,
                    "seed {seed}: {best} ≠ {cost}"
                );
            }
        }
        assert!(p.is_solved(), "seed {seed}: the trees never met");
        assert_eq!(
            after, 0,
            "seed {seed}: the goal tree grew after the trees met"
        );
        assert_eq!(assert_costs_consistent(&p, &format!("seed {seed}")), 2);
    }
    assert!(goal_tree > 5, "{goal_tree} rewires in the goal trees");
}

#[test]
fn the_best_cost_never_rises_and_is_the_paths_cost() {
    for algorithm in OPTIMAL {
        let mut p = on_hills(algorithm, params(0.6, 1e-3), 5);
        let mut best = f64::INFINITY;
        for _ in 0..4000 {
            p.step();
            if let Some(b) = p.best_cost() {
                assert!(
                    b <= best,
                    "{algorithm:?}: the best cost rose from {best} to {b}"
                );
                best = b;
            }
        }
        assert!(
            best.is_finite(),
            "{algorithm:?}: no path in 4000 expansions"
        );
        let path = p.path().expect("a path");
        let (res, w) = (p.params().edge_resolution, p.params().length_weight);
        let cost = path_cost(p.space(), &path, res, w).expect("a valid path");
        assert!(
            (cost - best).abs() <= 1e-9 * best,
            "{algorithm:?}: {cost} vs {best}"
        );
        let progress: Vec<f64> = p.progress().iter().map(|i| i.cost).collect();
        assert!(
            progress.windows(2).all(|w| w[1] < w[0]),
            "{algorithm:?}: {progress:?}"
        );
        assert_eq!(progress.last(), Some(&best));
        assert!(
            progress.len() > 1,
            "{algorithm:?} never improved its first path"
        );
    }
}

#[test]
fn a_target_cost_stops_the_run_once_reached() {
    for algorithm in OPTIMAL {
        let mut p = on_hills(algorithm, params(0.6, 1e-3), 2);
        let limits = Limits {
            max_expansions: Some(3000),
            ..Limits::default()
        };
        let outcome = p.run(&limits, &mut Unobserved);
        assert_eq!(
            outcome,
            Outcome::ExpansionLimit,
            "{algorithm:?}: anytime runs to the limit"
        );
        let first = p.progress()[0].cost;
        let target = 0.5 * (first + p.best_cost().expect("solved"));
        let mut again = on_hills(algorithm, params(0.6, 1e-3), 2);
        let limits = Limits {
            target_cost: Some(target),
            ..limits
        };
        assert_eq!(
            again.run(&limits, &mut Unobserved),
            Outcome::Solved,
            "{algorithm:?}"
        );
        assert!(again.best_cost().is_some_and(|b| b <= target));
        assert!(
            again.expansions() < 3000,
            "{algorithm:?} ran on past its target"
        );
        let before = again.progress()[again.progress().len() - 2].cost;
        assert!(
            before > target,
            "{algorithm:?}: it stopped at the first improvement below"
        );
    }
}

/// The mean best cost of five seeds after `n` expansions from (0.1, 0.5) to (0.9, 0.5) on
/// the ramp, with path optimisation `beta` (0: the published algorithm).
fn mean_best_on_ramp(algorithm: Algorithm, n: u64, weight: f64, beta: f64) -> f64 {
    let total: f64 = (1..=5)
        .map(|seed| {
            let mut p = TreePlanner::new(
                Ramp { wall: false },
                [0.1, 0.5],
                [0.9, 0.5],
                (
                    algorithm,
                    Params {
                        path_optimisation: beta,
                        ..params(0.1, weight)
                    },
                ),
                seed,
            )
            .expect("valid ends");
            let limits = Limits {
                max_expansions: Some(n),
                ..Limits::default()
            };
            p.run(&limits, &mut Unobserved);
            p.best_cost().expect("the ramp is open")
        })
        .sum();
    total / 5.0
}

#[test]
fn on_a_ramp_the_best_cost_approaches_the_closed_form_optimum() {
    // c = x: every path from x = 0.1 to 0.9 does at least 0.8 of work, exactly that when x
    // never falls, and is at least 0.8 long, exactly that when straight: the optimum is
    // 0.8 + w · 0.8.
    let w = 0.5;
    let optimum = 0.8 + w * 0.8;
    for algorithm in OPTIMAL {
        // The published algorithms approach it as they grow.
        let early = mean_best_on_ramp(algorithm, 300, w, 0.0) - optimum;
        let late = mean_best_on_ramp(algorithm, 6000, w, 0.0) - optimum;
        assert!(
            early >= -1e-12 && late >= -1e-12,
            "{algorithm:?}: below the optimum"
        );
        assert!(
            late < 0.5 * early,
            "{algorithm:?}: {early} after 300, {late} after 6000"
        );
        assert!(
            late < 0.01 * optimum,
            "{algorithm:?}: {late} above the optimum after 6000"
        );
        // With path optimisation (the default), sooner and never below it.
        let optimised = mean_best_on_ramp(algorithm, 300, w, 1.0) - optimum;
        assert!(
            (-1e-12..=early).contains(&optimised) && optimised < 0.01 * optimum,
            "{algorithm:?}: {optimised} above the optimum after 300 optimised, {early} published"
        );
    }
}

#[test]
fn at_rrt_is_one_tree_t_rrt_until_its_first_path() {
    for seed in 1..=4 {
        let trrt = Params {
            bidirectional: false,
            ..params(0.6, 1e-3)
        };
        let mut t = on_hills(Algorithm::Trrt, trrt, seed);
        let mut a = on_hills(Algorithm::AtRrt, trrt, seed);
        while !t.is_solved() {
            t.step();
            a.step();
            assert!(t.expansions() < 100_000);
        }
        assert!(
            a.is_solved() && a.expansions() == t.expansions(),
            "seed {seed}"
        );
        let first = a.first_solution().expect("a first path");
        assert_eq!(first.path, t.path().expect("solved"), "seed {seed}");
        assert_eq!(Some(first.at.cost), t.best_cost(), "seed {seed}");
    }
}

#[test]
fn two_tree_at_rrt_is_t_rrt_until_its_first_path_then_one_tree_improves_it() {
    for seed in 1..=4 {
        let p = params(0.6, 1e-3);
        assert!(p.bidirectional, "two trees by default");
        let mut t = on_hills(Algorithm::Trrt, p, seed);
        let mut a = on_hills(Algorithm::AtRrt, p, seed);
        while !t.is_solved() {
            t.step();
            a.step();
            assert!(t.expansions() < 100_000);
        }
        assert!(a.is_solved(), "seed {seed}");
        let first = a.first_solution().expect("a first path").clone();
        assert_eq!(Some(&first.path), t.path().as_ref(), "seed {seed}");
        assert_eq!(
            a.path(),
            Some(first.path.clone()),
            "the start tree now holds it"
        );
        let cost = first.at.cost;
        assert!((cost - t.best_cost().expect("solved")).abs() <= 1e-9 * cost);
        for _ in 0..2000 {
            a.step();
        }
        assert_costs_consistent(&a, &format!("seed {seed}"));
        assert!(
            a.best_cost().expect("solved") < cost,
            "seed {seed}: not improved"
        );
        assert_eq!(a.trees().len(), 2, "the goal tree stays, no longer grown");
    }
}

#[test]
fn the_same_seed_gives_the_same_run() {
    for algorithm in OPTIMAL {
        let run = |seed| {
            let mut p = TreePlanner::new(
                Ramp { wall: true },
                [0.1, 0.2],
                [0.9, 0.2],
                (algorithm, params(0.1, 1e-2)),
                seed,
            )
            .expect("valid ends");
            for _ in 0..2500 {
                p.step();
            }
            let costs: Vec<f64> = p.progress().iter().map(|i| i.cost).collect();
            (p.path(), costs, *p.counters())
        };
        let one = run(3);
        assert!(one.0.is_some(), "{algorithm:?}: no path around the wall");
        assert_eq!(one, run(3), "{algorithm:?}");
        assert_ne!(one.1, run(4).1, "{algorithm:?}: another seed, the same run");
    }
}

#[test]
fn step_by_step_captions_tell_choose_parent_and_rewire() {
    let mut p = on_hills(Algorithm::TrrtStar, params(0.6, 1e-3), 1);
    p.set_tracing(true);
    let (mut chose, mut rewired) = (false, false);
    for _ in 0..3000 {
        p.step();
        let Some(trace) = p.last_trace() else {
            continue;
        };
        let caption = trace.caption();
        let Some(o) = &trace.optimal else { continue };
        assert!(caption.contains("choose-parent: of"), "{caption}");
        if let Some(parent) = o.chosen {
            chose = true;
            assert!(caption.contains(&format!("node {parent} is cheaper than q_near")));
            assert!(o.g.1 < o.g.0, "a chosen parent must be cheaper: {caption}");
        }
        if let Some(r) = o.rewired.first() {
            rewired = true;
            assert!(
                caption.contains("moved under q_new") && r.g.1 < r.g.0,
                "{caption}"
            );
            assert_eq!(p.last_rewired()[0].node, r.node);
        }
    }
    assert!(
        chose && rewired,
        "3000 traced steps chose no parent or rewired nothing"
    );
}
