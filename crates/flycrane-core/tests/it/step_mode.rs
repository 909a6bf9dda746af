//! Step mode: the planner's trace of one expansion reports the branch of Algorithms 1–3 that
//! decided it, with q_rand, q_near, q_new and the exact temperature update. Every case is
//! constructed: a plane whose samples are scripted, whose cost is a chosen function and whose
//! walls are chosen, so which branch is taken follows from the geometry, not from a seed.

use flycrane_core::planner::trace::{ExtendOutcome, StepTrace, Target};
use flycrane_core::planner::worker::{Command, Report, Worker};
use flycrane_core::planner::{
    Algorithm, Expansion, Limits, Params, Space, Transition, TransitionMode, TreePlanner,
};
use flycrane_core::spaces::costmap::{CostMap, Hill};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Duration;

type Point = [f64; 2];
type CostFn = Box<dyn Fn(&Point) -> f64 + Send + Sync>;

/// The plane, valid everywhere except in vertical bands `lo < x < hi`; `sample` returns the
/// script in order (then its last point again).
struct Scripted {
    samples: Vec<Point>,
    next: AtomicUsize,
    cost: CostFn,
    walls: Vec<(f64, f64)>,
}

impl Scripted {
    fn new(samples: Vec<Point>, cost: impl Fn(&Point) -> f64 + Send + Sync + 'static) -> Self {
        Self {
            samples,
            next: AtomicUsize::new(0),
            cost: Box::new(cost),
            walls: Vec::new(),
        }
    }

    fn with_wall(mut self, lo: f64, hi: f64) -> Self {
        self.walls.push((lo, hi));
        self
    }
}

impl Space for Scripted {
    type State = Point;

    fn sample(&self, _: &mut ChaCha8Rng) -> Point {
        let k = self.next.fetch_add(1, Ordering::SeqCst);
        self.samples[k.min(self.samples.len() - 1)]
    }

    fn distance(&self, a: &Point, b: &Point) -> f64 {
        ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
    }

    fn interpolate(&self, a: &Point, b: &Point, t: f64) -> Point {
        [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t]
    }

    fn cost(&self, p: &Point) -> Option<f64> {
        let blocked = self.walls.iter().any(|&(lo, hi)| p[0] > lo && p[0] < hi);
        (!blocked).then(|| (self.cost)(p))
    }

    fn embedding_dim(&self) -> usize {
        2
    }

    fn embed(&self, s: &Point, out: &mut [f64]) {
        out.copy_from_slice(s);
    }
}

const STEP: f64 = 0.3;
const RATE: f64 = 0.1;
/// Far from everything the scripts reach, so that no goal attempt happens unless asked for.
const FAR_GOAL: Point = [10.0, 10.0];

/// The paper's planner (one tree, deterministic test) with δ = 0.3, no goal bias and `T_init`.
fn params(initial_temperature: f64) -> Params {
    Params {
        bidirectional: false,
        step: STEP,
        edge_resolution: 0.01,
        goal_bias: 0.0,
        temperature_rate: RATE,
        initial_temperature,
        refinement_ratio: 0.1,
        max_cost: f64::INFINITY,
        transition: TransitionMode::Deterministic,
        ..Params::default()
    }
}

fn traced(space: Scripted, start: Point, goal: Point, params: Params) -> TreePlanner<Scripted> {
    let mut p = TreePlanner::new(space, start, goal, (Algorithm::Trrt, params), 7)
        .expect("valid start and goal");
    p.set_tracing(true);
    p
}

fn close(a: &Point, b: &Point) -> bool {
    (a[0] - b[0]).abs() < 1e-12 && (a[1] - b[1]).abs() < 1e-12
}

/// Steps once and returns the expansion and its trace.
fn step(p: &mut TreePlanner<Scripted>) -> (Expansion, StepTrace<Point>) {
    let e = p.step();
    let t = p.last_trace().expect("tracing is on").clone();
    (e, t)
}

