//! The FlyCrane's constraints at one point `s` of the path, as forms in `(u, x) = (s̈, ṡ²)`
//! (docs/design.md §Flight):
//!
//! - **the wrench ellipsoid**: the inertial wrench `w_in = A u + B x` (Newton–Euler,
//!   [`crate::model::dynamics`]) inside `κ (W − ŵ0)`, i.e. `‖L⁻¹ (A u + B x)‖ ≤ κ` with
//!   `L Lᵀ = E⁻¹`; with the disturbance in the rest of the ellipsoid, every tension stays in
//!   its range;
//! - **each robot's thrust**: `‖g_k + U_k f − m_k r̈_k‖ ≤ h_k − (1 − κ) σ_k`, the nominal
//!   tensions `f = f0 − J⁻¹ w_in` (Eq. 3 with the inertial wrench), `U_k` the robot's two
//!   cable directions, and `σ_k = ‖U_k J⁻¹ L‖₂` the most the rest of the ellipsoid can add;
//! - **each robot's acceleration** `‖r_k' u + r_k'' x‖ ≤ a_max` and **speed**
//!   `‖r_k'‖ √x ≤ v_max`.
//!
//! The path's derivatives in `s` (the centre of mass, the rotation and the robots) are
//! central differences on the spline; every limit is taken [`TIGHTEN`] inside, so that the
//! trajectory between grid points stays within the limits themselves.

use super::path_spline::{PathSpline, configuration_of};
use super::topp::PointConstraints;
use crate::model::crane::ROBOT_CABLES;
use crate::model::dynamics::inertial_wrench;
use crate::model::statics::{Singular, invert_jacobian, screw_jacobian};
use crate::model::tension_range::half_widths;
use crate::model::{Configuration, Crane, CraneState, Dynamics, Mat3, Mat6, Vec3, Vec6};

/// The share of every limit a schedule keeps clear at its grid points.
pub const TIGHTEN: f64 = 0.01;

/// The step of the central differences in `s`.
const STEP: f64 = 1e-4;

/// One of the constraints, by what it limits.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Bound {
    /// The inertial wrench inside `κ E`.
    Wrench,
    /// Robot `k`'s thrust (0-based).
    Thrust(usize),
    /// Robot `k`'s acceleration.
    Acceleration(usize),
    /// Robot `k`'s speed.
    Speed(usize),
}

impl Bound {
    /// Its name in reports: `wrench ellipsoid`, `thrust robot 2`, `speed robot 1`.
    pub fn name(&self) -> String {
        match self {
            Self::Wrench => "wrench ellipsoid".into(),
            Self::Thrust(k) => format!("thrust robot {}", k + 1),
            Self::Acceleration(k) => format!("acceleration robot {}", k + 1),
            Self::Speed(k) => format!("speed robot {}", k + 1),
        }
    }
}

/// `‖c + p u + q x‖ ≤ radius` in `n ≤ 6` dimensions.
#[derive(Clone, Copy, Debug, PartialEq)]
struct NormForm {
    bound: Bound,
    n: usize,
    c: [f64; 6],
    p: [f64; 6],
    q: [f64; 6],
    radius: f64,
}

impl NormForm {
    fn new(bound: Bound, c: &[f64], p: &[f64], q: &[f64], radius: f64) -> Self {
        let fill = |v: &[f64]| std::array::from_fn(|k| v.get(k).copied().unwrap_or(0.0));
        Self {
            bound,
            n: c.len(),
            c: fill(c),
            p: fill(p),
            q: fill(q),
            radius,
        }
    }

    /// `‖c + p u + q x‖`.
    fn value(&self, u: f64, x: f64) -> f64 {
        (0..self.n)
            .map(|k| (self.c[k] + self.p[k] * u + self.q[k] * x).powi(2))
            .sum::<f64>()
            .sqrt()
    }

    /// The `u` with `‖c + p u + q (x + 2 delta u)‖ ≤ r` (the roots of a quadratic in `u`;
    /// `delta` 0: at `x` itself).
    fn interval(&self, x: f64, delta: f64, r: f64) -> Option<(f64, f64)> {
        let (mut a, mut b, mut cc) = (0.0, 0.0, -r * r);
        for k in 0..self.n {
            let v = self.c[k] + self.q[k] * x;
            let p = self.p[k] + 2.0 * delta * self.q[k];
            a += p * p;
            b += p * v;
            cc += v * v;
        }
        if a < 1e-300 {
            return (cc <= 0.0).then_some((f64::NEG_INFINITY, f64::INFINITY));
        }
        let disc = b * b - a * cc;
        (disc >= 0.0).then(|| {
            let root = disc.sqrt();
            ((-b - root) / a, (-b + root) / a)
        })
    }
}

