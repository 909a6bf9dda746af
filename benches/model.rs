//! Criterion benchmarks of the model and the collision world (the README's performance table).
//!
//! - `statics_and_cost`: Eq. 1–8 at one configuration (kinematics, J, J⁻¹, f0, ranges,
//!   thrust, cost) — target ≤ 1 µs median.
//! - `collision/*`: one configuration of the Rescue scene against its obstacles, whose rubble
//!   heap is a 1,152-triangle mesh, with the crane right over the heap (so the mesh's own BVH is
//!   traversed) and in open street — target ≤ 10 µs median.
//! - `evaluate/10k_configurations`: `Problem::evaluate` (what the Python `Scene.evaluate` runs
//!   per row) over the 10,000 configurations of [`sample`] around the Rescue start, on one
//!   thread, from the numbers; `benches/python_bindings.py` times the same rows through
//!   Python (docs/performance.md §Python).

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test or a benchmark: a failure should stop it, naming what failed"
)]

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use flycrane::kinds::FlyCraneProblem;
use flycrane::model::{Configuration, CraneState};
use flycrane::problem::Problem;
use flycrane::scene;
use flycrane::validity::Validator;
use std::hint::black_box;
use std::path::Path;

fn benches(c: &mut Criterion) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/rescue.toml");
    let scene = scene::load_file(&path).expect("scenes/rescue.toml loads");
    let crane = &scene.crane;
    let validator = Validator::new(&scene);

    let tilted =
        Configuration::from_degrees([0.5, -2.0, 3.0], [40.0, 12.0, 25.0], [50.0, 62.0, 57.0]);
    assert!(crane.evaluate(&tilted).is_feasible(crane));
    c.bench_function("statics_and_cost", |b| {
        b.iter(|| {
            let eval = crane.evaluate(black_box(&tilted));
            black_box(eval.cost(crane))
        })
    });

    let over_rubble = Configuration::from_degrees([3.5, -5.0, 2.05], [0.0, 0.0, 30.0], [55.0; 3]);
    let street = Configuration::from_degrees([0.0, -5.0, 1.5], [0.0, 0.0, 90.0], [55.0; 3]);
    let mut group = c.benchmark_group("collision");
    for (name, q) in [("over_rubble_mesh", over_rubble), ("open_street", street)] {
        let state = CraneState::new(crane, &q);
        group.bench_function(name, |b| {
            b.iter(|| black_box(validator.world.is_free(black_box(&state))))
        });
    }
    group.finish();

    c.bench_function("full_validity_check", |b| {
        b.iter(|| black_box(validator.cost_if_valid(black_box(&over_rubble))))
    });

    let problem = FlyCraneProblem::new(scene.clone());
    let rows = sample(&problem.state_numbers(&scene.start), 10_000);
    let mut group = c.benchmark_group("evaluate");
    group.throughput(Throughput::Elements(10_000));
    group.bench_function("10k_configurations", |b| {
        let mut values = [0.0; 9];
        b.iter(|| {
            let mut valid = 0;
            for row in rows.chunks(9) {
                let q = problem.state_from_numbers(row).expect("finite numbers");
                valid += usize::from(problem.evaluate(&q, &mut values).valid);
            }
            black_box(valid)
        })
    });
    group.finish();
}

/// `n` configurations around `centre` (nine numbers), flattened: row `k`, item `j` is
/// `centre[j] + (frac(k * sqrt(p_j)) - 0.5) * span[j]`, `p_j` the `j`-th prime (a
/// low-discrepancy spread numpy reproduces exactly: `benches/python_bindings.py`).
fn sample(centre: &[f64], n: usize) -> Vec<f64> {
    const PRIMES: [f64; 9] = [2.0, 3.0, 5.0, 7.0, 11.0, 13.0, 17.0, 19.0, 23.0];
    const SPAN: [f64; 9] = [1.0, 1.0, 1.0, 20.0, 20.0, 20.0, 20.0, 20.0, 20.0];
    (0..n)
        .flat_map(|k| {
            (0..9).map(move |j| {
                let x = k as f64 * PRIMES[j].sqrt();
                centre[j] + (x - x.floor() - 0.5) * SPAN[j]
            })
        })
        .collect()
}

criterion_group!(model, benches);
criterion_main!(model);
