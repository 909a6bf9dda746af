//! `flycrane suite`: generate a problem suite into a folder (docs/suite.md), a line per
//! family; `--list` names the families; `--verify SECONDS` plans every problem with T-RRT
//! and reports (and writes into `verify.json`) the ones not solved in time.

use anyhow::{Context, Result, anyhow};
use flycrane_core::suite::{self, Family, GeneratedProblem, VerifyEntry, VerifyReport};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

/// `suite`'s arguments.
#[derive(clap::Args)]
pub struct SuiteArgs {
    /// The suite's folder (created; refused where it holds anything, unless --force).
    #[arg(long, value_name = "DIR", required_unless_present = "list")]
    out: Option<PathBuf>,
    /// The families, comma-separated, or `all` (`--list` names them).
    #[arg(long, value_name = "a,b,...|all", default_value = "all")]
    families: String,
    /// Problems per family.
    #[arg(long, value_name = "N", default_value_t = 10, value_parser = clap::value_parser!(u64).range(1..=1000))]
    problems: u64,
    /// How tight each family's passage is: 0 loosest, 1 tightest.
    #[arg(long, value_name = "S", default_value_t = 0.5, value_parser = unit_size)]
    size: f64,
    /// The suite's seed: each problem's generator is seeded from it, its family and its index.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Write into a folder that holds something (an earlier suite's files are removed first).
    #[arg(long)]
    force: bool,
    /// Then plan every problem with T-RRT for at most SECONDS, and report (and write into
    /// DIR/verify.json) the problems it did not solve in time.
    #[arg(long, value_name = "SECONDS", value_parser = crate::positive_seconds)]
    verify: Option<f64>,
    /// Worker threads for --verify (default: one per core).
    #[arg(long, value_parser = clap::value_parser!(u64).range(1..=1024), requires = "verify")]
    threads: Option<u64>,
    /// List the families, each with what it is and what its size changes, and exit.
    #[arg(long, conflicts_with_all = ["out", "verify"])]
    list: bool,
}

/// A size: a number in [0, 1].
fn unit_size(text: &str) -> Result<f64, super::NumberError> {
    use super::NumberError;
    match text.trim().parse::<f64>() {
        Ok(v) if (0.0..=1.0).contains(&v) => Ok(v),
        Ok(v) => Err(NumberError::Outside("[0, 1] (0 loosest, 1 tightest)", v)),
        Err(_) => Err(NumberError::NotANumber(text.to_string(), "")),
    }
}

/// `flycrane suite`.
pub fn suite(args: &SuiteArgs) -> Result<ExitCode> {
    if args.list {
        list();
        return Ok(ExitCode::SUCCESS);
    }
    let Some(dir) = args.out.as_deref() else {
        return Err(anyhow!("argument --out: a folder is needed"));
    };
    let names: Vec<&str> = args.families.split(',').map(str::trim).collect();
    let families =
        suite::families_named(&names).map_err(|e| anyhow!("argument --families: {e}"))?;
    let started = Instant::now();
    let problems = suite::generate_suite(&families, args.problems as usize, args.size, args.seed)?;
    suite::write_suite(dir, args.seed, &problems, args.force).map_err(|e| match e {
        suite::SuiteError::NotEmpty { .. } => {
            anyhow!("argument --out: {e} (--force writes the suite into it anyway)")
        }
        e => anyhow!("argument --out: {e}"),
    })?;
    for family in &families {
        print_family(dir, *family, &problems);
    }
    println!(
        "wrote {} ({} problems, size {}, seed {}) in {:.1} s",
        dir.join(suite::MANIFEST_FILE).display(),
        problems.len(),
        args.size,
        args.seed,
        started.elapsed().as_secs_f64()
    );
    if let Some(seconds) = args.verify {
        verify(dir, &problems, &families, seconds, args.threads)?;
    }
    Ok(ExitCode::SUCCESS)
}

/// `--list`.
fn list() {
    let width = suite::FAMILIES
        .iter()
        .map(|f| f.name().len())
        .max()
        .unwrap_or(0);
    for f in suite::FAMILIES {
        println!("{:width$}  {}", f.name(), f.summary());
        println!("{:width$}  size: {}", "", f.size_meaning());
    }
}

/// The family's line: how many problems, where, and how many draws were redrawn.
fn print_family(dir: &Path, family: &dyn Family, problems: &[GeneratedProblem]) {
    let mine: Vec<&GeneratedProblem> = problems
        .iter()
        .filter(|p| p.entry.family == family.name())
        .collect();
    let redrawn: usize = mine.iter().map(|p| p.attempts - 1).sum();
    let costlier = mine.iter().filter(|p| p.costs[0] > p.costs[1]).count();
    println!(
        "{:16} {} problems in {} ({} draws redrawn; start costlier than goal in {})",
        family.name(),
        mine.len(),
        dir.join(family.name()).display(),
        redrawn,
        costlier
    );
}

/// `--verify`: T-RRT on every problem, a line per family, `verify.json`.
fn verify(
    dir: &Path,
    problems: &[GeneratedProblem],
    families: &[&dyn Family],
    seconds: f64,
    threads: Option<u64>,
) -> Result<()> {
    let threads = threads.map_or_else(
        || std::thread::available_parallelism().map_or(1, |n| n.get()),
        |n| n as usize,
    );
    println!(
        "verifying: T-RRT (seed {}, no smoothing) on {} problems, at most {seconds} s each, {threads} at a time",
        suite::verify::VERIFY_SEED,
        problems.len()
    );
    let done = |e: &VerifyEntry| {
        if !e.solved {
            eprintln!("  not solved in {seconds} s: {}", e.file.display());
        }
    };
    let report = suite::verify(problems, seconds, threads, &done)?;
    suite::write_verify(dir, &report).context("argument --out")?;
    for family in families {
        print_verified(family.name(), &report, seconds);
    }
    println!(
        "wrote {}: {} of {} problems not solved in {seconds} s",
        dir.join(suite::VERIFY_FILE).display(),
        report.unsolved.len(),
        report.problems.len()
    );
    Ok(())
}

/// One family's line of the check: solved share, median time, the unsolved.
fn print_verified(family: &str, report: &VerifyReport, seconds: f64) {
    let mine: Vec<&VerifyEntry> = report
        .problems
        .iter()
        .filter(|e| e.family == family)
        .collect();
    let mut times: Vec<f64> = mine.iter().filter(|e| e.solved).map(|e| e.time_s).collect();
    times.sort_by(f64::total_cmp);
    let median = times
        .get(times.len() / 2)
        .map_or(String::from("-"), |t| format!("{t:.2} s"));
    let unsolved: Vec<String> = mine
        .iter()
        .filter(|e| !e.solved)
        .map(|e| suite::generate::scene_name(&e.family, e.index))
        .collect();
    let tail = if unsolved.is_empty() {
        String::new()
    } else {
        format!("; not solved: {}", unsolved.join(", "))
    };
    println!(
        "{family:16} T-RRT solved {} of {} within {seconds} s (median {median}, slowest {}){tail}",
        times.len(),
        mine.len(),
        times
            .last()
            .map_or(String::from("-"), |t| format!("{t:.2} s"))
    );
}
