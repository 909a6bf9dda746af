//! Cost slices: c(q) (Eq. 8) over a grid of two of the nine configuration coordinates, the
//! other seven held at a given configuration — a map of how close that configuration is to
//! losing a cable (Eq. 5–6) or a robot's thrust (Eq. 7). Pure computation, no I/O; the cells
//! are evaluated in parallel with rayon.
//!
//! Each axis spans its coordinate's range in the scene bounds (θ: `[0, θ_max]`), cut into
//! `n` cells; a cell stands for the configuration at its centre, except that the column and
//! the row holding the given configuration are snapped onto it, so that its own cell is the
//! configuration itself and the lines through it are exact cuts.
//!
//! A cell is a cost (finite, > 0), statically infeasible with the first failed constraint
//! (singular `J`, a slack cable `t_min ≤ f_min`, an overloaded cable `t_max ≥ f_max`, a robot
//! at `m ≥ h`), or — only when asked, as collision checks cost far more than the statics — in
//! collision. The model's cost evaluation is ~1 µs, so a 256×256 slice of statics takes tens
//! of milliseconds on two cores (`cargo bench --bench slice`).

use crate::model::{Configuration, Crane, Statics};
use crate::scene::Bounds;
use crate::validity::Validator;
use rayon::prelude::*;

/// One of the nine coordinates of `q = (p, τ, α)`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Coordinate {
    /// x of P, m.
    X,
    /// y of P, m.
    Y,
    /// z of P, m.
    Z,
    /// φ: azimuth of the tilt.
    Phi,
    /// θ: tilt.
    Theta,
    /// σ: torsion.
    Sigma,
    /// α_16 (robot 1).
    Alpha16,
    /// α_23 (robot 2).
    Alpha23,
    /// α_45 (robot 3).
    Alpha45,
}

impl Coordinate {
    /// All nine, in the order of `flycrane inspect --config`.
    pub const ALL: [Coordinate; 9] = [
        Coordinate::X,
        Coordinate::Y,
        Coordinate::Z,
        Coordinate::Phi,
        Coordinate::Theta,
        Coordinate::Sigma,
        Coordinate::Alpha16,
        Coordinate::Alpha23,
        Coordinate::Alpha45,
    ];

    /// The name shown to users.
    pub fn label(self) -> &'static str {
        match self {
            Coordinate::X => "x",
            Coordinate::Y => "y",
            Coordinate::Z => "z",
            Coordinate::Phi => "φ",
            Coordinate::Theta => "θ",
            Coordinate::Sigma => "σ",
            Coordinate::Alpha16 => "α16",
            Coordinate::Alpha23 => "α23",
            Coordinate::Alpha45 => "α45",
        }
    }

    /// True for the six angles (radians inside, degrees shown).
    pub fn is_angle(self) -> bool {
        !matches!(self, Coordinate::X | Coordinate::Y | Coordinate::Z)
    }

    /// The unit shown to users ("m" or "°").
    pub fn unit(self) -> &'static str {
        if self.is_angle() { "°" } else { "m" }
    }

    /// A value in the code's unit (m, rad) in the shown one (m, °).
    pub fn to_display(self, v: f64) -> f64 {
        if self.is_angle() { v.to_degrees() } else { v }
    }

    /// Its value in `q` (m or rad).
    pub fn get(self, q: &Configuration) -> f64 {
        match self {
            Coordinate::X => q.position.x,
            Coordinate::Y => q.position.y,
            Coordinate::Z => q.position.z,
            Coordinate::Phi => q.tilt_torsion.phi,
            Coordinate::Theta => q.tilt_torsion.theta,
            Coordinate::Sigma => q.tilt_torsion.sigma,
            Coordinate::Alpha16 => q.alpha[0],
            Coordinate::Alpha23 => q.alpha[1],
            Coordinate::Alpha45 => q.alpha[2],
        }
    }

    /// Sets its value in `q` (m or rad).
    pub fn set(self, q: &mut Configuration, v: f64) {
        match self {
            Coordinate::X => q.position.x = v,
            Coordinate::Y => q.position.y = v,
            Coordinate::Z => q.position.z = v,
            Coordinate::Phi => q.tilt_torsion.phi = v,
            Coordinate::Theta => q.tilt_torsion.theta = v,
            Coordinate::Sigma => q.tilt_torsion.sigma = v,
            Coordinate::Alpha16 => q.alpha[0] = v,
            Coordinate::Alpha23 => q.alpha[1] = v,
            Coordinate::Alpha45 => q.alpha[2] = v,
        }
    }

    /// Its range in `bounds`, `[lo, hi]` (m or rad; θ from 0 to θ_max).
    pub fn range(self, bounds: &Bounds) -> [f64; 2] {
        match self {
            Coordinate::X => [bounds.position_min.x, bounds.position_max.x],
            Coordinate::Y => [bounds.position_min.y, bounds.position_max.y],
            Coordinate::Z => [bounds.position_min.z, bounds.position_max.z],
            Coordinate::Phi => bounds.azimuth,
            Coordinate::Theta => [0.0, bounds.tilt_max],
            Coordinate::Sigma => bounds.torsion,
            Coordinate::Alpha16 | Coordinate::Alpha23 | Coordinate::Alpha45 => bounds.alpha,
        }
    }
}

