//! RRT and T-RRT on a 2-D cost map, with one tree (the paper's) and two: determinism, valid
//! paths, T-RRT's better paths, refinement control, limits and the observer, smoothing.

use flycrane_core::planner::metrics::{PathMetrics, path_metrics};
use flycrane_core::planner::smoothing::{Smoothing, shortcut};
use flycrane_core::planner::{
    Algorithm, Control, Expansion, Growth, Limits, Outcome, Params, Space, TreePlanner, Unobserved,
};
use flycrane_core::spaces::{CostMap, Hill};
use std::collections::HashSet;

/// A 10 × 10 plain with a high hill between start and goal, a pillar on its top and a valley
/// curving around it (also the optimal planners' test map).
pub(crate) fn map() -> CostMap {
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
        // A pillar on the hill's top, so the straight line from start to goal is blocked.
        discs: vec![([5.0, 8.8], 0.8), ([5.0, 5.0], 0.5)],
        floor: 0.2,
        ..CostMap::default()
    }
}

/// Both tree counts: the paper's one tree, then two.
const TREES: [bool; 2] = [false, true];

fn params(algorithm: Algorithm) -> (Algorithm, Params) {
    params_with(algorithm, true)
}

fn params_with(algorithm: Algorithm, bidirectional: bool) -> (Algorithm, Params) {
    let params = Params {
        bidirectional,
        step: 0.4,
        edge_resolution: 0.05,
        ..Params::default()
    };
    (algorithm, params)
}

fn solve_with(algorithm: Algorithm, bidirectional: bool, seed: u64) -> (Vec<[f64; 2]>, u64) {
    let params = params_with(algorithm, bidirectional);
    let mut p = TreePlanner::new(map(), [1.0, 5.0], [9.0, 5.0], params, seed).unwrap();
    while !p.is_solved() {
        p.step();
        assert!(
            p.expansions() < 200_000,
            "{algorithm:?} (two trees: {bidirectional}) seed {seed}: not solved"
        );
    }
    (p.path().unwrap(), p.expansions())
}

fn solve(algorithm: Algorithm, seed: u64) -> (Vec<[f64; 2]>, u64) {
    solve_with(algorithm, true, seed)
}

#[test]
fn one_seed_gives_one_tree_and_one_path() {
    for algorithm in [Algorithm::Rrt, Algorithm::Trrt] {
        for trees in TREES {
            let (a, xa) = solve_with(algorithm, trees, 7);
            let (b, xb) = solve_with(algorithm, trees, 7);
            assert_eq!(a, b);
            assert_eq!(xa, xb);
            let (c, _) = solve_with(algorithm, trees, 8);
            assert_ne!(a, c, "different seeds should differ");
        }
    }
}

#[test]
fn paths_join_start_to_goal_with_valid_steps_no_longer_than_delta() {
    let space = map();
    for (algorithm, trees) in [Algorithm::Rrt, Algorithm::Trrt]
        .into_iter()
        .flat_map(|a| TREES.map(|t| (a, t)))
    {
        for seed in 0..5 {
            let (path, _) = solve_with(algorithm, trees, seed);
            assert_eq!(path.first(), Some(&[1.0, 5.0]));
            assert_eq!(path.last(), Some(&[9.0, 5.0]));
            for w in path.windows(2) {
                let d = space.distance(&w[0], &w[1]);
                assert!(
                    d <= 0.4 + 1e-12 && d > 0.0,
                    "a step of {d}: too long or repeated"
                );
                assert!(space.edge_valid(&w[0], &w[1], 0.05));
            }
        }
    }
}

fn trrt_beats_rrt_over_20_seeds(trees: bool) {
    let space = map();
    let mean = |algorithm| {
        let ms: Vec<PathMetrics> = (0..20)
            .map(|seed| path_metrics(&space, &solve_with(algorithm, trees, seed).0, 0.05))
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
        "two trees {trees}, 20 seeds, mean MW: RRT {rrt_mw:.2}, T-RRT {trrt_mw:.2}; mean IC: RRT {rrt_ic:.2}, T-RRT {trrt_ic:.2}"
    );
    assert!(trrt_mw < rrt_mw, "MW: T-RRT {trrt_mw} vs RRT {rrt_mw}");
    assert!(trrt_ic < rrt_ic, "IC: T-RRT {trrt_ic} vs RRT {rrt_ic}");
}

#[test]
fn trrt_paths_have_less_mechanical_work_and_integral_cost_than_rrt_paths_one_tree() {
    trrt_beats_rrt_over_20_seeds(false);
}

#[test]
fn trrt_paths_have_less_mechanical_work_and_integral_cost_than_rrt_paths_two_trees() {
    trrt_beats_rrt_over_20_seeds(true);
}

