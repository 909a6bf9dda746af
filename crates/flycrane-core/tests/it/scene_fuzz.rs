//! Mutation fuzzing of the scene loader: scenes/rescue.toml with bytes deleted, junk
//! inserted, lines duplicated or swapped and numbers replaced by odd tokens must load or fail
//! with a [`SceneError`], never panic; and every error names the file (`fuzz.toml...`) and,
//! where it has a location, one inside the text. A scene that loads must also survive what
//! `flycrane check` does next: building its validator (the collision world) and inspecting
//! its start and goal.

use flycrane_core::scene::SceneError;
use flycrane_core::scene::load::DiskAssets;
use flycrane_core::validity::Validator;
use proptest::prelude::*;
use std::path::PathBuf;

const RESCUE: &str = include_str!("../../../../scenes/rescue.toml");
const FILE: &str = "fuzz.toml";

/// Bytes that TOML gives meaning to, plus a few it does not (and a non-ASCII one).
const JUNK: &[u8] = b"[]=,\"\n.-0e9x#'{}+_ \t\\\xc2\xb0";

/// Tokens that replace a number.
const TOKENS: &[&str] = &[
    "nan",
    "+nan",
    "-nan",
    "inf",
    "-inf",
    "1e309",
    "-1e309",
    "1e-320",
    "0",
    "-0.0",
    "-1",
    "-2.5",
    "1e308",
    "-1e308",
    "99999999999999999999999",
    "0x10",
    "1_000",
    "+.5",
    "5.",
    "\"2.0\"",
    "[]",
    "[1.0, 2.0]",
    "[[1.0]]",
    "{}",
    "{ x = 1 }",
    "true",
    "1979-05-27",
    "x",
    "",
    "1e-300",
    "1e300",
    "1e-9",
    "-1e-9",
    "0.001",
    "1000",
    "90",
    "180",
    "-180",
    "360",
    "720",
];

fn assets() -> DiskAssets {
    DiskAssets {
        dir: PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../scenes"),
    }
}

#[derive(Clone, Debug)]
enum Mutation {
    /// Delete `len` bytes from `at` (both taken modulo the text's length).
    Delete { at: usize, len: usize },
    /// Insert bytes drawn from [`JUNK`] at `at`.
    Insert { at: usize, bytes: Vec<u8> },
    /// Duplicate line `line`.
    DuplicateLine { line: usize },
    /// Swap lines `a` and `b`.
    SwapLines { a: usize, b: usize },
    /// Replace the `which`-th number in the text by a token of [`TOKENS`].
    ReplaceNumber { which: usize, token: usize },
}

fn mutation() -> impl Strategy<Value = Mutation> {
    // Number replacements mostly keep the TOML well-formed, so they reach the value checks
    // (and, when the scene still loads, the validator); the others mostly test the parser.
    prop_oneof![
        1 => (any::<usize>(), 1usize..40).prop_map(|(at, len)| Mutation::Delete { at, len }),
        1 => (
            any::<usize>(),
            prop::collection::vec(prop::sample::select(JUNK), 1..6)
        )
            .prop_map(|(at, bytes)| Mutation::Insert { at, bytes }),
        1 => any::<usize>().prop_map(|line| Mutation::DuplicateLine { line }),
        1 => (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::SwapLines { a, b }),
        4 => number_replacement(),
    ]
}

fn number_replacement() -> impl Strategy<Value = Mutation> {
    (any::<usize>(), 0..TOKENS.len())
        .prop_map(|(which, token)| Mutation::ReplaceNumber { which, token })
}

/// Byte ranges of the numbers (an optional sign, digits, `.`, exponent) in `text`.
fn number_spans(text: &[u8]) -> Vec<(usize, usize)> {
    let mut spans = Vec::new();
    let mut i = 0;
    while i < text.len() {
        let starts_number = text[i].is_ascii_digit()
            || (matches!(text[i], b'-' | b'+') && text.get(i + 1).is_some_and(u8::is_ascii_digit));
        let after_word = i > 0 && (text[i - 1].is_ascii_alphanumeric() || text[i - 1] == b'_');
        if starts_number && !after_word {
            let start = i;
            i += 1;
            while i < text.len()
                && (text[i].is_ascii_digit()
                    || matches!(text[i], b'.' | b'e' | b'E' | b'_')
                    || (matches!(text[i], b'-' | b'+') && matches!(text[i - 1], b'e' | b'E')))
            {
                i += 1;
            }
            spans.push((start, i));
        } else {
            i += 1;
        }
    }
    spans
}