#[test]
fn a_downhill_move_is_accepted_at_alg2_line2_and_leaves_t_alone() {
    let space = Scripted::new(vec![[1.0, 0.0]], |p| 2.0 - p[0]);
    let mut p = traced(space, [0.0, 0.0], FAR_GOAL, params(1e-6));
    let (e, t) = step(&mut p);
    assert!(matches!(e, Expansion::Added { node: 1, .. }), "{e:?}");
    assert_eq!(t.iteration, 1);
    assert_eq!(t.target, Target::Sample);
    assert_eq!(t.q_rand, [1.0, 0.0]);
    let x = &t.extension;
    assert_eq!((x.tree, x.near, x.q_near), (0, 0, [0.0, 0.0]));
    assert_eq!(x.distance, 1.0);
    assert!(close(&x.q_new.expect("q_new"), &[STEP, 0.0]), "{x:?}");
    assert_eq!(x.c_near, 2.0);
    assert_eq!(x.c_new, Some(2.0 - STEP));
    let ExtendOutcome::Added {
        node: 1,
        transition: Some(tr),
    } = x.outcome
    else {
        panic!("{:?}", x.outcome)
    };
    assert_eq!(tr.verdict, Transition::Downhill);
    assert_eq!((tr.c_i, tr.c_j), (2.0, 2.0 - STEP));
    assert_eq!(tr.threshold, None);
    assert_eq!(t.temperatures_before, vec![1e-6]);
    assert_eq!(t.temperatures_after, vec![1e-6]);
    assert_eq!(t.goal, None);
    assert_eq!(t.connection, None);
    let caption = t.to_string();
    assert!(caption.contains("downhill (l. 2)"), "{caption}");
    assert!(caption.contains("Alg. 1 l. 9"), "{caption}");
    assert_eq!(caption.lines().count(), 2, "{caption}");
}

#[test]
fn a_move_level_to_rounding_is_downhill_and_its_caption_says_so() {
    // A climb of one part in 10¹² is below the test's level tolerance (1e-9 relative).
    let space = Scripted::new(vec![[1.0, 0.0]], |p| 1.0e8 * (1.0 + 1e-12 * p[0]));
    let mut p = traced(space, [0.0, 0.0], FAR_GOAL, params(1e-6));
    let (_, t) = step(&mut p);
    let ExtendOutcome::Added {
        transition: Some(tr),
        ..
    } = t.extension.outcome
    else {
        panic!("{:?}", t.extension.outcome)
    };
    assert!(tr.c_j > tr.c_i);
    assert_eq!(tr.verdict, Transition::Downhill);
    assert!(t.to_string().contains("level with c_i"), "{t}");
    assert_eq!(t.temperatures_after, vec![1e-6]);
}

#[test]
fn an_accepted_uphill_move_cools_t_by_two_to_the_delta_over_a_tenth_of_the_cost_range() {
    // First a downhill node at y = −0.3 gives the tree a cost range; then a climb from the root.
    let cost = |p: &Point| 2.0 + p[1];
    let space = Scripted::new(vec![[0.0, -1.0], [0.0, 1.0]], cost);
    let mut p = traced(space, [0.0, 0.0], FAR_GOAL, params(1.0));
    step(&mut p);
    let (e, t) = step(&mut p);
    assert!(matches!(e, Expansion::Added { node: 2, .. }), "{e:?}");
    let x = &t.extension;
    assert_eq!((x.near, x.q_near), (0, [0.0, 0.0]));
    assert!(close(&x.q_new.expect("q_new"), &[0.0, STEP]));
    let ExtendOutcome::Added {
        transition: Some(tr),
        ..
    } = x.outcome
    else {
        panic!("{:?}", x.outcome)
    };
    let (c_i, c_j) = (cost(&[0.0, 0.0]), cost(&[0.0, STEP]));
    let range = cost(&[0.0, 0.0]) - cost(&[0.0, -STEP]);
    let probability = (-(c_j - c_i) / 1.0).exp();
    assert!(probability > 0.5);
    assert_eq!(tr.verdict, Transition::UphillAccepted { probability });
    assert_eq!(tr.threshold, Some(0.5));
    assert_eq!(tr.cost_range, range);
    let cooled = 1.0 / 2f64.powf((c_j - c_i) / (0.1 * range));
    assert_eq!(t.temperatures_before, vec![1.0]);
    assert_eq!(t.temperatures_after, vec![cooled]);
    assert_eq!(t.temperature_change(), (1.0, cooled));
    assert_eq!(p.temperature(), cooled);
    let caption = t.to_string();
    assert!(caption.contains("uphill"), "{caption}");
    assert!(caption.contains("accepted"), "{caption}");
    assert!(caption.contains("(l. 4)"), "{caption}");
}