#[test]
fn parameters_change_between_steps_and_refinement_control_bites() {
    let params = params_with(Algorithm::Trrt, false);
    // The goal walled off, so that the search cannot end early.
    let mut p = TreePlanner::new(walled_map(), [1.0, 5.0], [9.0, 5.0], params, 3).unwrap();
    for _ in 0..300 {
        p.step();
    }
    assert!(!p.is_solved());
    // With ρ = 0, any refinement node in the tree makes every short expansion a refusal.
    let mut strict = *p.params();
    strict.refinement_ratio = 0.0;
    strict.goal_bias = 0.0;
    p.set_params(strict);
    assert!(p.refinement_nodes(0) > 0);
    let refused = (0..2000)
        .filter(|_| p.step() == Expansion::Refused("refinement_rejected"))
        .count();
    assert!(refused > 0);
    assert_eq!(p.params().refinement_ratio, 0.0);
}

/// [`map`] with its goal still valid but walled off by a ring of overlapping discs.
fn walled_map() -> CostMap {
    let mut space = map();
    for k in 0..24 {
        let a = std::f64::consts::TAU * k as f64 / 24.0;
        space
            .discs
            .push(([9.0 + 0.6 * a.cos(), 5.0 + 0.6 * a.sin()], 0.12));
    }
    space
}

#[test]
fn a_walled_off_goal_is_never_reached() {
    let space = walled_map();
    for algorithm in [Algorithm::Rrt, Algorithm::Trrt] {
        for trees in TREES {
            let params = params_with(algorithm, trees);
            let mut p = TreePlanner::new(space.clone(), [1.0, 5.0], [9.0, 5.0], params, 1).unwrap();
            let limits = Limits {
                max_expansions: Some(5000),
                ..Limits::default()
            };
            assert_eq!(p.run(&limits, &mut Unobserved), Outcome::ExpansionLimit);
            assert_eq!(p.expansions(), 5000);
            assert!(!p.is_solved() && p.path().is_none());
        }
    }
}

#[test]
fn the_observer_sees_every_node_once_and_can_stop_the_run() {
    for trees in TREES {
        let params = params_with(Algorithm::Trrt, trees);
        let mut p = TreePlanner::new(map(), [1.0, 5.0], [9.0, 5.0], params, 5).unwrap();
        let mut seen = HashSet::new();
        let mut calls = 0u64;
        let mut growth = Growth::of(&p);
        let mut observer = |p: &dyn flycrane_core::planner::Planner<CostMap>, e: &Expansion| {
            calls += 1;
            let added = growth.added(p);
            for a in &added {
                assert!(seen.insert((a.tree, a.node)), "node reported twice");
                let tree = &p.trees()[a.tree];
                assert_eq!(tree.node(a.node).parent, Some(a.parent));
                assert_eq!(tree.node(a.node).cost, a.cost);
            }
            if let Expansion::Added { tree, node, .. } = *e {
                assert!(added.iter().any(|a| (a.tree, a.node) == (tree, node)));
            }
            if p.expansions() == 150 {
                Control::Stop
            } else {
                Control::Continue
            }
        };
        let outcome = p.run(&Limits::default(), &mut observer);
        if outcome == Outcome::Stopped {
            assert_eq!(calls, 150);
            assert_eq!(p.expansions(), 150);
        } else {
            assert_eq!(outcome, Outcome::Solved);
        }
        // Every node but the roots was reported; with one tree the goal's node, when the goal
        // was not itself a new node, came last.
        let reported = seen.len();
        let roots = p.trees().len();
        assert_eq!(reported + roots, p.nodes());
        // Extensions count as added; the goal's own node (one tree) does not.
        let goal_pushes = reported - p.counters().added as usize;
        assert!(goal_pushes <= usize::from(!trees && p.is_solved()));
        // The run resumes where it stopped.
        let before = p.expansions();
        let limits = Limits {
            max_expansions: Some(before + 10),
            ..Limits::default()
        };
        let again = p.run(&limits, &mut Unobserved);
        assert!(
            p.is_solved() || (again == Outcome::ExpansionLimit && p.expansions() == before + 10)
        );
    }
}

#[test]
fn set_params_changes_the_live_parameters_only() {
    let mut p =
        TreePlanner::new(map(), [1.0, 5.0], [9.0, 5.0], params(Algorithm::Trrt), 1).unwrap();
    let mut changed = *p.params();
    changed.temperature_rate = 0.7;
    changed.step = 0.25;
    changed.refinement_ratio = 0.3;
    changed.bidirectional = false;
    p.set_params(changed);
    let now = p.params();
    assert_eq!(
        (now.temperature_rate, now.step, now.refinement_ratio),
        (0.7, 0.25, 0.3)
    );
    assert!(
        now.bidirectional,
        "the number of trees is fixed once running"
    );
}

