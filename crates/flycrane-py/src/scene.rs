//! `flycrane.Scene`: a scene loaded from a file, from TOML text, from the built-in list, or
//! made from a numpy grid of costs; and what is asked of one configuration or a million:
//! `check`, `inspect`, `evaluate`.

use crate::errors::{scene_error, value_error};
use crate::held::{EvaluateOut, Held, hold};
use flycrane_core::kinds::{self, SceneFile};
use flycrane_core::problem::{Margin, Verdict};
use flycrane_core::scene::builtin;
use flycrane_core::scene::costmap_grid::{Grid, GridMap, costmap_from_grid};
use flycrane_core::scene::load::DiskAssets;
use numpy::{AllowTypeChange, PyArray1, PyArrayLike2, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::path::PathBuf;
use std::sync::Arc;

/// A scene: a FlyCrane (9 numbers per configuration: x, y, z in m, phi, theta, sigma, a16,
/// a23, a45 in degrees, the order of `flycrane inspect --config`) or a 2-D cost map (x, y).
#[pyclass(frozen, module = "flycrane")]
pub struct Scene {
    pub(crate) held: Arc<dyn Held>,
    /// The scene file's text (empty for a map from numpy), for the bench's records.
    pub(crate) contents: String,
    /// Where it came from, as the bench's records name it.
    pub(crate) origin: String,
}

/// Python's `json.loads(text)`.
pub fn json_loads<'py>(py: Python<'py>, text: &str) -> PyResult<Bound<'py, PyAny>> {
    py.import("json")?.call_method1("loads", (text,))
}

impl Scene {
    /// The scene of `file`, its text and origin; each warning given to Python's `warnings`.
    fn new(py: Python<'_>, file: SceneFile, contents: String, origin: String) -> PyResult<Self> {
        for w in file.warnings() {
            let warnings = py.import("warnings")?;
            warnings.call_method1("warn", (w.to_string(),))?;
        }
        let held = hold(file).map_err(|e| value_error(e.to_string()))?;
        Ok(Self {
            held,
            contents,
            origin,
        })
    }
}

/// A verdict as `check`'s dict.
fn verdict<'py>(py: Python<'py>, v: &Verdict) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("valid", v.valid)?;
    d.set_item("cost", v.cost)?;
    d.set_item("violations", &v.violations)?;
    d.set_item("factors", &v.factors)?;
    for m in &v.margins {
        d.set_item(format!("tightest_{}", m.what), margin(py, m)?)?;
    }
    Ok(d)
}

/// One margin as a dict.
fn margin<'py>(py: Python<'py>, m: &Margin) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item(m.what, m.index)?;
    d.set_item("quantity", m.quantity)?;
    d.set_item("value", m.value)?;
    d.set_item("limit_key", m.limit_key)?;
    d.set_item("limit", m.limit)?;
    d.set_item("margin", m.margin)?;
    d.set_item("unit", m.unit)?;
    Ok(d)
}

#[pymethods]
impl Scene {
    /// The scene file at `path` (TOML, docs/scenes.md), of any kind; files it names are read
    /// relative to its folder. Raises SceneError where it cannot be loaded.
    #[staticmethod]
    fn from_file(py: Python<'_>, path: PathBuf) -> PyResult<Self> {
        let file = kinds::load_any_file(&path).map_err(|e| scene_error(py, &e))?;
        let contents = std::fs::read_to_string(&path).unwrap_or_default();
        Self::new(py, file, contents, path.display().to_string())
    }

    /// A scene from TOML text; files it names (meshes, height fields) are read relative to
    /// `base_dir` (default: the current folder). Errors name the file `<string>`.
    #[staticmethod]
    #[pyo3(signature = (text, base_dir=None))]
    fn from_toml(py: Python<'_>, text: &str, base_dir: Option<PathBuf>) -> PyResult<Self> {
        let assets = DiskAssets {
            dir: base_dir.unwrap_or_default(),
        };
        let file = kinds::load_any_str(text, "<string>", None, &assets)
            .map_err(|e| scene_error(py, &e))?;
        Self::new(py, file, text.to_string(), "<string>".to_string())
    }

