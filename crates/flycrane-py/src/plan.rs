//! `flycrane.plan` and the `Plan` it returns: one planning job as `flycrane plan` runs it
//! (the scene's settings, then the keyword parameters by their table names), the GIL
//! released, stopped by Ctrl-C; the path, its metrics, the planner's progress and trees, and
//! the path JSON the CLI would write.

use crate::errors::{unknown, value_error};
use crate::held::{Held, PlanData};
use crate::interrupt::Watch;
use crate::scene::{Scene, json_loads};
use flycrane_core::planner::Smoothing;
use flycrane_core::planner::parameters::{Settings, all};
use flycrane_core::planners::{self, PlannerId};
use flycrane_core::planning::{self, Job};
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::path::PathBuf;

/// The planner called `name` (its name or its label, in any case).
pub fn planner(name: &str) -> PyResult<PlannerId> {
    let all = planners::all();
    all.iter()
        .copied()
        .find(|p| p.name().eq_ignore_ascii_case(name) || p.label().eq_ignore_ascii_case(name))
        .ok_or_else(|| {
            let names: Vec<&str> = all.iter().map(|p| p.name()).collect();
            unknown("planner", name, &names)
        })
}

/// The smoothing `smooth` names (`auto`, `length`, `cost`, `none`) for `planner`.
pub fn smoothing(smooth: &str, planner: PlannerId) -> PyResult<Smoothing> {
    Ok(match smooth {
        "auto" => Smoothing::default_for(planner.is_anytime()),
        "length" => Smoothing::Length,
        "cost" => Smoothing::Cost,
        "none" => Smoothing::None,
        other => {
            return Err(unknown(
                "smoothing",
                other,
                &["auto", "length", "cost", "none"],
            ));
        }
    })
}

/// `settings` with `max_time` (s, `max_time_s`) and each keyword parameter applied, by its
/// table name; an unknown name or a value out of range is a `ValueError` naming it.
pub fn apply(
    mut settings: Settings,
    max_time: Option<f64>,
    params: Option<&Bound<'_, PyDict>>,
) -> PyResult<Settings> {
    if let Some(t) = max_time {
        settings
            .set("max_time_s", t)
            .map_err(|e| value_error(format!("max_time: {e}")))?;
    }
    for (key, value) in params.into_iter().flat_map(|d| d.iter()) {
        let name: String = key.extract()?;
        let Some(row) = all().into_iter().find(|p| p.name == name) else {
            let names: Vec<&str> = all().into_iter().map(|p| p.name).collect();
            return Err(unknown("planner parameter", &name, &names));
        };
        let v: f64 = value
            .extract()
            .map_err(|_| value_error(format!("{name}: expected a number, got {value}")))?;
        let v = row
            .check(v)
            .map_err(|e| value_error(format!("{name}: {e}")))?;
        row.put(&mut settings, v);
    }
    Ok(settings)
}

/// The result of `flycrane.plan`.
#[pyclass(frozen, module = "flycrane")]
pub struct Plan {
    data: PlanData,
    dim: usize,
    names: Vec<&'static str>,
}

impl Plan {
    /// The path JSON's item `key`, as Python objects.
    fn report_item<'py>(&self, py: Python<'py>, key: &str) -> PyResult<Bound<'py, PyAny>> {
        json_loads(py, &self.data.json)?.get_item(key)
    }
}

/// `v` (rows of `dim` numbers, flattened) as an (n, dim) array.
fn rows<'py>(py: Python<'py>, v: &[f64], dim: usize) -> PyResult<Bound<'py, PyArray2<f64>>> {
    PyArray1::from_slice(py, v).reshape([v.len() / dim.max(1), dim])
}

#[pymethods]
impl Plan {
    /// A path was found.
    #[getter]
    fn solved(&self) -> bool {
        self.data.solved
    }