#[test]
fn a_rejected_uphill_move_heats_t_by_two_to_the_rate_and_adds_nothing() {
    let space = Scripted::new(vec![[0.0, 1.0]], |p| 2.0 + p[1]);
    let mut p = traced(space, [0.0, 0.0], FAR_GOAL, params(1e-6));
    let (e, t) = step(&mut p);
    assert!(e == Expansion::Refused("uphill_rejected"), "{e:?}");
    assert_eq!(p.nodes(), 1);
    let x = &t.extension;
    assert!(close(&x.q_new.expect("q_new"), &[0.0, STEP]));
    let ExtendOutcome::TransitionRejected(tr) = x.outcome else {
        panic!("{:?}", x.outcome)
    };
    assert!(matches!(tr.verdict, Transition::UphillRejected { probability } if probability <= 0.5));
    assert_eq!(t.temperatures_after, vec![1e-6 * 2f64.powf(RATE)]);
    assert_eq!(tr.temperature_after, 1e-6 * 2f64.powf(RATE));
    let caption = t.to_string();
    assert!(caption.contains("rejected (l. 8)"), "{caption}");
    assert!(caption.contains("T·2^T_rate (l. 7)"), "{caption}");
}

#[test]
fn a_move_above_c_max_is_rejected_at_alg2_line1_without_touching_t() {
    let space = Scripted::new(vec![[0.0, 1.0]], |p| 2.0 + p[1]);
    let mut p = traced(
        space,
        [0.0, 0.0],
        FAR_GOAL,
        Params {
            max_cost: 2.1,
            ..params(1.0)
        },
    );
    let (e, t) = step(&mut p);
    assert_eq!(e, Expansion::Refused("above_max_cost"));
    let ExtendOutcome::TransitionRejected(tr) = t.extension.outcome else {
        panic!("{:?}", t.extension.outcome)
    };
    assert_eq!(tr.verdict, Transition::AboveMaxCost);
    assert_eq!(tr.c_max, 2.1);
    assert_eq!(t.temperatures_after, vec![1.0]);
    assert!(t.to_string().contains("> c_max = 2.1 -> rejected (l. 1)"));
}

#[test]
fn refinement_control_refuses_a_short_expansion_in_an_over_refined_tree() {
    // The first sample, 0.1 from the root, makes a refinement node (1 of 2 nodes > ρ · 2);
    // the second, 0.05 from that node, is refused.
    let space = Scripted::new(vec![[0.1, 0.0], [0.15, 0.0]], |_| 1.0);
    let mut p = traced(space, [0.0, 0.0], FAR_GOAL, params(1e-6));
    let (first, _) = step(&mut p);
    assert!(matches!(first, Expansion::Added { .. }));
    let (e, t) = step(&mut p);
    assert_eq!(e, Expansion::Refused("refinement_rejected"));
    assert_eq!(t.q_rand, [0.15, 0.0]);
    let x = &t.extension;
    assert_eq!((x.near, x.q_near), (1, [0.1, 0.0]));
    assert_eq!(x.q_new, None);
    let ExtendOutcome::RefinementRejected(r) = x.outcome else {
        panic!("{:?}", x.outcome)
    };
    assert_eq!((r.refinement_nodes, r.nodes), (1, 2));
    assert!((r.distance - 0.05).abs() < 1e-12);
    assert_eq!((r.step, r.ratio), (STEP, 0.1));
    assert_eq!(t.temperatures_before, t.temperatures_after);
    assert!(t.to_string().contains("Alg. 3 refinementControl"));
}