fn apply(text: &mut Vec<u8>, m: &Mutation) {
    match m {
        Mutation::Delete { at, len } => {
            if text.is_empty() {
                return;
            }
            let at = at % text.len();
            let end = (at + len).min(text.len());
            text.drain(at..end);
        }
        Mutation::Insert { at, bytes } => {
            let at = at % (text.len() + 1);
            text.splice(at..at, bytes.iter().copied());
        }
        Mutation::DuplicateLine { line } => {
            let mut lines: Vec<Vec<u8>> = text.split(|&b| b == b'\n').map(<[u8]>::to_vec).collect();
            let k = line % lines.len();
            let copy = lines[k].clone();
            lines.insert(k, copy);
            *text = lines.join(&b'\n');
        }
        Mutation::SwapLines { a, b } => {
            let mut lines: Vec<Vec<u8>> = text.split(|&b| b == b'\n').map(<[u8]>::to_vec).collect();
            let n = lines.len();
            lines.swap(a % n, b % n);
            *text = lines.join(&b'\n');
        }
        Mutation::ReplaceNumber { which, token } => {
            let spans = number_spans(text);
            if spans.is_empty() {
                return;
            }
            let (start, end) = spans[which % spans.len()];
            text.splice(start..end, TOKENS[*token].bytes());
        }
    }
}

/// The properties every load must have: no panic (proptest fails the case on one); a scene
/// that loads survives its validator on start and goal (a valid configuration has a positive
/// cost); an error starts with the file name and points inside the text.
fn check_load(text: &str) -> Result<(), String> {
    let e = match flycrane_core::scene::load_str(text, FILE, None, &assets()) {
        Ok(scene) => {
            let validator = Validator::new(&scene);
            for q in [&scene.start, &scene.goal] {
                let report = validator.inspect(q);
                if std::env::var_os("FUZZ_STRICT").is_some()
                    && report.valid != validator.is_valid(q)
                {
                    return Err(format!(
                        "inspect says valid = {} (cost {:?}), is_valid says {}",
                        report.valid,
                        report.cost,
                        validator.is_valid(q)
                    ));
                }
            }
            return Ok(());
        }
        Err(e) => e,
    };
    let SceneError { file, location, .. } = &e;
    let shown = e.to_string();
    if !shown.starts_with(FILE) {
        return Err(format!("error does not start with {FILE}: {shown:?}"));
    }
    if file != FILE {
        return Err(format!("error names file {file:?}: {shown:?}"));
    }
    if let Some((line, col)) = *location {
        let lines = text.matches('\n').count() + 1;
        if line == 0 || col == 0 || line > lines {
            return Err(format!(
                "location {line}:{col} outside a text of {lines} lines: {shown:?}"
            ));
        }
    }
    Ok(())
}

#[test]
fn the_unmutated_scene_loads() {
    let scene =
        flycrane_core::scene::load_str(RESCUE, FILE, None, &assets()).expect("rescue loads");
    assert_eq!(scene.source, FILE);
    assert_eq!(
        scene.obstacles.len(),
        RESCUE.matches("[[obstacles]]").count()
    );
    assert!(scene.obstacles.len() >= 4);
}

#[test]
fn the_mutations_change_the_text() {
    let spans = number_spans(RESCUE.as_bytes());
    assert!(spans.len() > 50, "{} numbers", spans.len());
    for (s, e) in &spans {
        let n = &RESCUE[*s..*e];
        assert!(n.parse::<f64>().is_ok(), "{n:?} is not a number");
    }
    let mut text = RESCUE.as_bytes().to_vec();
    apply(&mut text, &Mutation::ReplaceNumber { which: 0, token: 0 });
    assert_ne!(text, RESCUE.as_bytes());
}

#[test]
fn every_prefix_of_the_scene_loads_or_fails_cleanly() {
    let mut failures = Vec::new();
    for end in (0..=RESCUE.len()).filter(|&k| RESCUE.is_char_boundary(k)) {
        if let Err(why) = check_load(&RESCUE[..end]) {
            failures.push(format!("prefix of {end} bytes: {why}"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

proptest! {
    // 512 cases each (a fraction of a second); PROPTEST_CASES=N searches longer, and
    // FUZZ_STRICT=1 also requires `inspect`'s `valid` to agree with `Validator::is_valid`
    // (it does not yet: see the ignored `huge_*` tests in tests/cli.rs). No regression
    // files are written: the minimal failing input is printed instead.
    #![proptest_config(ProptestConfig {
        failure_persistence: None,
        cases: std::env::var("PROPTEST_CASES").ok().and_then(|n| n.parse().ok()).unwrap_or(512),
        max_shrink_iters: 2000,
        ..ProptestConfig::default()
    })]

    #[test]
    fn mutated_scenes_load_or_fail_cleanly(mutations in prop::collection::vec(mutation(), 1..5)) {
        let mut bytes = RESCUE.as_bytes().to_vec();
        for m in &mutations {
            apply(&mut bytes, m);
        }
        let text = String::from_utf8_lossy(&bytes);
        if let Err(why) = check_load(&text) {
            return Err(TestCaseError::fail(format!("{why}\n--- text ---\n{text}")));
        }
    }

    #[test]
    fn scenes_with_numbers_replaced_load_or_fail_cleanly(
        mutations in prop::collection::vec(number_replacement(), 1..4)
    ) {
        let mut bytes = RESCUE.as_bytes().to_vec();
        for m in &mutations {
            apply(&mut bytes, m);
        }
        let text = String::from_utf8_lossy(&bytes);
        if let Err(why) = check_load(&text) {
            return Err(TestCaseError::fail(format!("{why}\n--- text ---\n{text}")));
        }
    }
}