    /// The returned path (smoothed as `smooth` said), an (N, n) array in the CLI's units
    /// (empty where no path was found).
    #[getter]
    fn waypoints<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        rows(py, &self.data.waypoints, self.dim)
    }

    /// The planner's own path, before smoothing.
    #[getter]
    fn raw_waypoints<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        rows(py, &self.data.raw_waypoints, self.dim)
    }

    /// The path JSON's `stats`: time_s, nodes, expansions, avg_cost, max_cost,
    /// mechanical_work, integral_cost, length, smoothing, ...
    #[getter]
    fn metrics<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.report_item(py, "stats")
    }

    /// The first path found (when, its cost and metrics), or None.
    #[getter]
    fn first_solution<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.report_item(py, "first_solution")
    }

    /// The parameters it ran with, by table name.
    #[getter]
    fn parameters<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.report_item(py, "parameters")
    }

    /// Why it stopped (`solved`, `time limit`, ...).
    #[getter]
    fn outcome<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        self.report_item(py, "outcome")
    }

    /// Each fall of the best path's cost: a (k, 4) array of time (s), expansions, nodes and
    /// cost (an anytime planner's descent; one row for a planner that stops at its path).
    #[getter]
    fn progress<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let flat: Vec<f64> = self.data.progress.iter().flatten().copied().collect();
        rows(py, &flat, 4)
    }

    /// The names of a waypoint's numbers.
    #[getter]
    fn state_names(&self) -> Vec<&'static str> {
        self.names.clone()
    }

    /// The planner's trees (one, or a start tree and a goal tree): a list of dicts with
    /// `states` (n, dim), `parents` (n,) int64, -1 at the root, and `costs` (n,).
    fn trees<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let list = PyList::empty(py);
        for t in &self.data.trees {
            let d = PyDict::new(py);
            d.set_item("states", rows(py, &t.states, self.dim)?)?;
            d.set_item("parents", PyArray1::from_slice(py, &t.parents))?;
            d.set_item("costs", PyArray1::from_slice(py, &t.costs))?;
            list.append(d)?;
        }
        Ok(list)
    }

    /// The path JSON, as `flycrane plan --out` writes it for the same arguments.
    fn to_json(&self) -> &str {
        &self.data.json
    }

    /// Writes the path JSON to `path` (read back by `flycrane view --path`).
    fn save(&self, path: PathBuf) -> PyResult<()> {
        let out = flycrane_core::output::Output::check(&path, "path")
            .map_err(|e| value_error(e.to_string()))?;
        out.write(self.data.json.as_bytes())
            .map_err(|e| pyo3::exceptions::PyOSError::new_err(e.to_string()))
    }

    fn __repr__(&self) -> String {
        format!(
            "Plan(solved={}, waypoints={}, trees={})",
            if self.data.solved { "True" } else { "False" },
            self.data.waypoints.len() / self.dim.max(1),
            self.data.trees.len()
        )
    }
}

/// A `UserWarning` for each keyword parameter `planner` does not read (it changes nothing),
/// as the command line's one-line note.
fn warn_unread(
    py: Python<'_>,
    planner: PlannerId,
    params: Option<&Bound<'_, PyDict>>,
) -> PyResult<()> {
    let warnings = py.import("warnings")?;
    for key in params.into_iter().flat_map(|d| d.keys()) {
        let name: String = key.extract()?;
        if let Some(row) = all().into_iter().find(|p| p.name == name)
            && !planner.reads(row)
        {
            warnings.call_method1(
                "warn",
                (format!(
                    "{name}: {} does not read it, so it changes nothing (flycrane.parameters() lists the rows)",
                    planner.name()
                ),),
            )?;
        }
    }
    Ok(())
}

/// Plans on `scene` with `planner` (a name or label: `trrt`, `AT-RRT`, ...), seeded, for at
/// most `max_time` seconds (None: the scene's `max_time_s`, 60 s by default), smoothing the
/// path as `smooth` says (`auto`: by length for a planner that stops at its first path, none
/// for an anytime one), with any planner parameter by its table name
/// (`temperature_rate=0.5`, `max_expansions=5000`); `threads=N` races N seeded planners to
/// the first path as `plan --threads N` does (the path JSON's `race` names the winner's
/// seed). Releases the GIL; Ctrl-C raises KeyboardInterrupt within 0.2 s.
#[pyfunction]
#[pyo3(signature = (scene, planner="trrt", seed=1, max_time=None, smooth="auto", threads=1, **params))]
#[allow(clippy::too_many_arguments)]
pub fn plan(
    py: Python<'_>,
    scene: &Scene,
    planner: &str,
    seed: u64,
    max_time: Option<f64>,
    smooth: &str,
    threads: usize,
    params: Option<&Bound<'_, PyDict>>,
) -> PyResult<Plan> {
    let id = self::planner(planner)?;
    if !(1..=planning::race::MAX_THREADS).contains(&threads) {
        return Err(value_error(format!(
            "threads: expected 1 to {}, got {threads}",
            planning::race::MAX_THREADS
        )));
    }
    let held: &dyn Held = scene.held.as_ref();
    let mut job = Job::new(held.settings(), id, seed);
    job.settings = apply(job.settings, max_time, params)?;
    warn_unread(py, id, params)?;
    job.smoothing = smoothing(smooth, id)?;
    job.threads = threads;
    let mut watch = Watch::default();
    let result = py.detach(|| held.plan(&job, &mut || watch.interrupted()));
    watch.result()?;
    let data = result
        .map_err(|e| value_error(format!("{}: {e} (scene.check() says more)", held.source())))?
        .ok_or_else(|| pyo3::exceptions::PyKeyboardInterrupt::new_err(()))?;
    let names = held.state_names();
    Ok(Plan {
        dim: names.len(),
        names,
        data,
    })
}
