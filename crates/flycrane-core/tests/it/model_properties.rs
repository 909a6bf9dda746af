//! Property tests of the model: invariance under translation and rotation about the vertical,
//! tension extremes against sampled wrenches of the ellipsoid, the thrust maximum against a
//! dense grid, and a finite cost exactly where the statics are feasible.

use crate::common;

use common::*;
use flycrane_core::model::statics::{invert_jacobian, screw_jacobian};
use flycrane_core::model::thrust::robot_force;
use flycrane_core::model::tilt_torsion::rot_z;
use flycrane_core::model::{Configuration, Crane, Mat6, ROBOT_CABLES, TiltTorsion, Vec3, Vec6};
use proptest::prelude::*;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn unit9() -> impl Strategy<Value = [f64; 9]> {
    proptest::array::uniform9(0.0..1.0f64)
}

fn crane_index() -> impl Strategy<Value = usize> {
    0..4usize
}

/// The crane turned by ψ about the vertical: only the world-frame ellipsoid turns with it.
fn turned(crane: &Crane, psi: f64) -> Crane {
    let mut t = Mat6::zeros();
    let r = rot_z(psi);
    t.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
    t.fixed_view_mut::<3, 3>(3, 3).copy_from(&r);
    let mut p = crane.params().clone();
    p.wrench = p.wrench.rotated(&t);
    Crane::new(p).unwrap()
}