/// Why a cell has no cost: the first static constraint it fails.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Infeasible {
    /// `J` singular or too badly conditioned.
    Singular,
    /// A cable could go slack: `t_min ≤ f_min` (Eq. 5).
    Slack {
        /// 1-based cable.
        cable: u8,
    },
    /// A cable could be overloaded: `t_max ≥ f_max` (Eq. 6).
    Overload {
        /// 1-based cable.
        cable: u8,
    },
    /// A robot would need more than its thrust: `m ≥ h` (Eq. 7).
    Thrust {
        /// 1-based robot.
        robot: u8,
    },
}

impl std::fmt::Display for Infeasible {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Infeasible::Singular => write!(f, "singular Jacobian"),
            Infeasible::Slack { cable } => write!(f, "cable {cable} slack (Eq. 5)"),
            Infeasible::Overload { cable } => write!(f, "cable {cable} overloaded (Eq. 6)"),
            Infeasible::Thrust { robot } => write!(f, "robot {robot} out of thrust (Eq. 7)"),
        }
    }
}

/// What one cell shows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Cell {
    /// Statically feasible (and collision-free when collisions were checked): c(q).
    Cost(f64),
    /// Statically infeasible.
    Infeasible(Infeasible),
    /// Feasible, but something collides (only when collisions were asked for).
    Collision,
}

impl Cell {
    /// The cost, where there is one.
    pub fn cost(self) -> Option<f64> {
        match self {
            Cell::Cost(c) => Some(c),
            _ => None,
        }
    }
}

/// What to compute.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct SliceRequest {
    /// The horizontal and the vertical coordinate.
    pub axes: [Coordinate; 2],
    /// Cells along each axis.
    pub resolution: [usize; 2],
    /// Also check collisions (much dearer than the statics).
    pub collisions: bool,
}

/// The default number of cells along each axis.
pub const DEFAULT_RESOLUTION: usize = 256;

/// The most cells along one axis.
pub const MAX_RESOLUTION: usize = 4096;

impl SliceRequest {
    /// A slice over `axes` at the default resolution, statics only.
    pub fn new(axes: [Coordinate; 2]) -> Self {
        Self {
            axes,
            resolution: [DEFAULT_RESOLUTION; 2],
            collisions: false,
        }
    }
}

