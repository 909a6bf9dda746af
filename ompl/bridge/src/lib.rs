//! A C ABI over flycrane for the OMPL comparison harness (`ompl/harness.cpp`): load a scene,
//! read its bounds, start, goal and planner settings, judge and cost configurations exactly as
//! the planner's `FlyCraneSpace::cost` does, and score a path with flycrane's own metric code
//! (`flycrane::planner::metrics::path_metrics`), so that OMPL's paths and ours are measured by
//! the same code.
//!
//! Conventions of the ABI:
//! - A configuration is nine doubles `x, y, z, φ, θ, σ, α16, α23, α45`: metres and **radians**
//!   (docs/design.md §Configuration; `R = Rz(φ) · Ry(θ) · Rz(σ − φ)`).
//! - Errors: a null handle or a negative return, with [`fc_last_error`] saying why (per thread).
//! - Nothing panics across the boundary: every entry point runs inside `catch_unwind`, and a
//!   panic becomes an error return.
//! - Pointers must be valid for the lengths stated; null pointers are checked and refused.

use flycrane::model::{Configuration, Mat3, TiltTorsion, Vec3};
use flycrane::planner::Space;
use flycrane::planner::metrics::{path_metrics, sample_path};
use flycrane::planner::parameters::Settings;
use flycrane::scene::Scene;
use flycrane::spaces::FlyCraneSpace;
use std::cell::RefCell;
use std::ffi::{CStr, CString, c_char, c_int};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::Path;

/// A loaded scene and its planning space (opaque to C).
pub struct FcScene {
    scene: Scene,
    space: FlyCraneSpace,
    settings: Settings,
}

thread_local! {
    static LAST_ERROR: RefCell<CString> = RefCell::new(CString::default());
}

fn set_error(message: &str) {
    let text = CString::new(message.replace('\0', " ")).unwrap_or_default();
    LAST_ERROR.with(|e| *e.borrow_mut() = text);
}

/// Runs `f`, turning a panic into `fallback` and an error message.
fn guard<T>(fallback: T, f: impl FnOnce() -> Result<T, String>) -> T {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(Ok(v)) => v,
        Ok(Err(message)) => {
            set_error(&message);
            fallback
        }
        Err(_) => {
            set_error("internal error: flycrane panicked");
            fallback
        }
    }
}

fn scene_ref<'a>(h: *const FcScene) -> Result<&'a FcScene, String> {
    // SAFETY: the caller passes a handle from `fc_scene_load` that it has not freed (or null,
    // refused here).
    unsafe { h.as_ref() }.ok_or_else(|| "null scene handle".to_string())
}

/// The `n` configurations at `states` (nine doubles each); an error when there are none.
fn path_from(states: *const f64, n: usize) -> Result<Vec<Configuration>, String> {
    if states.is_null() || n == 0 {
        return Err("an empty path".into());
    }
    (0..n)
        .map(|k| config_from(states.wrapping_add(9 * k)))
        .collect()
}

fn config_from(q: *const f64) -> Result<Configuration, String> {
    if q.is_null() {
        return Err("null configuration pointer".into());
    }
    // SAFETY: the caller passes nine readable doubles.
    let v = unsafe { std::slice::from_raw_parts(q, 9) };
    Ok(Configuration {
        position: Vec3::new(v[0], v[1], v[2]),
        tilt_torsion: TiltTorsion::new(v[3], v[4], v[5]),
        alpha: [v[6], v[7], v[8]],
    })
}

fn config_to(q: &Configuration, out: *mut f64) -> Result<(), String> {
    write(
        out,
        &[
            q.position.x,
            q.position.y,
            q.position.z,
            q.tilt_torsion.phi,
            q.tilt_torsion.theta,
            q.tilt_torsion.sigma,
            q.alpha[0],
            q.alpha[1],
            q.alpha[2],
        ],
    )
}

fn write(out: *mut f64, values: &[f64]) -> Result<(), String> {
    if out.is_null() {
        return Err("null output pointer".into());
    }
    // SAFETY: the caller passes room for `values.len()` doubles.
    unsafe { std::slice::from_raw_parts_mut(out, values.len()) }.copy_from_slice(values);
    Ok(())
}

/// The message of the last error on this thread (empty when none); valid until the next call
/// on this thread.
#[unsafe(no_mangle)]
pub extern "C" fn fc_last_error() -> *const c_char {
    LAST_ERROR.with(|e| e.borrow().as_ptr())
}