/// The crane at one point of the path: where it is, its statics and the path's derivatives.
#[derive(Clone, Debug, PartialEq)]
pub struct PointModel {
    /// `s`.
    pub s: f64,
    /// The configuration there.
    pub q: Configuration,
    /// Where everything is.
    pub state: CraneState,
    j_inv: Mat6,
    f0: Vec6,
    half_width: Vec6,
    /// `w_in = a_w u + b_w x`.
    a_w: Vec6,
    b_w: Vec6,
    /// `r_k'` and `r_k''`.
    robot_d1: [Vec3; 3],
    robot_d2: [Vec3; 3],
    /// `σ_k = ‖U_k J⁻¹ L‖₂`.
    sigma: [f64; 3],
}

/// `vee` of the skew part of `m`.
fn vee(m: &Mat3) -> Vec3 {
    Vec3::new(
        0.5 * (m[(2, 1)] - m[(1, 2)]),
        0.5 * (m[(0, 2)] - m[(2, 0)]),
        0.5 * (m[(1, 0)] - m[(0, 1)]),
    )
}

/// `U_k`: robot `k`'s two cable directions as a 3×6 map of the tensions.
fn robot_map(state: &CraneState, k: usize) -> nalgebra::Matrix3x6<f64> {
    let (i, j) = ROBOT_CABLES[k];
    let mut u = nalgebra::Matrix3x6::zeros();
    u.set_column(i, &state.cable_dirs[i]);
    u.set_column(j, &state.cable_dirs[j]);
    u
}

impl PointModel {
    /// The crane at `s` on `spline`, or the singular Jacobian there.
    pub fn at(
        crane: &Crane,
        dynamics: &Dynamics,
        spline: &PathSpline,
        s: f64,
    ) -> Result<Self, Singular> {
        let length = spline.length();
        let h = STEP.min(length / 8.0);
        // The stencil s ± 2h, inside the spline (at its ends, a one-sided shift of 2h).
        let centre = s.clamp(2.0 * h, length - 2.0 * h);
        let states: Vec<CraneState> = (-2..=2)
            .map(|k| {
                let q = configuration_of(&spline.eval(centre + k as f64 * h)[0]);
                CraneState::new(crane, &q)
            })
            .collect();
        let q = configuration_of(&spline.eval(s)[0]);
        let state = CraneState::new(crane, &q);
        let p = crane.params();
        let com = |st: &CraneState| st.position + st.rotation * p.load_com;
        let d1 = |f: &dyn Fn(&CraneState) -> Vec3| (f(&states[3]) - f(&states[1])) / (2.0 * h);
        let d2 = |f: &dyn Fn(&CraneState) -> Vec3| {
            (f(&states[3]) - 2.0 * f(&states[2]) + f(&states[1])) / (h * h)
        };
        let omega_at = |k: usize| {
            vee(
                &((states[k + 1].rotation - states[k - 1].rotation) / (2.0 * h)
                    * states[k].rotation.transpose()),
            )
        };
        let omega_s = omega_at(2);
        let omega_ss = (omega_at(3) - omega_at(1)) / (2.0 * h);
        let r_c = state.rotation * p.load_com;
        let inertia = state.rotation * dynamics.inertia * state.rotation.transpose();
        let (c_s, c_ss) = (d1(&com), d2(&com));
        let a_w = inertial_wrench(p.load_mass, &inertia, &r_c, &c_s, &Vec3::zeros(), &omega_s);
        let b_w = inertial_wrench(p.load_mass, &inertia, &r_c, &c_ss, &omega_s, &omega_ss);
        let j_inv = invert_jacobian(&screw_jacobian(&state))?;
        let wrench = crane.applied_wrench(&r_c);
        let f0 = j_inv * wrench;
        let l = p.wrench.inverse_factor();
        let half_width = half_widths(&j_inv, l);
        let sigma = [0, 1, 2].map(|k| {
            let m = robot_map(&state, k) * j_inv * l;
            m.singular_values().max()
        });
        Ok(Self {
            s,
            q,
            state,
            j_inv,
            f0,
            half_width,
            a_w,
            b_w,
            robot_d1: [0, 1, 2].map(|k| d1(&|st: &CraneState| st.robots[k])),
            robot_d2: [0, 1, 2].map(|k| d2(&|st: &CraneState| st.robots[k])),
            sigma,
        })
    }

    /// The inertial wrench at `(u, x)`.
    pub fn inertial_wrench(&self, u: f64, x: f64) -> Vec6 {
        self.a_w * u + self.b_w * x
    }

    /// The nominal tensions at `(u, x)` (no disturbance), N.
    pub fn tensions(&self, u: f64, x: f64) -> Vec6 {
        self.f0 - self.j_inv * self.inertial_wrench(u, x)
    }

    /// How far each tension may move with a disturbance in the rest of the ellipsoid:
    /// `(1 − κ) v_ii`, N.
    pub fn tension_spread(&self, kappa: f64) -> Vec6 {
        self.half_width * (1.0 - kappa)
    }

    /// Robot `k`'s velocity and acceleration at `(ṡ, s̈)`.
    pub fn robot_motion(&self, k: usize, sdot: f64, u: f64) -> (Vec3, Vec3) {
        (
            self.robot_d1[k] * sdot,
            self.robot_d1[k] * u + self.robot_d2[k] * sdot * sdot,
        )
    }

