//! The layers hold: within each crate, no two top-level modules import each other, directly
//! or round a loop, whether through `crate::` or through `super::` climbing out of a module
//! (docs/architecture.md §2: data flows one way), and the planning core's
//! manifest names no GPU, window, GUI, plotting or image crate (`.ci/run` also checks its
//! whole dependency tree with `cargo tree`).

use crate::common::manifest_dir;
use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// The `.rs` files under `path` (a file, or a folder walked whole), each with its module's
/// path below the crate (`src/app/state/mod.rs` → `app::state`: `["app", "state"]`) and
/// its text.
fn sources(path: &Path, module: &[String]) -> Vec<(Vec<String>, String)> {
    if path.is_file() {
        return std::fs::read_to_string(path)
            .into_iter()
            .map(|text| (module.to_vec(), text))
            .collect();
    }
    let mut out = Vec::new();
    for entry in std::fs::read_dir(path).into_iter().flatten().flatten() {
        let name = entry.file_name().to_string_lossy().to_string();
        let mut inner = module.to_vec();
        if entry.path().is_dir() {
            inner.push(name);
        } else if name != "mod.rs" {
            inner.push(name.trim_end_matches(".rs").to_string());
        }
        out.extend(sources(&entry.path(), &inner));
    }
    out
}

/// The top-level modules a line of code in module `module` names: as `crate::NAME`, or
/// through enough `super::` to climb out of its own top-level module (`super::NAME` in
/// `app`, `super::super::NAME` in `app::state`), comments aside.
fn named_modules(code: &str, module: &[String]) -> Vec<String> {
    let ident = |rest: &str| -> String {
        rest.chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect()
    };
    let mut out = Vec::new();
    for (k, _) in code.match_indices("crate::") {
        out.push(ident(&code[k + "crate::".len()..]));
    }
    let mut at = 0;
    while let Some(k) = code[at..].find("super::") {
        let start = at + k;
        // The whole chain `super::super::…` from its first link.
        let preceded = code[..start].ends_with("super::");
        let mut rest = &code[start..];
        let mut ups = 0;
        while let Some(r) = rest.strip_prefix("super::") {
            ups += 1;
            rest = r;
        }
        if !preceded && ups >= module.len() {
            out.push(ident(rest));
        }
        at = start + "super::".len() * ups.max(1);
    }
    out
}

/// Each top-level module of the crate in `src` → the top-level modules it names (see
/// [`named_modules`]).
fn imports(src: &Path) -> BTreeMap<String, BTreeSet<String>> {
    let modules: Vec<String> = std::fs::read_dir(src)
        .expect("the crate's src folder")
        .flatten()
        .map(|e| {
            e.file_name()
                .to_string_lossy()
                .trim_end_matches(".rs")
                .to_string()
        })
        .filter(|m| !["lib", "main"].contains(&m.as_str()))
        .collect();
    let mut graph = BTreeMap::new();
    for m in &modules {
        let mut uses = BTreeSet::new();
        let dir = src.join(m);
        let path = if dir.is_dir() {
            dir
        } else {
            src.join(format!("{m}.rs"))
        };
        for (module, text) in sources(&path, std::slice::from_ref(m)) {
            for line in text.lines() {
                let code = line.split("//").next().unwrap_or("");
                for name in named_modules(code, &module) {
                    if name != *m && modules.contains(&name) {
                        uses.insert(name);
                    }
                }
            }
        }
        graph.insert(m.clone(), uses);
    }
    graph
}

#[test]
fn imports_through_super_that_leave_the_module_are_seen() {
    let app = ["app".to_string()];
    let state = ["app".to_string(), "state".to_string()];
    assert_eq!(named_modules("use super::views::Draw;", &app), ["views"]);
    assert_eq!(
        named_modules("use super::panels::X;", &state),
        Vec::<String>::new()
    );
    assert_eq!(named_modules("use super::super::cli::Y;", &state), ["cli"]);
    assert_eq!(named_modules("use crate::planner::Z;", &state), ["planner"]);
    assert_eq!(
        named_modules("use self::inner::W;", &app),
        Vec::<String>::new()
    );
}

