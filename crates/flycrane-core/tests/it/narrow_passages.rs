//! Narrow passages (docs/decisions/0011-narrow-passages.md): every edge of every path the
//! default planners return passes the validator itself at the edge resolution (not the
//! planner's own check), on random suite problems; runs repeat per seed with the guide on;
//! the guide finds the window that uniform sampling misses; `--paper` samples uniformly.

use flycrane_core::kinds::FlyCraneProblem;
use flycrane_core::kinds::{self, SceneFile};
use flycrane_core::model::Configuration;
use flycrane_core::planner::{Algorithm, Space, Unobserved};
use flycrane_core::planning::{self, Job};
use flycrane_core::suite::{FAMILIES, generate_problem};
use proptest::prelude::*;

use flycrane_core::problem::Problem;
use flycrane_core::scene::load::DiskAssets;

/// Problems of the suite need no assets.
fn no_assets() -> DiskAssets {
    DiskAssets { dir: ".".into() }
}

/// Problem `index` of the FlyCrane family `family` at `size`, suite seed `seed`.
fn problem(family: &str, size: f64, seed: u64, index: usize) -> FlyCraneProblem {
    let f = FAMILIES
        .iter()
        .find(|f| f.name() == family)
        .unwrap_or_else(|| panic!("no family {family}"));
    let p = generate_problem(*f, size, seed, index).expect("a problem");
    match kinds::load_any_str(&p.text, "x.toml", None, &no_assets()).expect("it loads") {
        SceneFile::FlyCrane(s) => FlyCraneProblem::new(s),
        _ => panic!("{family}: not a FlyCrane scene"),
    }
}

/// The job with the problem's settings, limited to `expansions`.
fn job(problem: &FlyCraneProblem, algorithm: Algorithm, seed: u64, expansions: u64) -> Job {
    let mut job = Job::for_problem(problem, algorithm, seed);
    job.settings.max_expansions = expansions as f64;
    job.settings.max_time_s = f64::INFINITY;
    job
}

/// Every configuration the edge resolution puts on each edge of `path` (as the planner spaces
/// them), checked by the validator (statics, bounds and contact), the edge named where one
/// fails.
fn assert_every_edge_valid(
    problem: &FlyCraneProblem,
    path: &[Configuration],
    resolution: f64,
    what: &str,
) {
    let space = problem.space();
    for (k, w) in path.windows(2).enumerate() {
        let steps = (space.distance(&w[0], &w[1]) / resolution).ceil().max(1.0) as usize;
        for i in 0..=steps {
            let q = space.interpolate(&w[0], &w[1], i as f64 / steps as f64);
            let r = space.validator().inspect(&q);
            assert!(
                r.valid,
                "{what}: edge {k} at {i}/{steps}: {:?}",
                r.violations
            );
        }
    }
}

const FLYCRANE_FAMILIES: [&str; 8] = [
    "open_octahedral",
    "open_generic",
    "window",
    "slot",
    "forest",
    "rubble",
    "plate_hole",
    "low_ceiling",
];

proptest! {
    #![proptest_config(ProptestConfig { cases: 8, ..ProptestConfig::default() })]

    #[test]
    fn every_returned_edge_passes_the_validator(
        k in 0usize..8, index in 0usize..100, seed in 1u64..1000, anytime in any::<bool>()
    ) {
        let family = FLYCRANE_FAMILIES[k];
        let problem = problem(family, 0.5, seed, index);
        let algorithm = if anytime { Algorithm::AtRrt } else { Algorithm::Trrt };
        let job = job(&problem, algorithm, seed, 20_000);
        let run = planning::run(&problem, &job, &mut Unobserved).expect("it starts");
        let resolution = job.settings.params.edge_resolution;
        let what = format!("{family} #{index} seed {seed} {algorithm:?}");
        for path in [&run.raw_path, &run.path].into_iter().flatten() {
            assert_every_edge_valid(&problem, path, resolution, &what);
        }
    }
}

#[test]
fn the_guide_finds_the_window_and_runs_repeat() {
    let problem = problem("window", 0.7, 1, 0);
    let solved = |guide: f64, seed: u64| {
        let mut job = job(&problem, Algorithm::Trrt, seed, 60_000);
        job.settings.params.sampling.guided = guide;
        let run = planning::run(&problem, &job, &mut Unobserved).expect("it starts");
        (run.raw_path, run.expansions)
    };
    let default = Job::for_problem(&problem, Algorithm::Trrt, 1)
        .settings
        .params
        .sampling
        .guided;
    assert!(default > 0.0, "the guide is on by default");
    let guided: Vec<_> = (1..=3).map(|seed| solved(default, seed)).collect();
    let uniform: Vec<_> = (1..=3).map(|seed| solved(0.0, seed)).collect();
    let count =
        |runs: &[(Option<Vec<Configuration>>, u64)]| runs.iter().filter(|r| r.0.is_some()).count();
    assert!(
        count(&guided) > count(&uniform),
        "guided solved {} of 3, uniform {} of 3 in 60,000 expansions",
        count(&guided),
        count(&uniform)
    );
    let again = solved(default, 1);
    assert_eq!(again.1, guided[0].1, "the same seed, the same run");
    assert_eq!(again.0, guided[0].0);
}

#[test]
fn the_paper_samples_uniformly() {
    let problem = FlyCraneProblem::new(flycrane_core::scene::builtin::rescue().expect("Rescue"));
    let mut job = Job::for_problem(&problem, Algorithm::Trrt, 1);
    job.settings.apply_paper();
    let s = job.settings.params.sampling;
    assert_eq!((s.bridge, s.guided, s.uniform_share()), (0.0, 0.0, 1.0));
}

#[test]
fn a_race_is_won_by_the_fewest_expansions_and_repeats() {
    let problem = FlyCraneProblem::new(flycrane_core::scene::builtin::rescue().expect("Rescue"));
    let mut job = job(&problem, Algorithm::Trrt, 5, 200_000);
    job.threads = 3;
    let raced = planning::run(&problem, &job, &mut Unobserved).expect("it starts");
    let race = raced.race.expect("a race report");
    assert_eq!(race.threads, 3);
    // Each thread's run alone: the winner is the one whose first path took the fewest
    // expansions (ties to the lower thread).
    let alone: Vec<_> = (0..3)
        .map(|k| {
            let own = Job {
                seed: planning::race::thread_seed(5, k),
                threads: 1,
                ..job
            };
            planning::run(&problem, &own, &mut Unobserved).expect("it starts")
        })
        .collect();
    let fewest = (0..3)
        .filter(|&k| alone[k].raw_path.is_some())
        .min_by_key(|&k| alone[k].expansions)
        .expect("Rescue is solved");
    assert_eq!(race.winner, fewest);
    assert_eq!(race.winner_seed, planning::race::thread_seed(5, fewest));
    // The winner's path and its smoothing are those of its run alone.
    assert_eq!(raced.raw_path, alone[fewest].raw_path);
    assert_eq!(raced.path, alone[fewest].path);
    assert_eq!(raced.expansions, alone[fewest].expansions);
    // And the race repeats.
    let again = planning::run(&problem, &job, &mut Unobserved).expect("it starts");
    let again_race = again.race.expect("a race report");
    assert_eq!(
        (again_race.winner, again_race.winner_seed),
        (race.winner, race.winner_seed)
    );
    assert_eq!(again.path, raced.path);
}
