//! Every file the docs name exists: in `README.md` and `docs/` (recursively), each relative
//! link, and each code span that names a path of the repository (its first folder one of
//! the repository's, or a Rust file), must be a tracked file or folder, relative to the
//! repository or to the document; a Rust file named alone (`observer.rs`, `planner/tree.rs`)
//! must end the path of one. Placeholders (`NAME`, `DIR`, `<…>`) and build outputs (what
//! `.gitignore` ignores: `web/dist/`) are not paths.

use crate::common::manifest_dir;
use std::collections::BTreeSet;
use std::path::Path;
use std::process::Command;

/// `git ls-files` and every folder above a tracked file.
fn tracked(root: &Path) -> Option<(BTreeSet<String>, BTreeSet<String>)> {
    let out = Command::new("git")
        .arg("ls-files")
        .current_dir(root)
        .output()
        .ok()?;
    if !out.status.success() {
        return None;
    }
    let files: BTreeSet<String> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(str::to_string)
        .collect();
    let mut folders = BTreeSet::new();
    for f in &files {
        let mut at = f.as_str();
        while let Some((up, _)) = at.rsplit_once('/') {
            folders.insert(up.to_string());
            at = up;
        }
    }
    Some((files, folders))
}

/// The code spans of a Markdown text (`false`) and its relative link targets (`true`).
fn named(text: &str) -> Vec<(String, bool)> {
    let mut out: Vec<(String, bool)> = text
        .split('`')
        .skip(1)
        .step_by(2)
        .map(str::trim)
        .filter(|s| !s.is_empty() && !s.contains(char::is_whitespace))
        .map(|s| (s.to_string(), false))
        .collect();
    for part in text.split("](").skip(1) {
        let target = part.split([')', ' ']).next().unwrap_or("");
        let elsewhere = target.contains("://") || target.starts_with("mailto:");
        if !target.is_empty() && !target.starts_with('#') && !elsewhere {
            out.push((target.to_string(), true));
        }
    }
    out
}

/// Whether `token` names a path of the repository (rather than a flag, a type or a
/// placeholder).
fn is_repository_path(token: &str, tops: &BTreeSet<String>) -> bool {
    let placeholder = token.contains("NAME")
        || token.contains("DIR")
        || token.contains("OUT")
        || token
            .chars()
            .any(|c| "<>*{}$~|,()=\"'".contains(c) || c.is_whitespace());
    if placeholder || token.starts_with(['/', '-']) || token.starts_with("target/") {
        return false;
    }
    let first = token.split('/').next().unwrap_or("");
    token.ends_with(".rs") || (token.contains('/') && (tops.contains(first) || first == ".."))
}

fn ignored(root: &Path, path: &str) -> bool {
    Command::new("git")
        .args(["check-ignore", "-q", path])
        .current_dir(root)
        .status()
        .is_ok_and(|s| s.success())
}

#[test]
fn every_file_the_docs_name_exists() {
    let root = manifest_dir();
    let Some((files, folders)) = tracked(root) else {
        eprintln!("skipped: not a git checkout");
        return;
    };
    let tops: BTreeSet<String> = folders
        .iter()
        .filter(|f| !f.contains('/'))
        .cloned()
        .collect();
    let docs: Vec<&String> = files
        .iter()
        .filter(|f| f.as_str() == "README.md" || (f.starts_with("docs/") && f.ends_with(".md")))
        .collect();
    assert!(docs.len() > 5, "the docs are found: {docs:?}");
    let exists = |path: &str| files.contains(path) || folders.contains(path);
    let mut missing = Vec::new();
    for doc in docs {
        let text = std::fs::read_to_string(root.join(doc)).expect("a tracked doc reads");
        let base = Path::new(doc).parent().unwrap_or(Path::new(""));
        for (token, link) in named(&text) {
            if !link && !is_repository_path(&token, &tops) {
                continue;
            }
            let named_path = token.split(['#', ':']).next().unwrap_or("");
            let path = named_path.trim_end_matches('/');
            let from_doc = normalise(&base.join(path));
            let found = exists(path)
                || exists(&from_doc)
                || (path.ends_with(".rs")
                    && files.iter().any(|f| f.ends_with(&format!("/{path}"))))
                || ignored(root, named_path);
            if !found {
                missing.push(format!("{doc}: `{token}`"));
            }
        }
    }
    assert!(
        missing.is_empty(),
        "files the docs name that do not exist:\n{}",
        missing.join("\n")
    );
}

/// `a/b/../c` → `a/c`, as a `/`-separated string.
fn normalise(path: &Path) -> String {
    let mut parts: Vec<&str> = Vec::new();
    for c in path.iter().filter_map(|c| c.to_str()) {
        match c {
            ".." => {
                parts.pop();
            }
            "." => {}
            c => parts.push(c),
        }
    }
    parts.join("/")
}