/// Loads and validates the scene file at `path` (UTF-8) and builds its planning space; null on
/// error (see [`fc_last_error`]).
///
/// # Safety
/// `path` must be null or a NUL-terminated string.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fc_scene_load(path: *const c_char) -> *mut FcScene {
    guard(std::ptr::null_mut(), || {
        if path.is_null() {
            return Err("null path".into());
        }
        // SAFETY: the caller passes a NUL-terminated string.
        let path = unsafe { CStr::from_ptr(path) }
            .to_str()
            .map_err(|_| "the path is not UTF-8".to_string())?;
        let scene = flycrane::scene::load_file(Path::new(path)).map_err(|e| e.to_string())?;
        let space = FlyCraneSpace::new(&scene);
        let settings = scene.planner.settings();
        Ok(Box::into_raw(Box::new(FcScene {
            scene,
            space,
            settings,
        })))
    })
}

/// Frees a handle from [`fc_scene_load`] (null is ignored).
///
/// # Safety
/// Pointer arguments must be null or valid for the lengths stated (crate docs); a handle
/// must come from [`fc_scene_load`] and not have been freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fc_free(h: *mut FcScene) {
    guard((), || {
        if !h.is_null() {
            // SAFETY: `h` came from `Box::into_raw` in `fc_scene_load` and is freed once.
            drop(unsafe { Box::from_raw(h) });
        }
        Ok(())
    })
}

/// Writes the scene's name (NUL-terminated, truncated to `len - 1` bytes) into `out`; 0 on
/// success, -1 on error.
///
/// # Safety
/// Pointer arguments must be null or valid for the lengths stated (crate docs); a handle
/// must come from [`fc_scene_load`] and not have been freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fc_name(h: *const FcScene, out: *mut c_char, len: usize) -> c_int {
    guard(-1, || {
        let s = scene_ref(h)?;
        if out.is_null() || len == 0 {
            return Err("no room for the name".into());
        }
        let bytes = s.scene.name.as_bytes();
        let n = bytes.len().min(len - 1);
        // SAFETY: the caller passes `len` writable bytes.
        let dst = unsafe { std::slice::from_raw_parts_mut(out.cast::<u8>(), len) };
        dst[..n].copy_from_slice(&bytes[..n]);
        dst[n] = 0;
        Ok(0)
    })
}

/// The scene's bounds, 13 doubles: `position_min[3], position_max[3], tilt_max,
/// azimuth[2], torsion[2], alpha[2]` (m, rad); 0 on success, -1 on error.
///
/// # Safety
/// Pointer arguments must be null or valid for the lengths stated (crate docs); a handle
/// must come from [`fc_scene_load`] and not have been freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fc_bounds(h: *const FcScene, out: *mut f64) -> c_int {
    guard(-1, || {
        let b = &scene_ref(h)?.scene.bounds;
        write(
            out,
            &[
                b.position_min.x,
                b.position_min.y,
                b.position_min.z,
                b.position_max.x,
                b.position_max.y,
                b.position_max.z,
                b.tilt_max,
                b.azimuth[0],
                b.azimuth[1],
                b.torsion[0],
                b.torsion[1],
                b.alpha[0],
                b.alpha[1],
            ],
        )?;
        Ok(0)
    })
}

/// The scene's start configuration (nine doubles); 0 on success, -1 on error.
///
/// # Safety
/// Pointer arguments must be null or valid for the lengths stated (crate docs); a handle
/// must come from [`fc_scene_load`] and not have been freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fc_start(h: *const FcScene, out: *mut f64) -> c_int {
    guard(-1, || {
        config_to(&scene_ref(h)?.scene.start, out)?;
        Ok(0)
    })
}

/// The scene's goal configuration (nine doubles); 0 on success, -1 on error.
///
/// # Safety
/// Pointer arguments must be null or valid for the lengths stated (crate docs); a handle
/// must come from [`fc_scene_load`] and not have been freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fc_goal(h: *const FcScene, out: *mut f64) -> c_int {
    guard(-1, || {
        config_to(&scene_ref(h)?.scene.goal, out)?;
        Ok(0)
    })
}

/// The scene's planner settings, 4 doubles: `step` (δ, m of the configuration distance),
/// `edge_resolution` (m), `goal_bias`, `max_time_s` (∞ where none); 0 on success, -1 on error.
///
/// # Safety
/// Pointer arguments must be null or valid for the lengths stated (crate docs); a handle
/// must come from [`fc_scene_load`] and not have been freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fc_planner_settings(h: *const FcScene, out: *mut f64) -> c_int {
    guard(-1, || {
        let s = &scene_ref(h)?.settings;
        write(
            out,
            &[
                s.params.step,
                s.params.edge_resolution,
                s.params.goal_bias,
                s.max_time_s,
            ],
        )?;
        Ok(0)
    })
}