    /// Each robot's thrust at `(u, x)` with the nominal tensions, N.
    pub fn thrusts(&self, crane: &Crane, u: f64, x: f64) -> [f64; 3] {
        let p = crane.params();
        let f = self.tensions(u, x);
        [0, 1, 2].map(|k| {
            let (_, acc) = self.robot_motion(k, x.max(0.0).sqrt(), u);
            let weight = Vec3::new(0.0, 0.0, -p.robot_mass[k] * p.gravity);
            (weight + robot_map(&self.state, k) * f - acc * p.robot_mass[k]).norm()
        })
    }

    /// The constraints here for `crane` with `dynamics` and `kappa`, each limit `tighten`
    /// inside (a share).
    pub fn limits(
        &self,
        crane: &Crane,
        dynamics: &Dynamics,
        kappa: f64,
        tighten: f64,
    ) -> PointLimits {
        let p = crane.params();
        let keep = 1.0 - tighten;
        let l_inv = p
            .wrench
            .inverse_factor()
            .solve_lower_triangular(&Mat6::identity())
            .unwrap_or_else(Mat6::identity);
        let (wa, wb) = (l_inv * self.a_w, l_inv * self.b_w);
        let mut forms = vec![NormForm::new(
            Bound::Wrench,
            &[0.0; 6],
            wa.as_slice(),
            wb.as_slice(),
            kappa * keep,
        )];
        let (ta, tb) = (self.j_inv * self.a_w, self.j_inv * self.b_w);
        let mut cap = f64::INFINITY;
        for k in 0..3 {
            let u = robot_map(&self.state, k);
            let m = p.robot_mass[k];
            let weight = Vec3::new(0.0, 0.0, -m * p.gravity);
            let c = weight + u * self.f0;
            let pa = -(u * ta) - self.robot_d1[k] * m;
            let qb = -(u * tb) - self.robot_d2[k] * m;
            let radius = (p.max_thrust[k] - (1.0 - kappa) * self.sigma[k]) * keep;
            forms.push(NormForm::new(
                Bound::Thrust(k),
                c.as_slice(),
                pa.as_slice(),
                qb.as_slice(),
                radius,
            ));
            forms.push(NormForm::new(
                Bound::Acceleration(k),
                &[0.0; 3],
                self.robot_d1[k].as_slice(),
                self.robot_d2[k].as_slice(),
                dynamics.robot_max_acceleration * keep,
            ));
            let speed = self.robot_d1[k].norm();
            if speed > 0.0 {
                cap = cap.min((dynamics.robot_max_speed * keep / speed).powi(2));
            }
        }
        PointLimits {
            forms,
            cap: cap.min(1e12),
            speeds: self.robot_d1.map(|d| d.norm()),
            limits: (dynamics.robot_max_speed, kappa, tighten),
        }
    }
}

/// The constraints at one grid point, for [`super::topp`].
#[derive(Clone, Debug, PartialEq)]
pub struct PointLimits {
    forms: Vec<NormForm>,
    cap: f64,
    /// `‖r_k'‖`.
    speeds: [f64; 3],
    /// The robots' top speed, κ and the tightening.
    limits: (f64, f64, f64),
}

impl PointLimits {
    /// How much of each limit `(u, x)` uses (1: at the limit itself, not the tightened one).
    pub fn utilisation(&self, u: f64, x: f64) -> Vec<(Bound, f64)> {
        let keep = 1.0 - self.limits.2;
        let mut out: Vec<(Bound, f64)> = self
            .forms
            .iter()
            .map(|f| (f.bound, f.value(u, x) / (f.radius / keep)))
            .collect();
        for (k, speed) in self.speeds.iter().enumerate() {
            out.push((Bound::Speed(k), speed * x.max(0.0).sqrt() / self.limits.0));
        }
        out
    }
}

impl PointLimits {
    /// The `u` admissible at `(u, x + 2 delta u)`.
    fn admissible(&self, x: f64, delta: f64) -> Option<(f64, f64)> {
        let mut range = (f64::NEG_INFINITY, f64::INFINITY);
        if delta > 0.0 {
            range.1 = (self.cap - x) / (2.0 * delta);
        } else if x > self.cap {
            return None;
        }
        for f in &self.forms {
            let (a, b) = f.interval(x, delta, f.radius)?;
            range = (range.0.max(a), range.1.min(b));
            if range.0 > range.1 {
                return None;
            }
        }
        Some(range)
    }
}

impl PointConstraints for PointLimits {
    fn accelerations(&self, x: f64) -> Option<(f64, f64)> {
        self.admissible(x, 0.0)
    }

    fn arriving(&self, x: f64, delta: f64) -> Option<(f64, f64)> {
        self.admissible(x, delta)
    }

    fn x_cap(&self) -> f64 {
        self.cap
    }
}
