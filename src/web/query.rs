//! A prepared demo named in the page's address, so that a teacher can link one:
//! `?scene=ridges&planner=trrt&seed=3&T_rate=0.5`. Keys: `scene` (a built-in scene),
//! `planner` (`rrt`, `trrt`, `rrtstar`, `trrtstar`, `atrrt`), `seed`, `compare` (`1`: the
//! planner beside `versus`, RRT unless named), `versus`, `run` (`0`: start paused), `trace`
//! (`1`: step-by-step captions), `planner_first` (`0`: the planner expands only 8 ms a
//! frame, so that the tree grows at a pace a class can follow, and the page draws as often
//! as it can), `webgpu` (`0`: draw through WebGL2 even where the browser has WebGPU), and
//! any planner parameter by its table name or symbol
//! (`temperature_rate` or `T_rate`, `max_expansions` or `X_max`). Every error names its key.

use crate::planner::Algorithm;
use crate::planner::parameters::{Parameter, all};
use crate::planners::{self, PlannerId};
use crate::scene::builtin::SCENES;

/// What the address asks for.
#[derive(Clone, Debug, PartialEq)]
pub struct Demo {
    /// A built-in scene's name ([`SCENES`]).
    pub scene: String,
    /// The planner.
    pub planner: PlannerId,
    /// The planner's seed.
    pub seed: u64,
    /// The planner beside it in compare mode, if any.
    pub versus: Option<PlannerId>,
    /// Start expanding at once.
    pub run: bool,
    /// Step tracing (the captions) on.
    pub trace: bool,
    /// The side panel's "planner first".
    pub planner_first: bool,
    /// Draw through the browser's WebGPU where it has an adapter (else WebGL2).
    pub webgpu: bool,
    /// Parameters by table name, in the address's order.
    pub parameters: Vec<(&'static str, f64)>,
}

impl Default for Demo {
    /// T-RRT on `ridges`, seed 1, running.
    fn default() -> Self {
        Self {
            scene: "ridges".into(),
            planner: PlannerId::default(),
            seed: 1,
            versus: None,
            run: true,
            trace: false,
            planner_first: true,
            webgpu: true,
            parameters: Vec::new(),
        }
    }
}

/// A key of the address that cannot be used.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("the address's `{key}={value}`: {why}")]
pub struct QueryError {
    /// The key.
    pub key: String,
    /// Its value, as written.
    pub value: String,
    /// Why not.
    pub why: String,
}

/// Why one value of the address is refused (a [`QueryError`]'s `why`).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
enum ValueError {
    /// No built-in scene of that name; the message lists them.
    #[error("{0}")]
    NoScene(String),
    /// No planner of that name.
    #[error("no planner of that name: one of {0}")]
    NoPlanner(String),
    /// Not a switch.
    #[error("expected 1 or 0")]
    NotSwitch,
}

/// The demo `query` names (with or without its leading `?`); the defaults where it is silent.
pub fn parse(query: &str) -> Result<Demo, QueryError> {
    let mut demo = Demo::default();
    let mut compare = false;
    for pair in query.trim_start_matches('?').split('&') {
        if pair.is_empty() {
            continue;
        }
        let (key, value) = pair.split_once('=').unwrap_or((pair, ""));
        let (key, value) = (decode(key), decode(value));
        let error = |why: String| QueryError {
            key: key.clone(),
            value: value.clone(),
            why,
        };
        let refused = |why: ValueError| error(why.to_string());
        match key.as_str() {
            "scene" => demo.scene = scene(&value).map_err(refused)?,
            "planner" => demo.planner = planner(&value).map_err(refused)?,
            "versus" => demo.versus = Some(planner(&value).map_err(refused)?),
            "seed" => {
                demo.seed = value
                    .parse()
                    .map_err(|_| error("expected a whole number from 0".into()))?
            }
            "compare" => compare = switch(&value).map_err(refused)?,
            "run" => demo.run = switch(&value).map_err(refused)?,
            "trace" => demo.trace = switch(&value).map_err(refused)?,
            "planner_first" => demo.planner_first = switch(&value).map_err(refused)?,
            "webgpu" => demo.webgpu = switch(&value).map_err(refused)?,
            _ => {
                let p = parameter(&key).ok_or_else(|| error(unknown_key(&key)))?;
                let v = p.parse(&value).map_err(|e| error(e.to_string()))?;
                demo.parameters.push((p.name, v));
            }
        }
    }
    if compare && demo.versus.is_none() {
        demo.versus = Some(Algorithm::Rrt.into());
    }
    Ok(demo)
}

/// `%XX` and `+` decoded (bad escapes kept as written).
fn decode(text: &str) -> String {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let hex = |k: usize| {
            bytes
                .get(k)
                .and_then(|b| (*b as char).to_digit(16))
                .map(|d| d as u8)
        };
        match (bytes[i], hex(i + 1), hex(i + 2)) {
            (b'%', Some(h), Some(l)) => {
                out.push(h * 16 + l);
                i += 3;
            }
            (b'+', _, _) => {
                out.push(b' ');
                i += 1;
            }
            (b, _, _) => {
                out.push(b);
                i += 1;
            }
        }
    }
    String::from_utf8_lossy(&out).into_owned()
}