/// Why a slice cannot be computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum SliceError {
    /// Both axes are the same coordinate.
    #[error("the two axes are the same coordinate ({0})")]
    SameAxis(&'static str),
    /// A resolution is 0 or above [`MAX_RESOLUTION`].
    #[error("a slice needs 1 to {MAX_RESOLUTION} cells along each axis, not {0}")]
    Resolution(usize),
    /// The configuration has a non-finite coordinate.
    #[error("the configuration has a non-finite coordinate")]
    NotFinite,
}

/// A computed slice: `cells[row * n_x + column]`, column along `axes[0]`, row along
/// `axes[1]`, row 0 at the low end.
#[derive(Clone, Debug, PartialEq)]
pub struct CostSlice {
    /// The request it answers.
    pub request: SliceRequest,
    /// The configuration it cuts through.
    pub centre: Configuration,
    /// Each axis's `[lo, hi]` (m or rad).
    pub ranges: [[f64; 2]; 2],
    /// The centre's column and row, where it lies inside the ranges.
    pub centre_cell: [Option<usize>; 2],
    /// The cells, row by row.
    pub cells: Vec<Cell>,
}

/// The first static constraint `statics` fails, if any (the order of Eq. 5, 6, 7).
fn first_violation(crane: &Crane, s: &Statics) -> Option<Infeasible> {
    let p = crane.params();
    for i in 0..6 {
        if s.tension_min[i] <= p.tension_min[i] || s.tension_min[i].is_nan() {
            return Some(Infeasible::Slack { cable: i as u8 + 1 });
        }
        if s.tension_max[i] >= p.tension_max[i] || s.tension_max[i].is_nan() {
            return Some(Infeasible::Overload { cable: i as u8 + 1 });
        }
    }
    (0..3)
        .find(|&k| s.thrust_max[k] >= p.max_thrust[k] || s.thrust_max[k].is_nan())
        .map(|k| Infeasible::Thrust { robot: k as u8 + 1 })
}

/// The cell of `q`: its cost, or why it has none.
pub fn evaluate_cell(validator: &Validator, q: &Configuration, collisions: bool) -> Cell {
    let crane = &validator.crane;
    let eval = crane.evaluate(q);
    let statics = match &eval.statics {
        Ok(s) => s,
        Err(_) => return Cell::Infeasible(Infeasible::Singular),
    };
    if let Some(why) = first_violation(crane, statics) {
        return Cell::Infeasible(why);
    }
    let cost = eval.cost(crane);
    if !cost.is_finite() {
        // Feasible by every inequality, yet a factor of Eq. 8 rounded to zero.
        return Cell::Infeasible(Infeasible::Singular);
    }
    if collisions && !validator.world.is_free(&eval.state) {
        return Cell::Collision;
    }
    Cell::Cost(cost)
}

/// The cell `[lo, hi]` cut into `n` holds `v`, if any.
fn cell_of(v: f64, [lo, hi]: [f64; 2], n: usize) -> Option<usize> {
    if !(v >= lo && v <= hi) {
        return None;
    }
    if hi <= lo {
        return Some(0);
    }
    Some((((v - lo) / (hi - lo) * n as f64) as usize).min(n - 1))
}

impl CostSlice {
    /// Computes the slice of `request` through `centre`, in parallel.
    pub fn compute(
        validator: &Validator,
        centre: &Configuration,
        request: SliceRequest,
    ) -> Result<Self, SliceError> {
        let mut slice = Self::unfilled(validator, centre, request)?;
        slice.fill_rows(validator, 0..request.resolution[1]);
        Ok(slice)
    }

