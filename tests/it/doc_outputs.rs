//! The outputs the README and docs/usage.md show are what the program prints today: each
//! `console` block's `$ flycrane ...` commands are run (in a folder where `scenes/` and
//! `assets/` are the repository's) and their lines compared with the shown ones, except
//! lines that carry a time (a number followed by `s`), which vary by machine. A command
//! shown without output is an illustration and is not run.

use crate::common::{flycrane, manifest_dir};

/// One shown command: where it is, its arguments and the lines shown after it.
struct Shown {
    place: String,
    args: Vec<String>,
    lines: Vec<String>,
}

/// The `$ flycrane` commands of `file`'s console blocks.
fn shown(file: &str) -> Vec<Shown> {
    let text = std::fs::read_to_string(manifest_dir().join(file)).expect("the doc");
    let mut out: Vec<Shown> = Vec::new();
    let mut inside = false;
    for (n, line) in text.lines().enumerate() {
        if line.starts_with("```") {
            inside = line.trim() == "```console";
            continue;
        }
        if !inside {
            continue;
        }
        if let Some(command) = line.strip_prefix("$ flycrane ") {
            out.push(Shown {
                place: format!("{file}:{}", n + 1),
                args: command.split_whitespace().map(str::to_string).collect(),
                lines: Vec::new(),
            });
        } else if let Some(last) = out.last_mut() {
            last.lines.push(line.to_string());
        }
    }
    out
}

/// Whether `line` carries a time: a number followed by the word `s`.
fn carries_time(line: &str) -> bool {
    let words: Vec<&str> = line.split_whitespace().collect();
    words.windows(2).any(|w| {
        let number = w[0].trim_start_matches(|c: char| !c.is_ascii_digit());
        let unit = w[1].trim_end_matches([',', ')', ';', ':']);
        unit == "s" && !number.is_empty() && number.parse::<f64>().is_ok()
    })
}

#[test]
fn the_outputs_the_docs_show_are_what_the_program_prints() {
    let dir = tempfile::tempdir().expect("a folder");
    for name in ["scenes", "assets"] {
        std::os::unix::fs::symlink(manifest_dir().join(name), dir.path().join(name))
            .expect("a link");
    }
    let mut checked = 0;
    for file in ["README.md", "docs/usage.md"] {
        for s in shown(file).into_iter().filter(|s| !s.lines.is_empty()) {
            let out = flycrane()
                .args(&s.args)
                .current_dir(dir.path())
                .output()
                .expect("flycrane runs");
            let printed: Vec<String> = String::from_utf8_lossy(&out.stdout)
                .lines()
                .chain(String::from_utf8_lossy(&out.stderr).lines())
                .map(str::to_string)
                .collect();
            assert_eq!(
                printed.len(),
                s.lines.len(),
                "{}: `flycrane {}` printed\n{}\nwhere the doc shows\n{}",
                s.place,
                s.args.join(" "),
                printed.join("\n"),
                s.lines.join("\n")
            );
            for (mine, theirs) in printed.iter().zip(&s.lines) {
                if carries_time(theirs) {
                    continue;
                }
                assert_eq!(mine, theirs, "{}: `flycrane {}`", s.place, s.args.join(" "));
                checked += 1;
            }
        }
    }
    assert!(checked >= 20, "only {checked} lines compared");
}

#[test]
fn a_time_is_told_from_other_numbers() {
    assert!(carries_time("  t 3.684 s   N 26669   X 189805"));
    assert!(carries_time(
        "  path (length smoothing, 0.030 s, MW 5.9603e9 before)"
    ));
    assert!(carries_time(
        "wrote suite/suite.json (6 problems, size 0.5, seed 1) in 0.0 s"
    ));
    assert!(!carries_time(
        "  avgC 2.3147e8   maxC 1.7328e9   MW 1.6572e9   IC 2.0824e9"
    ));
    assert!(!carries_time("  Carry a crate through a 2.2 m slot"));
}
