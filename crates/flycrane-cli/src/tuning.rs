//! The planner-tuning flags that `plan`, `bench` and `view` share, made from the parameter
//! table: `--paper`, `--trees`, `--set NAME=VALUE`, and one `--NAME` flag per row (its
//! help, range and default from the row). They apply over the scene's `[planner]` table in
//! that order: the paper's values, then `--set`, then the per-row flags, then `--trees`.

use anyhow::{Result, anyhow, bail};
use clap::{Arg, ArgAction, ArgMatches, Args, Command, FromArgMatches};
use flycrane_core::planner::parameters::{Parameter, Settings, all, lookup};
use flycrane_core::planners::PlannerId;

/// What the tuning flags said.
#[derive(Clone, Debug, Default)]
pub struct TuningArgs {
    /// `--paper`.
    pub paper: bool,
    /// `--trees 1|2`.
    pub trees: Option<u8>,
    /// Each `--set NAME=VALUE`, as typed.
    pub set: Vec<String>,
    /// Each `--NAME VALUE` given: the row's name and the value as typed, in table order.
    pub flags: Vec<(&'static str, String)>,
}

impl TuningArgs {
    /// `settings` with these flags applied; an error names the flag and says why.
    pub fn apply(&self, mut s: Settings) -> Result<Settings> {
        if self.paper {
            s.apply_paper();
        }
        for item in &self.set {
            let Some((name, value)) = item.split_once('=') else {
                bail!("argument --set: expected NAME=VALUE, got \"{item}\"");
            };
            let name = name.trim();
            let p = lookup(name).map_err(|e| anyhow!("argument --set: {e}"))?;
            let v = p
                .parse(value)
                .map_err(|e| anyhow!("argument --set {name}: {e}"))?;
            p.put(&mut s, v);
        }
        for (name, text) in &self.flags {
            let p = lookup(name)?;
            let v = p
                .parse(text)
                .map_err(|e| anyhow!("argument --{}: {e}", p.flag()))?;
            p.put(&mut s, v);
        }
        if let Some(t) = self.trees {
            s.set("bidirectional", f64::from(t == 2))
                .map_err(|e| anyhow!("argument --trees: {e}"))?;
        }
        Ok(s)
    }

    /// Each row these flags set (`--set`, `--NAME`, `--trees` as `bidirectional`) with the
    /// flag as typed, in the order given.
    fn rows_given(&self) -> Vec<(&'static Parameter, String)> {
        let set = self.set.iter().filter_map(|item| {
            let name = item
                .split_once('=')
                .map_or(item.as_str(), |(n, _)| n)
                .trim();
            lookup(name).ok().map(|p| (p, format!("--set {item}")))
        });
        let flags = self.flags.iter().filter_map(|(name, text)| {
            lookup(name)
                .ok()
                .map(|p| (p, format!("--{} {text}", p.flag())))
        });
        let trees = self.trees.and_then(|t| {
            lookup("bidirectional")
                .ok()
                .map(|p| (p, format!("--trees {t}")))
        });
        set.chain(flags).chain(trees).collect()
    }

    /// One line for each flag that sets a row none of `planners` reads (it changes nothing;
    /// `--paper` aside, which sets whatever rows the paper has values for).
    pub fn unread_notes(&self, planners: &[PlannerId]) -> Vec<String> {
        self.rows_given()
            .into_iter()
            .filter(|(row, _)| !planners.iter().any(|p| p.reads(row)))
            .map(|(row, flag)| {
                let names: Vec<&str> = planners.iter().map(|p| p.name()).collect();
                let verb = if names.len() == 1 { "does" } else { "do" };
                format!(
                    "note: {flag}: {} {verb} not read `{}`, so it changes nothing (`--list-parameters --planner P` lists what P reads)",
                    names.join(", "),
                    row.name
                )
            })
            .collect()
    }

    /// Prints [`Self::unread_notes`] to stderr.
    pub fn note_unread(&self, planners: &[PlannerId]) {
        for note in self.unread_notes(planners) {
            eprintln!("{note}");
        }
    }
}

/// A string that lives as long as the program (clap's names are `&'static str`; the flags
/// are made once per run).
fn leak(s: String) -> &'static str {
    Box::leak(s.into_boxed_str())
}