#[test]
fn smoothing_keeps_the_ends_and_validity_and_improves_its_measure() {
    let space = map();
    for seed in 0..5 {
        let (path, _) = solve(Algorithm::Rrt, seed);
        let before = path_metrics(&space, &path, 0.05);
        for mode in [Smoothing::Length, Smoothing::Cost] {
            let smooth = shortcut(&space, &path, 0.05, mode, 200, seed);
            assert_eq!(smooth.first(), path.first());
            assert_eq!(smooth.last(), path.last());
            for w in smooth.windows(2) {
                assert!(
                    space.edge_valid(&w[0], &w[1], 0.05),
                    "{mode:?}: invalid edge"
                );
            }
            let after = path_metrics(&space, &smooth, 0.05);
            match mode {
                Smoothing::Length => assert!(after.length <= before.length + 1e-9),
                _ => assert!(after.mechanical_work <= before.mechanical_work + 1e-9),
            }
            assert_eq!(
                smooth,
                shortcut(&space, &path, 0.05, mode, 200, seed),
                "seeded"
            );
        }
        assert_eq!(
            shortcut(&space, &path, 0.05, Smoothing::None, 200, seed),
            path
        );
        // An RRT path on this map wanders: 200 shortcuts must find something.
        let short = path_metrics(
            &space,
            &shortcut(&space, &path, 0.05, Smoothing::Length, 200, seed),
            0.05,
        );
        assert!(
            short.length < before.length,
            "seed {seed}: nothing shortened"
        );
    }
}

#[test]
fn the_worker_runs_pauses_steps_takes_parameters_and_hands_the_planner_back() {
    use flycrane_core::planner::worker::{Command, Report, Worker};
    use std::time::Duration;
    let planner = TreePlanner::new(
        walled_map(),
        [1.0, 5.0],
        [9.0, 5.0],
        params(Algorithm::Trrt),
        2,
    )
    .unwrap();
    let worker = Worker::spawn(Box::new(planner), Limits::default());
    let wait_status = |w: &Worker<CostMap>| loop {
        match w.next(Duration::from_secs(10)) {
            Some(Report::Status(s)) => return s,
            Some(_) => continue,
            None => panic!("the worker went quiet"),
        }
    };
    // Paused at first: a step of 7 makes exactly 7 expansions.
    worker.send(Command::Step(7));
    let mut seen = 0;
    loop {
        let s = wait_status(&worker);
        if !s.running && s.expansions == 7 {
            break;
        }
        seen += 1;
        assert!(seen < 100, "never reached 7 expansions: {s:?}");
    }
    std::thread::sleep(Duration::from_millis(50));
    let idle: Vec<_> = worker.drain();
    assert!(
        idle.iter().all(|r| !matches!(r, Report::Nodes(_))),
        "grew while paused"
    );
    // Running grows the tree; a parameter change reaches the running planner.
    worker.send(Command::Run);
    let (_, mut changed) = params(Algorithm::Trrt);
    changed.temperature_rate = 0.3;
    changed.step = 0.35;
    worker.send(Command::SetParams(changed));
    let mut nodes = 0;
    while nodes < 50 {
        if let Some(Report::Nodes(batch)) = worker.next(Duration::from_secs(10)) {
            nodes += batch.len();
        }
    }
    worker.send(Command::Pause);
    let paused = loop {
        let s = wait_status(&worker);
        if !s.running {
            break s;
        }
    };
    let planner = worker.stop().expect("the planner comes back");
    assert_eq!(planner.params().temperature_rate, 0.3);
    assert_eq!(planner.params().step, 0.35);
    assert_eq!(planner.expansions(), paused.expansions);
    assert!(planner.nodes() > 50);
}

#[test]
fn the_worker_reports_the_path_once_solved() {
    use flycrane_core::planner::worker::{Command, Report, Worker};
    use std::time::Duration;
    let planner =
        TreePlanner::new(map(), [1.0, 5.0], [9.0, 5.0], params(Algorithm::Trrt), 4).unwrap();
    let worker = Worker::spawn(Box::new(planner), Limits::default());
    worker.send(Command::Run);
    let mut reported = HashSet::new();
    let path = loop {
        match worker.next(Duration::from_secs(20)) {
            Some(Report::Nodes(batch)) => {
                for n in batch {
                    assert!(reported.insert((n.tree, n.node)));
                }
            }
            Some(Report::Finished(outcome, path)) => {
                assert_eq!(outcome, Outcome::Solved);
                break path.expect("a path");
            }
            Some(Report::Status(_) | Report::Trace(_) | Report::Improved(..)) => {}
            Some(Report::Rewired(_)) => panic!("T-RRT rewired a node"),
            Some(Report::Linked(_)) => panic!("T-RRT linked nodes beyond its trees"),
            None => panic!("not solved in time"),
        }
    };
    let planner = worker.stop().expect("the planner comes back");
    assert_eq!(planner.path(), Some(path));
    assert_eq!(reported.len() + planner.trees().len(), planner.nodes());
}
