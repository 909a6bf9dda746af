//! A mistyped subcommand. `view` is the default subcommand, so `flycrane plna` would be read
//! as `view` on a scene file called `plna`; an argument that is no existing file and no
//! subcommand, and looks like a word rather than a path, is answered "unknown subcommand",
//! with the nearest subcommand's name where one is close.

use std::ffi::OsString;
use std::path::Path;

/// The message for a first argument that is neither a subcommand nor a scene file, if it is
/// one; `subcommands` are the names the command line knows.
pub fn unknown_subcommand(args: &[OsString], subcommands: &[&str]) -> Option<String> {
    let first = args.get(1)?.to_str()?;
    let looks_like_a_path = first.contains(['/', '\\', '.']);
    if first.is_empty()
        || first.starts_with('-')
        || looks_like_a_path
        || subcommands.contains(&first)
        || Path::new(first).exists()
    {
        return None;
    }
    if first == "render" {
        return Some(
            "unknown subcommand render; did you mean `flycrane view SCENE --render OUT.png`?"
                .to_string(),
        );
    }
    let nearest = subcommands
        .iter()
        .map(|s| (strsim::damerau_levenshtein(first, s), *s))
        .min();
    Some(match nearest {
        Some((d, name)) if d <= 2 => format!("unknown subcommand {first}; did you mean {name}?"),
        _ => format!(
            "unknown subcommand {first} (the subcommands are {}; a scene file must exist)",
            subcommands.join(", ")
        ),
    })
}

/// Sets `XDG_RUNTIME_DIR` to a private temporary folder where it is unset, before a GPU
/// starts: Mesa's software Vulkan prints "error: XDG_RUNTIME_DIR is invalid or not set" on
/// every start without one, on runs that succeed. The folder goes when the guard drops.
pub fn ensure_runtime_dir() -> Option<tempfile::TempDir> {
    if std::env::var_os("XDG_RUNTIME_DIR").is_some_and(|v| !v.is_empty()) {
        return None;
    }
    let dir = tempfile::Builder::new()
        .prefix("flycrane-runtime-")
        .tempdir()
        .ok()?;
    // SAFETY: called first in `main`, before any other thread exists.
    unsafe { std::env::set_var("XDG_RUNTIME_DIR", dir.path()) };
    Some(dir)
}

#[cfg(test)]
mod tests {
    use super::*;

    const NAMES: &[&str] = &["view", "inspect", "plan", "bench", "check"];

    fn ask(first: &str) -> Option<String> {
        unknown_subcommand(&["flycrane".into(), first.into()], NAMES)
    }

    #[test]
    fn a_near_miss_gets_the_subcommand_it_was_meant_to_be() {
        assert_eq!(
            ask("plna").as_deref(),
            Some("unknown subcommand plna; did you mean plan?")
        );
        assert!(ask("chek").is_some_and(|m| m.ends_with("did you mean check?")));
        assert!(ask("render").is_some_and(|m| m.contains("view SCENE --render")));
        assert!(ask("zzzzzzzz").is_some_and(|m| m.contains("the subcommands are")));
    }

    #[test]
    fn subcommands_flags_and_paths_pass() {
        for ok in ["plan", "--help", "scenes/open.toml", "x.toml", "-q"] {
            assert_eq!(ask(ok), None, "{ok}");
        }
    }
}