    /// The built-in scene `name` (`rescue`, `slot`, ...: `Scene.builtins()` lists them).
    #[staticmethod]
    fn builtin(py: Python<'_>, name: &str) -> PyResult<Self> {
        let file = kinds::builtin_scene(name).map_err(|e| scene_error(py, &e))?;
        let text = builtin::SCENES
            .iter()
            .find(|(n, _)| *n == name)
            .map_or("", |(_, t)| *t);
        Self::new(py, file, text.to_string(), format!("<built-in {name}>"))
    }

    /// The names of the built-in scenes.
    #[staticmethod]
    fn builtins() -> Vec<&'static str> {
        builtin::SCENES.iter().map(|(n, _)| *n).collect()
    }

    /// A 2-D cost map for teaching: `grid[j, i]` is the cost at x_i, y_j (row 0 at the lowest
    /// y, as `Z = f(X, Y)` of `numpy.meshgrid`), sampled bilinearly over
    /// `extent = (x_min, x_max, y_min, y_max)`; `discs` are `(x, y, radius)` obstacles,
    /// `polygons` lists of `(x, y)` outlines; costs below `floor` count as it.
    #[staticmethod]
    #[pyo3(signature = (grid, extent, start, goal, *, name="costmap", discs=None, polygons=None, floor=None))]
    #[allow(clippy::too_many_arguments)]
    fn costmap(
        py: Python<'_>,
        grid: PyArrayLike2<'_, f64, AllowTypeChange>,
        extent: [f64; 4],
        start: [f64; 2],
        goal: [f64; 2],
        name: &str,
        discs: Option<Vec<[f64; 3]>>,
        polygons: Option<Vec<Vec<[f64; 2]>>>,
        floor: Option<f64>,
    ) -> PyResult<Self> {
        let shape = grid.shape();
        let values: Vec<f64> = grid.as_array().iter().copied().collect();
        let map = GridMap {
            name: name.to_string(),
            source: "<numpy>".to_string(),
            extent,
            start,
            goal,
            discs: discs
                .unwrap_or_default()
                .iter()
                .map(|d| ([d[0], d[1]], d[2]))
                .collect(),
            polygons: polygons.unwrap_or_default(),
            floor,
        };
        let g = Grid {
            values: &values,
            rows: shape[0],
            columns: shape[1],
        };
        let scene = costmap_from_grid(g, &map).map_err(|e| scene_error(py, &e))?;
        Self::new(
            py,
            SceneFile::CostMap(scene),
            String::new(),
            "<numpy>".into(),
        )
    }

    /// The scene's name.
    #[getter]
    fn name(&self) -> &str {
        self.held.name()
    }

    /// Where it came from (a file, `<built-in rescue>`, `<string>`, `<numpy>`).
    #[getter]
    fn source(&self) -> &str {
        self.held.source()
    }

    /// Its kind: `flycrane` or `costmap`.
    #[getter]
    fn kind(&self) -> &'static str {
        self.held.keyword()
    }

    /// The names of a state's numbers, in order (`x`, `y`, `z`, `phi`, ...).
    #[getter]
    fn state_names(&self) -> Vec<&'static str> {
        self.held.state_names()
    }

    /// The start state's numbers.
    #[getter]
    fn start<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let [start, _] = self.held.ends();
        PyArray1::from_vec(py, start)
    }

    /// The goal state's numbers.
    #[getter]
    fn goal<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let [_, goal] = self.held.ends();
        PyArray1::from_vec(py, goal)
    }

    /// The planner parameters the scene plans with (the table's defaults, then its
    /// `[planner]`), by their table names.
    #[getter]
    fn parameters<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let map = self.held.settings().to_json();
        json_loads(py, &serde_json::Value::Object(map).to_string())
    }

    /// What `evaluate` gives besides `valid`, `cost` and `collides`: name, width, unit and
    /// meaning of each.
    #[getter]
    fn quantities(&self) -> Vec<(&'static str, usize, &'static str, &'static str)> {
        self.held
            .quantities()
            .iter()
            .map(|q| (q.name, q.width, q.unit, q.doc))
            .collect()
    }

    /// What `flycrane check` says: the scene, what it holds, and whether its start and goal
    /// are valid (their cost, violations and, for a FlyCrane, the tightest cable's and robot's
    /// margins). `valid` is true where both are.
    fn check<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let r = self.held.check();
        let d = PyDict::new(py);
        d.set_item("scene", self.held.name())?;
        d.set_item("source", self.held.source())?;
        d.set_item("kind", self.held.keyword())?;
        d.set_item("description", r.description)?;
        d.set_item("summary", PyList::new(py, r.summary)?)?;
        d.set_item("cost", self.held.cost_kind())?;
        let [start, goal] = &r.ends;
        d.set_item("start", verdict(py, start)?)?;
        d.set_item("goal", verdict(py, goal)?)?;
        d.set_item("valid", start.valid && goal.valid)?;
        Ok(d)
    }

    /// `flycrane inspect`'s JSON as a dict, at `q` (a sequence of a state's numbers in the
    /// CLI's `--config` order and units, degrees for angles).
    fn inspect<'py>(&self, py: Python<'py>, q: Vec<f64>) -> PyResult<Bound<'py, PyAny>> {
        let text = self
            .held
            .inspect_json(&q)
            .map_err(|e| value_error(format!("q: {e}")))?;
        json_loads(py, &text)
    }

    /// Evaluates an (M, n) array of states (n = len(state_names)) in parallel, the GIL
    /// released: a dict of arrays `valid` (bool), `cost` (NaN where there is none),
    /// `collides` (bool) and each of `quantities` ((M, width) float64: a FlyCrane's
    /// `tensions` (M, 6) and `thrusts` (M, 3)), the same values as `inspect`.
    fn evaluate<'py>(
        &self,
        py: Python<'py>,
        states: PyArrayLike2<'py, f64, AllowTypeChange>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let dim = self.held.state_names().len();
        let shape = states.shape();
        if shape[1] != dim {
            return Err(value_error(format!(
                "states: expected an (M, {dim}) array of {}, got shape ({}, {})",
                self.held.state_names().join(","),
                shape[0],
                shape[1]
            )));
        }
        let m = shape[0];
        // Row by row, whatever the array's memory order.
        let rows: Vec<f64> = match states.as_slice() {
            Ok(s) if states.is_c_contiguous() => s.to_vec(),
            _ => states.as_array().iter().copied().collect(),
        };
        let quantities = self.held.quantities();
        let width: usize = quantities.iter().map(|q| q.width).sum();
        let (mut valid, mut cost, mut collides) = (vec![false; m], vec![0.0; m], vec![false; m]);
        let stride = width.max(1);
        let mut values = vec![0.0; m * stride];
        let held = Arc::clone(&self.held);
        py.detach(|| {
            let out = EvaluateOut {
                valid: &mut valid,
                cost: &mut cost,
                collides: &mut collides,
                values: &mut values,
            };
            held.evaluate(&rows, out)
        })
        .map_err(|bad| value_error(format!("states: row {}: {}", bad.0, bad.1)))?;
        let d = PyDict::new(py);
        d.set_item("valid", PyArray1::from_vec(py, valid))?;
        d.set_item("cost", PyArray1::from_vec(py, cost))?;
        d.set_item("collides", PyArray1::from_vec(py, collides))?;
        let mut offset = 0;
        for q in quantities {
            let column: Vec<f64> = values
                .chunks(stride)
                .flat_map(|row| row[offset..offset + q.width].iter().copied())
                .collect();
            d.set_item(
                q.name,
                PyArray1::from_vec(py, column).reshape([m, q.width])?,
            )?;
            offset += q.width;
        }
        Ok(d)
    }

    fn __repr__(&self) -> String {
        format!(
            "Scene({:?}, kind={:?}, source={:?})",
            self.held.name(),
            self.held.keyword(),
            self.held.source()
        )
    }
}
