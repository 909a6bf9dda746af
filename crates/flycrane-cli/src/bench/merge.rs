//! `flycrane bench merge DIR... --out DIR`: the shards' folders checked to be one
//! benchmark, whole, each run once ([`flycrane_bench::merge`]), then written as the one
//! folder, tables and figures a single machine would have made.

use super::report;
use crate::MergeArgs;
use anyhow::{Context, Result, bail};
use flycrane_bench::store::{self, Folder};
use std::process::ExitCode;

/// `flycrane bench merge`.
pub fn merge(args: &MergeArgs) -> Result<ExitCode> {
    let mut parts = Vec::new();
    for dir in &args.dirs {
        if let (Ok(a), Ok(b)) = (dir.canonicalize(), args.out.canonicalize())
            && a == b
        {
            bail!(
                "argument --out: {} is one of the folders merged; choose another",
                args.out.display()
            );
        }
        let (bench, records) = store::read(dir)
            .with_context(|| format!("cannot read the shard in {}", dir.display()))?;
        parts.push((dir.clone(), bench, records));
    }
    let (bench, records) = flycrane_bench::merge::merge(parts)?;
    let (folder, _) = Folder::open(&args.out, &bench, false)?;
    if let Some(file) = &args.ompl_log {
        for p in report::ompl_log_paths(file, &bench) {
            flycrane_core::output::Output::check(&p, "--ompl-log")?;
        }
    }
    for r in &records {
        folder.append(r)?;
    }
    folder.finish(&records)?;
    let printed = report::print(&bench, &records);
    let written = report::write_figures(&args.out, &bench, &records, &printed)?;
    eprintln!(
        "merged {} runs from {} folders; wrote {} to {}",
        records.len(),
        args.dirs.len(),
        written.join(", "),
        args.out.display()
    );
    if let Some(file) = &args.ompl_log {
        let paths = report::write_ompl_log(file, &bench, &records)?;
        let shown: Vec<String> = paths.iter().map(|p| p.display().to_string()).collect();
        eprintln!("wrote {}", shown.join(", "));
    }
    Ok(ExitCode::SUCCESS)
}