fn scene(name: &str) -> Result<String, ValueError> {
    let name = name.trim_end_matches(".toml");
    if SCENES.iter().any(|(n, _)| *n == name) {
        return Ok(name.to_string());
    }
    Err(ValueError::NoScene(crate::scene::builtin::no_such_scene()))
}

fn planner(name: &str) -> Result<PlannerId, ValueError> {
    planners::find(name).ok_or_else(|| {
        let known: Vec<&str> = planners::all().iter().map(|a| a.name()).collect();
        ValueError::NoPlanner(known.join(", "))
    })
}

fn switch(value: &str) -> Result<bool, ValueError> {
    match value {
        "" | "1" | "true" | "yes" | "on" => Ok(true),
        "0" | "false" | "no" | "off" => Ok(false),
        _ => Err(ValueError::NotSwitch),
    }
}

/// The parameter whose table name or symbol is `key`.
fn parameter(key: &str) -> Option<&'static Parameter> {
    all().into_iter().find(|p| p.name == key || p.symbol == key)
}

/// An unknown key's message, with the nearest known one.
fn unknown_key(key: &str) -> String {
    let keys = [
        "scene",
        "planner",
        "seed",
        "compare",
        "versus",
        "run",
        "trace",
        "planner_first",
        "webgpu",
    ];
    let nearest = keys
        .iter()
        .copied()
        .chain(all().into_iter().flat_map(|p| [p.name, p.symbol]))
        .map(|k| (strsim::jaro_winkler(k, key), k))
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .filter(|(score, _)| *score > 0.8);
    match nearest {
        Some((_, k)) => format!("unknown key (did you mean `{k}`?)"),
        None => format!(
            "unknown key: expected {} or a planner parameter",
            keys.join(", ")
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_issue_s_example_is_read_whole() {
        let demo = parse("?scene=ridges&planner=trrt&seed=3&T_rate=0.5").unwrap();
        assert_eq!(demo.scene, "ridges");
        assert_eq!(demo.planner, Algorithm::Trrt);
        assert_eq!(demo.seed, 3);
        assert_eq!(demo.parameters, vec![("temperature_rate", 0.5)]);
        assert!(demo.run && demo.versus.is_none());
    }

    #[test]
    fn an_empty_address_is_the_default_demo() {
        assert_eq!(parse("").unwrap(), Demo::default());
        assert_eq!(parse("?").unwrap(), Demo::default());
    }

    #[test]
    fn compare_puts_rrt_beside_unless_versus_names_another() {
        assert_eq!(
            parse("compare=1").unwrap().versus,
            Some(Algorithm::Rrt.into())
        );
        let d = parse("compare=1&versus=rrtstar&run=0&planner_first=0&webgpu=0").unwrap();
        assert_eq!(d.versus, Some(Algorithm::RrtStar.into()));
        assert!(!d.run && !d.planner_first && !d.webgpu);
    }

    #[test]
    fn parameters_go_by_name_or_symbol_and_are_checked() {
        let d = parse("temperature_rate=2&X_max=3000&max_time_s=inf").unwrap();
        assert_eq!(
            d.parameters,
            vec![
                ("temperature_rate", 2.0),
                ("max_expansions", 3000.0),
                ("max_time_s", f64::INFINITY)
            ]
        );
        let e = parse("T_rate=-1").unwrap_err();
        assert_eq!((e.key.as_str(), e.value.as_str()), ("T_rate", "-1"));
    }

    #[test]
    fn every_error_names_its_key_and_value() {
        for (query, key) in [
            ("scene=nowhere", "scene"),
            ("planner=prm", "planner"),
            ("seed=-3", "seed"),
            ("compare=maybe", "compare"),
            ("T_rat=0.5", "T_rat"),
        ] {
            let e = parse(query).unwrap_err();
            assert_eq!(e.key, key, "{query}");
            assert!(e.to_string().contains(&format!("`{query}`")), "{e}");
        }
        assert!(parse("T_rat=1").unwrap_err().why.contains("`T_rate`"));
    }

    #[test]
    fn escapes_are_decoded() {
        assert_eq!(decode("a%20b+c%zz"), "a b c%zz");
        assert_eq!(
            parse("scene=narrow%5Fvalley").unwrap().scene,
            "narrow_valley"
        );
    }
}
