//! `fly --simulate --trials N`: the simulated flight under random disturbances and robot
//! position errors ([`flycrane_sim::trials`]), in parallel, one line of figures per kind of
//! disturbance and size, and with `--out`, `trials.csv` (one row per trial).

use anyhow::Result;
use flycrane_core::flight::Schedule;
use flycrane_core::output::write_whole;
use flycrane_core::scene::Scene;
use flycrane_sim::trials::{self, Gusts, Outcome, Summary, Trials};
use rayon::prelude::*;
use std::fmt::Write as _;
use std::path::Path;

/// The trials' flags.
#[derive(clap::Args, Clone, Debug)]
pub struct TrialArgs {
    /// With --simulate: fly N trials per kind of disturbance and size, each with a random
    /// disturbance wrench on the platform and random robot position errors, and report the
    /// share with a slack cable, a tension out of range and a saturated thrust.
    #[arg(long, value_name = "N", requires = "simulate", value_parser = clap::value_parser!(u32).range(1..=100_000))]
    trials: Option<u32>,
    /// With --trials: how the disturbance varies: constant, gusty (a new wrench every 0.5 s,
    /// ramped), worst (lowering the tightest cable most), or all.
    #[arg(long, value_name = "KIND", default_value = "all", requires = "trials", value_parser = gusts)]
    gusts: Kinds,
    /// With --trials: the disturbances' sizes as multiples of the budget the schedule leaves,
    /// (1 − κ) of the wrench ellipsoid: 1 inside it; e.g. 1,1.2,2 to see what the margin buys.
    #[arg(long, value_name = "S,...", default_value = "1", requires = "trials", value_delimiter = ',', value_parser = scale)]
    disturbance_scale: Vec<f64>,
    /// With --trials: each robot's position error, standard deviation per axis, m.
    #[arg(long, value_name = "M", default_value_t = 0.005, requires = "trials", value_parser = sigma)]
    position_sigma: f64,
    /// With --trials: the first trial's seed (trial i: SEED + i).
    #[arg(long, value_name = "SEED", default_value_t = 1, requires = "trials")]
    trial_seed: u64,
}

/// `--gusts`: the kinds of disturbance to fly.
#[derive(Clone, Debug)]
struct Kinds(Vec<Gusts>);

fn gusts(text: &str) -> Result<Kinds, String> {
    match text.trim() {
        "all" => Ok(Kinds(Gusts::ALL.to_vec())),
        name => Gusts::from_name(name)
            .map(|g| Kinds(vec![g]))
            .ok_or_else(|| format!("expected constant, gusty, worst or all, got \"{text}\"")),
    }
}

fn scale(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(v) if v > 0.0 && v <= 100.0 => Ok(v),
        _ => Err(format!(
            "expected a multiple of the budget in (0, 100], got \"{text}\""
        )),
    }
}

fn sigma(text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(v) if (0.0..=1.0).contains(&v) => Ok(v),
        _ => Err(format!(
            "expected a standard deviation in [0, 1] m, got \"{text}\""
        )),
    }
}

/// Runs the trials `args` ask for (none without `--trials`), prints their figures and, with
/// `out`, writes `trials.csv`.
pub fn run(
    scene: &Scene,
    schedule: &Schedule,
    kappa: f64,
    args: &TrialArgs,
    out: Option<&Path>,
) -> Result<()> {
    let Some(count) = args.trials else {
        return Ok(());
    };
    let kinds = &args.gusts.0;
    let mut csv = String::from(
        "gusts,scale,trial,slack,tension_out,thrust_out,tracking_rms_m,tracking_max_m,lowest_tension_n\n",
    );
    println!(
        "trials: {count} per line, disturbances inside s x (1 - κ) of the wrench ellipsoid \
         (κ {kappa}), robot position errors σ {} m",
        args.position_sigma
    );
    for &s in &args.disturbance_scale {
        for &gusts in kinds {
            let batch = Trials {
                gusts,
                scale: s,
                kappa,
                sigma: args.position_sigma,
                count: count as usize,
                seed: args.trial_seed,
            };
            let outcomes: Vec<Outcome> = (0..batch.count)
                .into_par_iter()
                .map(|i| trials::trial(scene, schedule, &batch, i))
                .collect();
            println!("  {}", line(&batch, &trials::summarize(&outcomes)));
            for (i, o) in outcomes.iter().enumerate() {
                let _ = writeln!(
                    csv,
                    "{},{s},{i},{},{},{},{:e},{:e},{:e}",
                    gusts.name(),
                    o.slack,
                    o.tension_out,
                    o.thrust_out,
                    o.tracking.0,
                    o.tracking.1,
                    o.lowest_tension
                );
            }
        }
    }
    if let Some(dir) = out {
        write_whole(&dir.join("trials.csv"), "--out", csv.as_bytes())?;
        println!("wrote trials.csv to {}", dir.display());
    }
    Ok(())
}

/// One batch's line: its kind and size, the shares, the tracking spread.
fn line(batch: &Trials, s: &Summary) -> String {
    let pct = |x: f64| format!("{:.0}%", 100.0 * x);
    let (median, p95, max) = s.tracking_rms;
    format!(
        "{} x{}{}: slack {}, tension out of range {}, thrust saturated {}; tracking RMS median \
         {:.1} mm, 95% {:.1} mm, max {:.1} mm; lowest tension {:.2} N",
        batch.gusts.name(),
        batch.scale,
        if batch.scale <= 1.0 {
            " (inside)"
        } else {
            " (outside the budget)"
        },
        pct(s.slack),
        pct(s.tension_out),
        pct(s.thrust_out),
        1000.0 * median,
        1000.0 * p95,
        1000.0 * max,
        s.lowest_tension
    )
}
