//! The full verdict on one configuration (docs/design.md §Validity): statically feasible, inside the
//! scene bounds, and collision-free — and, for `inspect`, every violated constraint named.
//!
//! It joins the model, the bounds and the collision world; the planning space will call
//! [`Validator::cost_if_valid`] on its hot path, the CLI [`Validator::inspect`].

use crate::collision::CollisionWorld;
use crate::model::{Configuration, Crane, CraneState, feasibility};
use crate::scene::{Bounds, Scene};
use serde::Serialize;

/// Everything needed to judge configurations of one scene.
#[derive(Debug)]
pub struct Validator {
    /// The FlyCrane.
    pub crane: Crane,
    /// The scene's bounds.
    pub bounds: Bounds,
    /// Obstacles, load and platform bodies.
    pub world: CollisionWorld,
}

/// What `flycrane inspect` prints (docs/design.md §Interface). Tension and thrust entries are `null`
/// where the screw Jacobian is singular; `cost` is `null` where infeasible.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Inspection {
    /// Robot positions `a_16, a_23, a_45` in the world, m.
    pub robots: [[f64; 3]; 3],
    /// `f0`, N.
    pub tensions: Option<[f64; 6]>,
    /// `t_min`, N: each cable's lowest tension over the wrench ellipsoid (JSON
    /// `tension_lowest`: computed, not the scene's limit `tension_min`).
    #[serde(rename = "tension_lowest")]
    pub tension_min: Option<[f64; 6]>,
    /// `t_max`, N: each cable's highest tension (JSON `tension_highest`).
    #[serde(rename = "tension_highest")]
    pub tension_max: Option<[f64; 6]>,
    /// `m_ij`, N: each robot's highest required thrust (JSON `thrust_highest`: computed,
    /// not the scene's limit `max_thrust`).
    #[serde(rename = "thrust_highest")]
    pub thrust_max: Option<[f64; 3]>,
    /// Statically feasible (Eq. 5–7 and a regular `J`).
    pub feasible: bool,
    /// No contact.
    pub collision_free: bool,
    /// Feasible, inside the bounds and collision-free.
    pub valid: bool,
    /// c(q) (Eq. 8), or `null` where infeasible.
    pub cost: Option<f64>,
    /// Every failed constraint: statics, then bounds, then contacts.
    pub violations: Vec<String>,
}

impl Validator {
    /// The validator of `scene`: builds its collision world once.
    pub fn new(scene: &Scene) -> Self {
        Self {
            crane: scene.crane.clone(),
            bounds: scene.bounds,
            world: CollisionWorld::from_scene(scene),
        }
    }

    /// `Some(c(q))` when `q` is valid, `None` otherwise; cheapest checks first, no allocation.
    pub fn cost_if_valid(&self, q: &Configuration) -> Option<f64> {
        if !q.is_finite() || !self.bounds.contains(q) {
            return None;
        }
        let eval = self.crane.evaluate(q);
        let cost = eval.cost(&self.crane);
        (cost.is_finite() && self.world.is_free(&eval.state)).then_some(cost)
    }

    /// `Some(c(q))` when `q` is statically feasible and inside the bounds, whatever it
    /// touches: [`Self::cost_if_valid`] without the collision test.
    pub fn cost_ignoring_contacts(&self, q: &Configuration) -> Option<f64> {
        if !q.is_finite() || !self.bounds.contains(q) {
            return None;
        }
        let cost = self.crane.evaluate(q).cost(&self.crane);
        cost.is_finite().then_some(cost)
    }

    /// True when nothing touches at `q` (whatever its statics).
    pub fn collision_free(&self, q: &Configuration) -> bool {
        self.world.is_free(&CraneState::new(&self.crane, q))
    }

    /// True when `q` is valid.
    pub fn is_valid(&self, q: &Configuration) -> bool {
        self.cost_if_valid(q).is_some()
    }

    /// [`Self::inspect`]'s numbers at `q`, without its sentences and with no allocation:
    /// `f0` and `m_ij` written into `tensions` (6) and `thrusts` (3), NaN where `J` is
    /// singular; returns whether `q` is valid, c(q) where finite, and whether something
    /// touches.
    pub fn numbers(
        &self,
        q: &Configuration,
        tensions: &mut [f64],
        thrusts: &mut [f64],
    ) -> (bool, Option<f64>, bool) {
        let eval = self.crane.evaluate(q);
        let cost = eval.cost(&self.crane);
        let collides = !self.world.is_free(&eval.state);
        match &eval.statics {
            Ok(s) => {
                for (t, f) in tensions.iter_mut().zip(s.f0.iter()) {
                    *t = *f;
                }
                thrusts.copy_from_slice(&s.thrust_max);
            }
            Err(_) => {
                tensions.fill(f64::NAN);
                thrusts.fill(f64::NAN);
            }
        }
        // Feasible (a finite cost: every margin of Eq. 8 positive), inside the bounds and
        // touching nothing, as `inspect`'s `valid`.
        let in_bounds = q.is_finite() && self.bounds.contains(q);
        let feasible = cost.is_finite();
        (
            feasible && in_bounds && !collides,
            feasible.then_some(cost),
            collides,
        )
    }

    /// The full report on `q`.
    pub fn inspect(&self, q: &Configuration) -> Inspection {
        let eval = self.crane.evaluate(q);
        let mut violations: Vec<String> = feasibility::violations(&self.crane, &eval)
            .iter()
            .map(ToString::to_string)
            .collect();
        let feasible = violations.is_empty();
        let bounds = self.bounds.violations(q);
        let in_bounds = bounds.is_empty();
        violations.extend(bounds);
        let contacts = self.world.contacts(&eval.state);
        let collision_free = contacts.is_empty();
        violations.extend(contacts.iter().map(ToString::to_string));
        let statics = eval.statics.ok();
        let cost = eval.cost(&self.crane);
        let six = |v: &crate::model::Vec6| std::array::from_fn(|i| v[i]);
        Inspection {
            robots: eval.state.robots.map(|r| [r.x, r.y, r.z]),
            tensions: statics.map(|s| six(&s.f0)),
            tension_min: statics.map(|s| six(&s.tension_min)),
            tension_max: statics.map(|s| six(&s.tension_max)),
            thrust_max: statics.map(|s| s.thrust_max),
            feasible,
            collision_free,
            valid: feasible && in_bounds && collision_free,
            cost: cost.is_finite().then_some(cost),
            violations,
        }
    }
}
