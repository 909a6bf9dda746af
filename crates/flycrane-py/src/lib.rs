//! The Python module `flycrane._flycrane`, wrapped by the package `flycrane`
//! (`python/flycrane/`): the planning core from Python (docs/python.md). It depends on the
//! core and the benchmark runner only, never on the GPU stack.
//!
//! | module | owns |
//! |---|---|
//! | [`held`] | a problem of any kind behind one trait: numbers in and out, plans, runs |
//! | [`scene`] | `Scene`: loading, `check`, `inspect`, `evaluate` |
//! | [`plan`] | `plan` and `Plan` |
//! | [`bench`] | `_bench`, which the package's `bench` wraps |
//! | [`interrupt`] | Ctrl-C while the GIL is released |
//! | [`errors`] | `SceneError` and the `ValueError`s naming an argument |

use pyo3::prelude::*;

pub mod bench;
pub mod errors;
pub mod held;
pub mod interrupt;
pub mod plan;
pub mod scene;

/// The planners by name: (name, label, anytime, what it does).
#[pyfunction]
fn planners() -> Vec<(&'static str, &'static str, bool, &'static str)> {
    flycrane_core::planners::all()
        .into_iter()
        .map(|p| (p.name(), p.label(), p.is_anytime(), p.doc()))
        .collect()
}

/// The planner parameter table: (name, symbol, default, unit, help) per row.
#[pyfunction]
fn parameters() -> Vec<(&'static str, &'static str, f64, &'static str, &'static str)> {
    flycrane_core::planner::parameters::all()
        .iter()
        .map(|p| (p.name, p.symbol, p.default, p.unit, p.help))
        .collect()
}

/// The native part of the `flycrane` package.
#[pymodule]
fn _flycrane(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<scene::Scene>()?;
    m.add_class::<plan::Plan>()?;
    m.add_function(wrap_pyfunction!(plan::plan, m)?)?;
    m.add_function(wrap_pyfunction!(bench::bench, m)?)?;
    m.add_function(wrap_pyfunction!(planners, m)?)?;
    m.add_function(wrap_pyfunction!(parameters, m)?)?;
    m.add("SceneError", m.py().get_type::<errors::SceneError>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