/// 1 when `q` is valid (statics + bounds + collision: exactly what the planner's
/// `FlyCraneSpace::cost` accepts), 0 when not, -1 on error.
///
/// # Safety
/// Pointer arguments must be null or valid for the lengths stated (crate docs); a handle
/// must come from [`fc_scene_load`] and not have been freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fc_valid(h: *const FcScene, q: *const f64) -> c_int {
    guard(-1, || {
        let s = scene_ref(h)?;
        Ok(c_int::from(s.space.cost(&config_from(q)?).is_some()))
    })
}

/// c(q) (docs/design.md §Cost, in the scene's cost kind) where `q` is valid; NaN where it is not or on
/// error.
///
/// # Safety
/// Pointer arguments must be null or valid for the lengths stated (crate docs); a handle
/// must come from [`fc_scene_load`] and not have been freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fc_cost(h: *const FcScene, q: *const f64) -> f64 {
    guard(f64::NAN, || {
        let s = scene_ref(h)?;
        Ok(s.space.cost(&config_from(q)?).unwrap_or(f64::NAN))
    })
}

/// Our configuration distance (RMS displacement of the attachment points and robots, m)
/// between `a` and `b`; NaN on error.
///
/// # Safety
/// Pointer arguments must be null or valid for the lengths stated (crate docs); a handle
/// must come from [`fc_scene_load`] and not have been freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fc_distance(h: *const FcScene, a: *const f64, b: *const f64) -> f64 {
    guard(f64::NAN, || {
        let s = scene_ref(h)?;
        Ok(s.space.distance(&config_from(a)?, &config_from(b)?))
    })
}

/// The platform rotation `R` of `q` (Eq. 1), row-major, 9 doubles; 0 on success, -1 on error.
/// For checking a caller's own conversion to quaternions.
///
/// # Safety
/// Pointer arguments must be null or valid for the lengths stated (crate docs); a handle
/// must come from [`fc_scene_load`] and not have been freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fc_rotation(q: *const f64, out: *mut f64) -> c_int {
    guard(-1, || {
        let r: Mat3 = config_from(q)?.rotation();
        let rows: Vec<f64> = (0..3)
            .flat_map(|i| (0..3).map(move |j| r[(i, j)]))
            .collect();
        write(out, &rows)?;
        Ok(0)
    })
}

/// The metrics of the path through the `n` configurations at `states` (9 doubles each), sampled
/// every `edge_resolution` of the scene with flycrane's interpolation (p and α linear, R by
/// slerp), as `flycrane plan` scores its paths: writes 5 doubles `avg_cost, max_cost,
/// mechanical_work, integral_cost, length` (an invalid sample counts as infinite cost);
/// 0 on success, -1 on error.
///
/// # Safety
/// Pointer arguments must be null or valid for the lengths stated (crate docs); a handle
/// must come from [`fc_scene_load`] and not have been freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fc_path_metrics(
    h: *const FcScene,
    states: *const f64,
    n: usize,
    out: *mut f64,
) -> c_int {
    guard(-1, || {
        let s = scene_ref(h)?;
        let path = path_from(states, n)?;
        let m = path_metrics(&s.space, &path, s.settings.params.edge_resolution);
        write(
            out,
            &[
                m.avg_cost,
                m.max_cost,
                m.mechanical_work,
                m.integral_cost,
                m.length,
            ],
        )?;
        Ok(0)
    })
}

/// Finds the first invalid configuration among those [`fc_path_metrics`] samples along the
/// path at `states` (`n` configurations): writes it to `out` (nine doubles) and returns 1, or
/// returns 0 when every sample is valid; -1 on error.
///
/// # Safety
/// Pointer arguments must be null or valid for the lengths stated (crate docs); a handle
/// must come from [`fc_scene_load`] and not have been freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fc_first_invalid(
    h: *const FcScene,
    states: *const f64,
    n: usize,
    out: *mut f64,
) -> c_int {
    guard(-1, || {
        let s = scene_ref(h)?;
        let path = path_from(states, n)?;
        let samples = sample_path(&s.space, &path, s.settings.params.edge_resolution);
        match samples.iter().find(|q| s.space.cost(q).is_none()) {
            Some(q) => {
                config_to(q, out)?;
                Ok(1)
            }
            None => Ok(0),
        }
    })
}