fn assert_same_statics(crane_a: &Crane, qa: &Configuration, crane_b: &Crane, qb: &Configuration) {
    let (a, b) = (crane_a.evaluate(qa), crane_b.evaluate(qb));
    match (a.statics, b.statics) {
        (Ok(sa), Ok(sb)) => {
            for i in 0..6 {
                assert!(
                    close(sa.f0[i], sb.f0[i], 1e-7),
                    "f0 {} vs {}",
                    sa.f0[i],
                    sb.f0[i]
                );
                assert!(close(sa.tension_min[i], sb.tension_min[i], 1e-7));
                assert!(close(sa.tension_max[i], sb.tension_max[i], 1e-7));
            }
            for k in 0..3 {
                assert!(close(sa.thrust_max[k], sb.thrust_max[k], 1e-7));
            }
            let (ca, cb) = (a.cost(crane_a), b.cost(crane_b));
            assert_eq!(ca.is_finite(), cb.is_finite());
            if ca.is_finite() {
                assert!(close(ca, cb, 1e-6), "cost {ca} vs {cb}");
            }
        }
        (Err(_), Err(_)) => {}
        (x, y) => panic!("one regular, one singular: {x:?} {y:?}"),
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn translation_changes_nothing(u in unit9(), which in crane_index(), shift in proptest::array::uniform3(-50.0..50.0f64)) {
        let (_, crane) = &cranes()[which];
        let q = config_from_unit(u, 40.0, (30.0, 100.0));
        let mut moved = q;
        moved.position += Vec3::from(shift);
        assert_same_statics(crane, &q, crane, &moved);
    }

    #[test]
    fn rotation_about_the_vertical_changes_nothing(u in unit9(), which in crane_index(), psi in -3.2..3.2f64) {
        let (_, crane) = &cranes()[which];
        let q = config_from_unit(u, 40.0, (30.0, 100.0));
        // Turning the whole system by ψ: p → Rz(ψ) p, R → Rz(ψ) R, i.e. φ + ψ and σ + ψ.
        let t = q.tilt_torsion;
        let turned_q = Configuration {
            position: rot_z(psi) * q.position,
            tilt_torsion: TiltTorsion::new(t.phi + psi, t.theta, t.sigma + psi),
            alpha: q.alpha,
        };
        assert!((turned_q.rotation() - rot_z(psi) * q.rotation()).norm() < 1e-12);
        let turned_crane = turned(crane, psi);
        assert_same_statics(crane, &q, &turned_crane, &turned_q);
    }

    #[test]
    fn cost_is_finite_exactly_when_statically_feasible(u in unit9(), which in crane_index()) {
        let (_, crane) = &cranes()[which];
        let q = config_from_unit(u, 90.0, (0.0, 180.0));
        let eval = crane.evaluate(&q);
        let c = eval.cost(crane);
        prop_assert_eq!(c.is_finite(), eval.is_feasible(crane));
        if c.is_finite() {
            prop_assert!(c > 0.0);
        }
    }

    #[test]
    fn corner_thrust_bounds_a_dense_grid(u in unit9(), which in crane_index()) {
        let (_, crane) = &cranes()[which];
        let q = config_from_unit(u, 40.0, (30.0, 100.0));
        let eval = crane.evaluate(&q);
        let Ok(s) = eval.statics else { return Ok(()) };
        for (k, &(i, j)) in ROBOT_CABLES.iter().enumerate() {
            let (vi, vj) = (s.half_width[i], s.half_width[j]);
            let n = 40;
            for a in 0..=n {
                for b in 0..=n {
                    let li = -vi + 2.0 * vi * a as f64 / n as f64;
                    let lj = -vj + 2.0 * vj * b as f64 / n as f64;
                    let f = robot_force(crane, &eval.state, &s.f0, k, li, lj);
                    prop_assert!(f <= s.thrust_max[k] * (1.0 + 1e-12), "robot {} grid {f} > corner {}", k + 1, s.thrust_max[k]);
                }
            }
        }
    }
}

/// A random unit vector in R⁶.
fn unit6(rng: &mut ChaCha8Rng) -> Vec6 {
    loop {
        // Box-Muller pairs give a Gaussian vector; its direction is uniform.
        let v = Vec6::from_fn(|_, _| {
            let (u1, u2): (f64, f64) = (rng.random_range(1e-12..1.0), rng.random_range(0.0..1.0));
            (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
        });
        if v.norm() > 1e-9 {
            return v.normalize();
        }
    }
}

#[test]
fn analytic_tension_extremes_match_sampled_wrenches_on_the_ellipsoid() {
    let mut rng = ChaCha8Rng::seed_from_u64(2013);
    for (name, crane) in cranes() {
        let e = *crane.params().wrench.matrix();
        let mut checked = 0;
        while checked < 25 {
            let u: [f64; 9] = std::array::from_fn(|_| rng.random_range(0.0..1.0));
            let q = config_from_unit(u, 35.0, (35.0, 85.0));
            let eval = crane.evaluate(&q);
            let Ok(s) = eval.statics else { continue };
            let j_inv = invert_jacobian(&screw_jacobian(&eval.state)).unwrap();
            let w0 = crane.applied_wrench(&(eval.state.rotation * crane.params().load_com));
            // A point of the ellipsoid's surface in direction d: ŵ0 + d / sqrt(dᵀ E d).
            let on_surface = |d: &Vec6| w0 + d / (d.transpose() * e * d)[(0, 0)].sqrt();
            let tensions = |d: &Vec6| j_inv * on_surface(d);
            let mut best_hi = [f64::NEG_INFINITY; 6];
            let mut best_lo = [f64::INFINITY; 6];
            let mut dirs_hi = [Vec6::zeros(); 6];
            let mut dirs_lo = [Vec6::zeros(); 6];
            for _ in 0..3000 {
                let d = unit6(&mut rng);
                let f = tensions(&d);
                for i in 0..6 {
                    assert!(
                        f[i] <= s.tension_max[i] + 1e-9 * s.tension_max[i].abs().max(1.0),
                        "{name}: sample above t_max"
                    );
                    assert!(
                        f[i] >= s.tension_min[i] - 1e-9 * s.tension_min[i].abs().max(1.0),
                        "{name}: sample below t_min"
                    );
                    if f[i] > best_hi[i] {
                        best_hi[i] = f[i];
                        dirs_hi[i] = d;
                    }
                    if f[i] < best_lo[i] {
                        best_lo[i] = f[i];
                        dirs_lo[i] = d;
                    }
                }
            }
            // Refine each extreme by a random walk on the sphere that keeps only improvements.
            for i in 0..6 {
                let mut step = 0.3;
                for _ in 0..3000 {
                    for (best, dir, sign) in [
                        (&mut best_hi[i], &mut dirs_hi[i], 1.0),
                        (&mut best_lo[i], &mut dirs_lo[i], -1.0),
                    ] {
                        let cand = (*dir + unit6(&mut rng) * step).normalize();
                        let f = tensions(&cand)[i];
                        assert!(f <= s.tension_max[i] + 1e-9 * s.tension_max[i].abs().max(1.0));
                        assert!(f >= s.tension_min[i] - 1e-9 * s.tension_min[i].abs().max(1.0));
                        if sign * (f - *best) > 0.0 {
                            *best = f;
                            *dir = cand;
                        }
                    }
                    step = (step * 0.998).max(1e-4);
                }
                let v = s.half_width[i];
                assert!(
                    (s.tension_max[i] - best_hi[i]).abs() <= 1e-3 * v,
                    "{name} cable {}: sampled max {} vs t_max {}",
                    i + 1,
                    best_hi[i],
                    s.tension_max[i]
                );
                assert!(
                    (best_lo[i] - s.tension_min[i]).abs() <= 1e-3 * v,
                    "{name} cable {}: sampled min {} vs t_min {}",
                    i + 1,
                    best_lo[i],
                    s.tension_min[i]
                );
            }
            checked += 1;
        }
    }
}