#[test]
fn an_invalid_q_new_is_reported_as_null_at_alg1_line7() {
    let space = Scripted::new(vec![[1.0, 0.0]], |_| 1.0).with_wall(0.28, 0.32);
    let mut p = traced(space, [0.0, 0.0], FAR_GOAL, params(1e-6));
    let (e, t) = step(&mut p);
    assert_eq!(e, Expansion::Invalid);
    let x = &t.extension;
    assert_eq!(x.outcome, ExtendOutcome::InvalidConfiguration);
    assert!(close(&x.q_new.expect("q_new"), &[STEP, 0.0]));
    assert_eq!(x.c_new, None);
    assert!(t.to_string().contains("q_new invalid"));
}

#[test]
fn a_valid_q_new_behind_a_wall_is_an_invalid_edge() {
    let space = Scripted::new(vec![[1.0, 0.0]], |_| 1.0).with_wall(0.1, 0.15);
    let mut p = traced(space, [0.0, 0.0], FAR_GOAL, params(1e-6));
    let (e, t) = step(&mut p);
    assert_eq!(e, Expansion::Invalid);
    let x = &t.extension;
    assert_eq!(x.outcome, ExtendOutcome::InvalidEdge);
    assert!(close(&x.q_new.expect("q_new"), &[STEP, 0.0]));
    assert_eq!(x.c_new, Some(1.0));
    assert!(t.to_string().contains("the edge q_near -> q_new is not"));
}

#[test]
fn a_sample_on_its_nearest_node_makes_no_progress() {
    let space = Scripted::new(vec![[0.0, 0.0]], |_| 1.0);
    let mut p = traced(space, [0.0, 0.0], FAR_GOAL, params(1e-6));
    let (e, t) = step(&mut p);
    assert_eq!(e, Expansion::Invalid);
    assert_eq!(t.extension.outcome, ExtendOutcome::NoProgress);
    assert_eq!(t.extension.q_new, None);
    assert!(t.to_string().contains("no progress"));
}

/// The random draw u the planner seeded with `seed` makes in its first uphill test: one
/// iteration draws the goal-bias number, then (the sample being scripted) the test's u.
fn first_draw_u(seed: u64) -> f64 {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let _goal_bias: f64 = rng.random_range(0.0..1.0);
    rng.random_range(0.0..1.0)
}

#[test]
fn the_random_test_compares_exp_minus_delta_over_t_with_its_draw_u() {
    let seed = 7;
    let u = first_draw_u(seed);
    // A climb whose probability is half of u is rejected; one halfway between u and 1 passes.
    for (probability, accepted) in [(u / 2.0, false), ((1.0 + u) / 2.0, true)] {
        let slope = -probability.ln() / STEP;
        let space = Scripted::new(vec![[0.0, 1.0]], move |p| 2.0 + slope * p[1]);
        let mut p = traced(
            space,
            [0.0, 0.0],
            FAR_GOAL,
            Params {
                transition: TransitionMode::Random,
                ..params(1.0)
            },
        );
        let (_, t) = step(&mut p);
        let tr = match t.extension.outcome {
            ExtendOutcome::Added {
                transition: Some(tr),
                ..
            }
            | ExtendOutcome::TransitionRejected(tr) => tr,
            other => panic!("{other:?}"),
        };
        assert_eq!(tr.threshold, Some(u));
        assert_eq!(tr.verdict.accepted(), accepted, "{tr:?}");
        // A lone root has costRange 0: an accepted climb leaves T; a rejected one heats it.
        let after = if accepted { 1.0 } else { 2f64.powf(RATE) };
        assert_eq!(t.temperatures_after, vec![after]);
        assert!(
            t.to_string()
                .contains(&format!("u = {}", (u * 1000.0).round() / 1000.0))
        );
    }
}