    /// The slice of `request` through `centre` with no row computed yet (every cell
    /// [`Infeasible::Singular`] until [`Self::fill_rows`] computes it): what a caller that
    /// cannot wait for the whole slice computes a few rows at a time.
    pub fn unfilled(
        validator: &Validator,
        centre: &Configuration,
        request: SliceRequest,
    ) -> Result<Self, SliceError> {
        let [a, b] = request.axes;
        if a == b {
            return Err(SliceError::SameAxis(a.label()));
        }
        for n in request.resolution {
            if n == 0 || n > MAX_RESOLUTION {
                return Err(SliceError::Resolution(n));
            }
        }
        if !centre.is_finite() {
            return Err(SliceError::NotFinite);
        }
        let ranges = [a.range(&validator.bounds), b.range(&validator.bounds)];
        let [nx, ny] = request.resolution;
        let centre_cell = [
            cell_of(a.get(centre), ranges[0], nx),
            cell_of(b.get(centre), ranges[1], ny),
        ];
        Ok(Self {
            request,
            centre: *centre,
            ranges,
            centre_cell,
            cells: vec![Cell::Infeasible(Infeasible::Singular); nx * ny],
        })
    }

    /// Computes the cells of `rows` (those of them the slice has), in parallel.
    pub fn fill_rows(&mut self, validator: &Validator, rows: std::ops::Range<usize>) {
        let [nx, ny] = self.request.resolution;
        let rows = rows.start.min(ny)..rows.end.min(ny);
        let [a, b] = self.request.axes;
        let xs: Vec<f64> = (0..nx).map(|i| self.value(0, i)).collect();
        let ys: Vec<f64> = rows.clone().map(|j| self.value(1, j)).collect();
        let (centre, collisions) = (self.centre, self.request.collisions);
        let cells = &mut self.cells[rows.start * nx..rows.end * nx];
        cells
            .par_chunks_mut(nx)
            .zip(ys.par_iter())
            .for_each(|(out, &y)| {
                let mut q = centre;
                b.set(&mut q, y);
                for (cell, &x) in out.iter_mut().zip(&xs) {
                    a.set(&mut q, x);
                    *cell = evaluate_cell(validator, &q, collisions);
                }
            });
    }

    /// Cells along each axis.
    pub fn resolution(&self) -> [usize; 2] {
        self.request.resolution
    }

    /// The value (m or rad) that cell `index` along axis `axis` (0 or 1) stands for: its
    /// centre, or the centre configuration's own value in the centre's cell.
    pub fn value(&self, axis: usize, index: usize) -> f64 {
        let coordinate = self.request.axes[axis];
        if self.centre_cell[axis] == Some(index) {
            return coordinate.get(&self.centre);
        }
        let [lo, hi] = self.ranges[axis];
        let n = self.request.resolution[axis];
        lo + (index as f64 + 0.5) * (hi - lo) / n as f64
    }

    /// The configuration that cell `(column, row)` stands for.
    pub fn configuration(&self, column: usize, row: usize) -> Configuration {
        let mut q = self.centre;
        self.request.axes[0].set(&mut q, self.value(0, column));
        self.request.axes[1].set(&mut q, self.value(1, row));
        q
    }

    /// The cell at `(column, row)`, `None` outside the grid.
    pub fn cell(&self, column: usize, row: usize) -> Option<Cell> {
        let [nx, ny] = self.request.resolution;
        (column < nx && row < ny).then(|| self.cells[row * nx + column])
    }

    /// The cell holding the centre configuration, where it lies inside both ranges.
    pub fn centre_cell(&self) -> Option<(usize, usize)> {
        Some((self.centre_cell[0]?, self.centre_cell[1]?))
    }

    /// Lowest and highest cost among the cells (`None` if none is feasible).
    pub fn cost_bounds(&self) -> Option<(f64, f64)> {
        self.cells
            .iter()
            .filter_map(|c| c.cost())
            .fold(None, |acc, c| match acc {
                None => Some((c, c)),
                Some((lo, hi)) => Some((f64::min(lo, c), f64::max(hi, c))),
            })
    }

    /// Share of the cells with a cost.
    pub fn feasible_fraction(&self) -> f64 {
        let feasible = self.cells.iter().filter(|c| c.cost().is_some()).count();
        feasible as f64 / self.cells.len() as f64
    }
}
