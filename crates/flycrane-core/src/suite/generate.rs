//! One problem, and a suite of them, as text: each problem's seed derived from the suite's
//! seed, the family and the index ([`problem_seed`]); the family's draw from a
//! [`ChaCha8Rng`] of that seed, written out (`super::emit`), checked
//! (`super::check`) and, where invalid, drawn again from the same generator (at most
//! [`MAX_ATTEMPTS`] times; then an error, never an invalid file). The ends are then put in
//! the order the family asked for (the costlier first, or last). No I/O.

use super::SuiteError;
use super::check::check_text;
use super::emit::scene_text;
use super::families::Family;
use super::manifest::SuiteProblem;
use super::spec::{EndOrder, GeneratedScene};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use std::path::PathBuf;

/// Draws of one problem before its family is said to fail.
pub const MAX_ATTEMPTS: usize = 500;

/// A generated, valid problem.
#[derive(Clone, Debug)]
pub struct GeneratedProblem {
    /// Its entry in the manifest.
    pub entry: SuiteProblem,
    /// Its scene's name, `<family>-<index:03>`.
    pub name: String,
    /// Its scene file's text.
    pub text: String,
    /// What was drawn, ends in their final order.
    pub scene: GeneratedScene,
    /// The costs of its start and goal.
    pub costs: [f64; 2],
    /// Draws it took (1: the first was valid).
    pub attempts: usize,
}

/// The seed of problem `index` of `family` in the suite seeded `suite_seed`: a SplitMix64
/// mix of the three (the family by its name's FNV-1a hash), stable across platforms and
/// Rust versions, kept under 2^53 so that any JSON reader reads it exactly.
pub fn problem_seed(suite_seed: u64, family: &str, index: usize) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in family.bytes() {
        h = (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3);
    }
    let mixed = splitmix(splitmix(suite_seed) ^ h);
    splitmix(mixed ^ index as u64) & ((1 << 53) - 1)
}

fn splitmix(x: u64) -> u64 {
    let mut z = x.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// The file of problem `index` of `family`, relative to the suite's folder.
pub fn problem_file(family: &str, index: usize) -> PathBuf {
    PathBuf::from(family).join(format!("{family}-{index:03}.toml"))
}

/// Problem `index` of `family` at `size` in the suite seeded `suite_seed`.
pub fn generate_problem(
    family: &dyn Family,
    size: f64,
    suite_seed: u64,
    index: usize,
) -> Result<GeneratedProblem, SuiteError> {
    check_size(size)?;
    let name = family.name();
    let seed = problem_seed(suite_seed, name, index);
    let file = problem_file(name, index);
    let entry = SuiteProblem {
        family: name.to_string(),
        size,
        index,
        seed,
        file: file.clone(),
    };
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut why = String::new();
    for attempt in 1..=MAX_ATTEMPTS {
        let mut scene = family.generate(size, &mut rng);
        let text = render(&entry, suite_seed, &scene);
        let shown = file.display().to_string();
        match check_text(&text, &shown) {
            Ok(mut costs) => {
                let swap = match scene.order {
                    EndOrder::AsDrawn => false,
                    EndOrder::StartCostlier => costs[0] < costs[1],
                    EndOrder::GoalCostlier => costs[0] > costs[1],
                };
                let text = if swap {
                    scene.body.swap_ends();
                    costs.swap(0, 1);
                    render(&entry, suite_seed, &scene)
                } else {
                    text
                };
                return Ok(GeneratedProblem {
                    name: scene_name(name, index),
                    entry,
                    text,
                    scene,
                    costs,
                    attempts: attempt,
                });
            }
            Err(e) => why = e.to_string(),
        }
    }
    Err(SuiteError::NoValidProblem {
        family: name.to_string(),
        index,
        attempts: MAX_ATTEMPTS,
        why,
    })
}

/// `problems` problems of each of `families` at `size`, family by family.
pub fn generate_suite(
    families: &[&dyn Family],
    problems: usize,
    size: f64,
    seed: u64,
) -> Result<Vec<GeneratedProblem>, SuiteError> {
    check_size(size)?;
    let mut out = Vec::with_capacity(families.len() * problems);
    for family in families {
        for index in 0..problems {
            out.push(generate_problem(*family, size, seed, index)?);
        }
    }
    Ok(out)
}

/// The families called `names` (each once, in the order given); `all` alone is every one.
pub fn families_named(names: &[&str]) -> Result<Vec<&'static dyn Family>, SuiteError> {
    if names == ["all"] {
        return Ok(super::families::FAMILIES.to_vec());
    }
    let mut out: Vec<&'static dyn Family> = Vec::new();
    for name in names {
        let f = super::families::family(name).ok_or_else(|| SuiteError::UnknownFamily {
            name: name.to_string(),
            known: super::families::names().join(", "),
        })?;
        if !out.iter().any(|g| g.name() == f.name()) {
            out.push(f);
        }
    }
    Ok(out)
}

fn check_size(size: f64) -> Result<(), SuiteError> {
    if (0.0..=1.0).contains(&size) {
        Ok(())
    } else {
        Err(SuiteError::Size(size))
    }
}

/// `window-003`.
pub fn scene_name(family: &str, index: usize) -> String {
    format!("{family}-{index:03}")
}

/// The scene file of `scene`, problem `entry` of the suite seeded `suite_seed`.
fn render(entry: &SuiteProblem, suite_seed: u64, scene: &GeneratedScene) -> String {
    let (family, size, index) = (&entry.family, entry.size, entry.index);
    let header = [
        format!(
            "Problem {index} of the `{family}` family of a generated problem suite (docs/suite.md):"
        ),
        format!("{}.", scene.what),
        format!(
            "Generated by `flycrane suite --out DIR --families {family} --size {size} --seed {suite_seed} --problems {}`",
            index + 1
        ),
        format!(
            "(or more problems, or more families): its generator's seed, {}, derives from the",
            entry.seed
        ),
        "suite's seed, the family and the index alone, so the same arguments write the same file."
            .into(),
    ];
    let description = format!(
        "{family} family, size {size}, seed {}: {}",
        entry.seed, scene.what
    );
    scene_text(
        &header,
        &scene_name(family, index),
        &description,
        &scene.body,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seeds_differ_by_family_index_and_suite_seed() {
        let a = problem_seed(1, "window", 0);
        assert_eq!(a, problem_seed(1, "window", 0));
        assert_ne!(a, problem_seed(1, "window", 1));
        assert_ne!(a, problem_seed(1, "slot", 0));
        assert_ne!(a, problem_seed(2, "window", 0));
    }

    #[test]
    fn sizes_outside_0_1_are_refused() {
        assert!(matches!(check_size(1.5), Err(SuiteError::Size(_))));
        assert!(matches!(check_size(f64::NAN), Err(SuiteError::Size(_))));
        assert!(check_size(0.0).is_ok() && check_size(1.0).is_ok());
    }

    #[test]
    fn families_are_found_by_name_or_all() {
        assert_eq!(
            families_named(&["all"]).unwrap().len(),
            super::super::families::FAMILIES.len()
        );
        let two = families_named(&["slot", "window", "slot"]).unwrap();
        assert_eq!(
            two.iter().map(|f| f.name()).collect::<Vec<_>>(),
            ["slot", "window"]
        );
        let e = families_named(&["slit"])
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        assert!(e.contains("\"slit\"") && e.contains("window"), "{e}");
    }
}