#[test]
fn a_new_node_within_step_of_the_goal_tries_the_goal_edge_through_the_transition_test() {
    let space = Scripted::new(vec![[1.0, 0.0]], |_| 1.0);
    let mut p = traced(space, [0.0, 0.0], [0.5, 0.0], params(1e-6));
    let (e, t) = step(&mut p);
    assert!(matches!(e, Expansion::Added { solved: true, .. }), "{e:?}");
    let g = t.goal.expect("a goal attempt");
    assert!((g.distance - 0.2).abs() < 1e-12);
    assert!(!g.at_goal && g.edge_valid && g.reached);
    assert_eq!(
        g.transition.map(|tr| tr.verdict),
        Some(Transition::Downhill)
    );
    assert!(t.solved);
    assert!(t.to_string().contains("path complete"));
}

fn two_trees() -> Params {
    Params {
        bidirectional: true,
        ..params(1e-6)
    }
}

#[test]
fn two_trees_the_goal_tree_connects_step_by_step_until_it_reaches_the_new_node() {
    // Start (0, 0), goal (1, 0), δ = 0.3: the start tree steps to (0.3, 0); the goal tree
    // steps from (1, 0) to (0.7, 0), (0.4, 0), then reaches (0.3, 0).
    let space = Scripted::new(vec![], |_| 1.0);
    let mut p = traced(space, [0.0, 0.0], [1.0, 0.0], two_trees());
    let (e, t) = step(&mut p);
    assert!(
        matches!(
            e,
            Expansion::Added {
                tree: 0,
                node: 1,
                solved: true,
                ..
            }
        ),
        "{e:?}"
    );
    assert_eq!(t.target, Target::OtherRoot);
    assert_eq!(t.q_rand, [1.0, 0.0]);
    let c = t.connection.as_ref().expect("a connection attempt");
    assert_eq!((c.tree, c.target), (1, 1));
    assert!(c.joined);
    let outcomes: Vec<_> = c.steps.iter().map(|s| s.outcome).collect();
    assert!(
        matches!(
            outcomes[..],
            [
                ExtendOutcome::Added { node: 1, .. },
                ExtendOutcome::Added { node: 2, .. },
                ExtendOutcome::Reached { .. }
            ]
        ),
        "{outcomes:?}"
    );
    let nears: Vec<u32> = c.steps.iter().map(|s| s.near).collect();
    assert_eq!(nears, vec![0, 1, 2]);
    for (s, x) in c.steps.iter().zip([0.7, 0.4, 0.3]) {
        assert_eq!(s.tree, 1);
        assert!(close(&s.q_new.expect("q_new"), &[x, 0.0]), "{s:?}");
    }
    assert_eq!(t.temperatures_before.len(), 2);
    let caption = t.to_string();
    assert!(
        caption.contains("connect: goal tree extended 3 steps, joined"),
        "{caption}"
    );
}

#[test]
fn two_trees_a_connection_stops_at_the_first_invalid_edge() {
    let space = Scripted::new(vec![], |_| 1.0).with_wall(0.5, 0.55);
    let mut p = traced(space, [0.0, 0.0], [1.0, 0.0], two_trees());
    let (e, t) = step(&mut p);
    assert!(matches!(e, Expansion::Added { solved: false, .. }), "{e:?}");
    let c = t.connection.expect("a connection attempt");
    assert!(!c.joined);
    assert_eq!(c.steps.len(), 2);
    assert!(matches!(
        c.steps[0].outcome,
        ExtendOutcome::Added { node: 1, .. }
    ));
    assert_eq!(c.steps[1].outcome, ExtendOutcome::InvalidEdge);
    assert!(close(&c.steps[1].q_new.expect("q_new"), &[0.4, 0.0]));
    assert_eq!(p.trees()[1].len(), 2);
}

fn hilly() -> CostMap {
    CostMap {
        min: [0.0, 0.0],
        max: [10.0, 10.0],
        base: 1.0,
        hills: vec![Hill {
            centre: [5.0, 5.0],
            height: 4.0,
            sigma: 1.5,
        }],
        discs: vec![([5.0, 2.0], 1.0)],
        floor: 0.1,
        ..CostMap::default()
    }
}

