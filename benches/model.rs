//! Criterion benchmarks of the model and the collision world (the README's performance table).
//!
//! - `statics_and_cost`: Eq. 1–8 at one configuration (kinematics, J, J⁻¹, f0, ranges,
//!   thrust, cost) — target ≤ 1 µs median.
//! - `collision/*`: one configuration of the Rescue scene against its obstacles, whose rubble
//!   heap is a 1,152-triangle mesh, with the crane right over the heap (so the mesh's own BVH is
//!   traversed) and in open street — target ≤ 10 µs median.

use criterion::{Criterion, criterion_group, criterion_main};
use flycrane::model::{Configuration, CraneState};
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
}

criterion_group!(model, benches);
criterion_main!(model);