impl Args for TuningArgs {
    fn augment_args(cmd: Command) -> Command {
        let mut cmd = cmd
            .arg(
                Arg::new("paper")
                    .long("paper")
                    .action(ArgAction::SetTrue)
                    .help(
                        "The paper's planner: one tree (Algorithm 1 as printed) and T_rate = 0.1; \
                         the other flags still apply on top",
                    ),
            )
            .arg(
                Arg::new("trees")
                    .long("trees")
                    .value_name("1|2")
                    .value_parser(clap::value_parser!(u8).range(1..=2))
                    .help("Trees: 2 (a start tree and a goal tree, the default) or 1 (the paper's Algorithm 1)"),
            )
            .arg(
                Arg::new("set")
                    .long("set")
                    .value_name("NAME=VALUE")
                    .action(ArgAction::Append)
                    .help("Set a planner parameter by its table name, e.g. --set temperature_rate=0.5 (repeatable)"),
            );
        for p in all() {
            let flag = p.flag();
            let mut arg = Arg::new(p.name)
                .long(leak(flag.clone()))
                .value_name(p.symbol)
                .allow_hyphen_values(true)
                .help(format!(
                    "{} [{}{}; default {}]",
                    p.help,
                    p.range_text(),
                    if p.unit.is_empty() {
                        String::new()
                    } else {
                        format!(", {}", p.unit)
                    },
                    p.format(p.default)
                ));
            if p.dashed() != flag {
                arg = arg.visible_alias(leak(p.dashed()));
            }
            cmd = cmd.arg(arg);
        }
        cmd
    }

    fn augment_args_for_update(cmd: Command) -> Command {
        Self::augment_args(cmd)
    }
}

impl FromArgMatches for TuningArgs {
    fn from_arg_matches(m: &ArgMatches) -> Result<Self, clap::Error> {
        let mut args = Self::default();
        args.update_from_arg_matches(m)?;
        Ok(args)
    }

    fn update_from_arg_matches(&mut self, m: &ArgMatches) -> Result<(), clap::Error> {
        self.paper = m.get_flag("paper");
        self.trees = m.get_one::<u8>("trees").copied();
        self.set = m
            .get_many::<String>("set")
            .map(|v| v.cloned().collect())
            .unwrap_or_default();
        self.flags = all()
            .iter()
            .filter_map(|p| m.get_one::<String>(p.name).map(|v| (p.name, v.clone())))
            .collect();
        Ok(())
    }
}

/// Prints the parameter table (`plan --list-parameters`): every row with the planners that
/// read it, or, for `planner`, only the rows it reads.
pub fn list_parameters(planner: Option<PlannerId>) {
    if let Some(a) = planner {
        let read = all().into_iter().filter(|p| a.reads(p)).count();
        println!(
            "the {read} of {} parameters {} reads (the others change nothing it does):",
            all().len(),
            a.name()
        );
    }
    println!(
        "{:<20} {:<7} {:>9} {:<24} {:<5} {:<28} help",
        "name", "symbol", "default", "range", "unit", "read by"
    );
    for p in all().iter().filter(|p| planner.is_none_or(|a| a.reads(p))) {
        println!(
            "{:<20} {:<7} {:>9} {:<24} {:<5} {:<28} {}{}",
            p.name,
            p.symbol,
            p.format(p.default),
            p.range_text(),
            p.unit,
            readers(p),
            p.help,
            if p.live { "" } else { " (fixed once running)" }
        );
    }
}

/// The planners that read `p`, by name: `all`, or a comma-separated list.
fn readers(p: &Parameter) -> String {
    let names: Vec<&str> = flycrane_core::planners::all()
        .into_iter()
        .filter(|&a| a.reads(p))
        .map(PlannerId::name)
        .collect();
    if names.len() == flycrane_core::planners::all().len() {
        "all".to_string()
    } else {
        names.join(",")
    }
}