#[test]
fn tracing_changes_nothing_the_planner_does_and_off_records_nothing() {
    for bidirectional in [false, true] {
        let params = Params {
            bidirectional,
            ..Params::paper()
        };
        let run = |tracing: bool| {
            let mut p = TreePlanner::new(
                hilly(),
                [1.0, 5.0],
                [9.0, 5.0],
                (Algorithm::Trrt, params),
                11,
            )
            .unwrap();
            p.set_tracing(tracing);
            let mut traces = 0;
            for _ in 0..400 {
                p.step();
                traces += p.last_trace().is_some() as usize;
            }
            let states: Vec<Vec<Point>> = p
                .trees()
                .iter()
                .map(|t| t.nodes().iter().map(|n| n.state).collect())
                .collect();
            (states, *p.counters(), p.temperatures(), traces)
        };
        let (off, on) = (run(false), run(true));
        assert_eq!(off.0, on.0);
        assert_eq!(off.1, on.1);
        assert_eq!(off.2, on.2);
        assert_eq!(off.3, 0);
        assert!(on.3 > 0);
    }
}

#[test]
fn every_traced_step_agrees_with_the_planners_counters() {
    // Over a real run the traces' branches add up to the counters.
    let mut p = TreePlanner::new(
        hilly(),
        [1.0, 5.0],
        [9.0, 5.0],
        (Algorithm::Trrt, Params::paper()),
        5,
    )
    .unwrap();
    p.set_tracing(true);
    let (mut added, mut refined, mut invalid) = (0, 0, 0);
    for _ in 0..300 {
        if p.is_finished() {
            break;
        }
        p.step();
        let t = p.last_trace().unwrap();
        assert_eq!(t.iteration, p.expansions());
        match t.extension.outcome {
            ExtendOutcome::Added { .. } => added += 1,
            ExtendOutcome::RefinementRejected(_) => refined += 1,
            ExtendOutcome::InvalidConfiguration | ExtendOutcome::InvalidEdge => invalid += 1,
            _ => {}
        }
        assert_eq!(t.temperatures_after, p.temperatures());
    }
    let c = p.counters();
    assert!(added > 0);
    assert_eq!(Some(refined), c.get("refinement_rejected"));
    assert_eq!(invalid, c.invalid);
    assert_eq!(added, c.added);
}

#[test]
fn the_worker_sends_the_trace_of_a_single_step() {
    let space = Scripted::new(vec![[0.0, 1.0]], |p| 2.0 + p[1]);
    let planner = TreePlanner::new(
        space,
        [0.0, 0.0],
        FAR_GOAL,
        (Algorithm::Trrt, params(1e-6)),
        3,
    )
    .unwrap();
    let worker = Worker::spawn(Box::new(planner), Limits::default());
    worker.send(Command::SetTracing(true));
    worker.send(Command::Step(1));
    // The trace comes in order with the reports: after the step's nodes, before its status.
    let mut traces = Vec::new();
    let status = loop {
        match worker.next(Duration::from_secs(10)) {
            Some(Report::Status(s)) if s.expansions == 1 && !s.running => break s,
            Some(Report::Trace(t)) => traces.push(t),
            Some(_) => {}
            None => panic!("the worker went quiet"),
        }
    };
    assert!(status.tracing);
    assert_eq!(traces.len(), 1);
    let t = &traces[0];
    assert_eq!(t.iteration, 1);
    assert!(matches!(
        t.extension.outcome,
        ExtendOutcome::TransitionRejected(_)
    ));
    // Switched off, a step sends no trace.
    worker.send(Command::SetTracing(false));
    worker.send(Command::Step(1));
    loop {
        match worker.next(Duration::from_secs(10)) {
            Some(Report::Status(s)) if s.expansions == 2 && !s.running => {
                assert!(!s.tracing);
                break;
            }
            Some(Report::Trace(t)) => panic!("a trace with tracing off: {t}"),
            Some(_) => {}
            None => panic!("the worker went quiet"),
        }
    }
    std::thread::sleep(Duration::from_millis(50));
    assert!(
        worker
            .drain()
            .iter()
            .all(|r| !matches!(r, Report::Trace(_)))
    );
}