/// A loop of imports in `graph`, if there is one.
fn a_cycle(graph: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(
        m: &str,
        graph: &BTreeMap<String, BTreeSet<String>>,
        path: &mut Vec<String>,
        done: &mut BTreeSet<String>,
    ) -> Option<Vec<String>> {
        if let Some(k) = path.iter().position(|p| p == m) {
            let mut cycle = path[k..].to_vec();
            cycle.push(m.to_string());
            return Some(cycle);
        }
        if done.contains(m) {
            return None;
        }
        path.push(m.to_string());
        for next in graph.get(m).into_iter().flatten() {
            if let Some(c) = visit(next, graph, path, done) {
                return Some(c);
            }
        }
        path.pop();
        done.insert(m.to_string());
        None
    }
    let mut done = BTreeSet::new();
    graph
        .keys()
        .find_map(|m| visit(m, graph, &mut Vec::new(), &mut done))
}

#[test]
fn no_module_imports_round_a_loop() {
    for src in [
        "src",
        "crates/flycrane-core/src",
        "crates/flycrane-render/src",
        "crates/flycrane-bench/src",
        "crates/flycrane-cli/src",
        "crates/flycrane-plot/src",
        "crates/flycrane-py/src",
    ] {
        let graph = imports(&manifest_dir().join(src));
        assert!(graph.len() > 3, "{src}: modules found {graph:?}");
        if let Some(cycle) = a_cycle(&graph) {
            panic!(
                "{src}: the modules {} import each other",
                cycle.join(" -> ")
            );
        }
    }
}

/// The names under `[dependencies]` in the manifest of `krate` (a folder under `crates/`).
fn dependencies(krate: &str) -> Vec<String> {
    let path = manifest_dir().join("crates").join(krate).join("Cargo.toml");
    let manifest = std::fs::read_to_string(&path).expect("a crate's manifest");
    manifest
        .lines()
        .skip_while(|l| l.trim() != "[dependencies]")
        .skip(1)
        .take_while(|l| !l.starts_with('['))
        .filter_map(|l| l.split('=').next().map(str::trim))
        .filter(|n| !n.is_empty() && !n.starts_with('#'))
        .map(str::to_string)
        .collect()
}

#[test]
fn the_python_bindings_name_the_core_and_no_gpu_or_program_crate() {
    let deps = dependencies("flycrane-py");
    assert!(
        deps.iter().any(|d| d == "flycrane-core"),
        "the bindings' dependencies: {deps:?}"
    );
    for banned in [
        "wgpu",
        "winit",
        "egui",
        "flycrane-render",
        "flycrane-plot",
        "flycrane-cli",
        "plotters",
        "image",
    ] {
        assert!(
            !deps.iter().any(|d| d.starts_with(banned)),
            "flycrane-py depends on {banned}: {deps:?}"
        );
    }
    assert!(
        !deps.iter().any(|d| d == "flycrane"),
        "flycrane-py depends on the program: {deps:?}"
    );
}

#[test]
fn the_headless_program_names_no_gpu_window_gui_or_program_crate() {
    let deps = dependencies("flycrane-cli");
    assert!(
        deps.iter().any(|d| d == "flycrane-core"),
        "the headless program's dependencies: {deps:?}"
    );
    for banned in ["wgpu", "winit", "egui", "flycrane-render", "pollster"] {
        assert!(
            !deps.iter().any(|d| d.starts_with(banned)),
            "flycrane-cli depends on {banned}: {deps:?}"
        );
    }
    assert!(
        !deps.iter().any(|d| d == "flycrane"),
        "flycrane-cli depends on the program: {deps:?}"
    );
}

#[test]
fn the_simulation_names_the_core_alone() {
    let deps = dependencies("flycrane-sim");
    let ours: Vec<&String> = deps.iter().filter(|d| d.starts_with("flycrane")).collect();
    assert_eq!(
        ours,
        ["flycrane-core"],
        "the simulation's dependencies: {deps:?}"
    );
}

#[test]
fn the_planning_core_names_no_gpu_window_gui_plotting_or_image_crate() {
    let deps = dependencies("flycrane-core");
    let deps: Vec<&str> = deps.iter().map(String::as_str).collect();
    assert!(
        deps.contains(&"parry3d"),
        "the core's dependencies: {deps:?}"
    );
    for banned in [
        "wgpu",
        "winit",
        "egui",
        "plotters",
        "image",
        "flycrane-render",
    ] {
        assert!(
            !deps.iter().any(|d| d.starts_with(banned)),
            "flycrane-core depends on {banned}: {deps:?}"
        );
    }
}
