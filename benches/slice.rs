//! Criterion benchmark of the cost slice (`cargo bench --bench slice`): 256×256 cells of the
//! Rescue scene through its start configuration, statics only (the viewer's default; target
//! ≤ 100 ms on two cores) and with collision checks (opt-in), over two angle axes and over
//! the position axes where the obstacles stand.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test or a benchmark: a failure should stop it, naming what failed"
)]

use criterion::{Criterion, criterion_group, criterion_main};
use flycrane::cost_slice::{Coordinate, CostSlice, SliceRequest};
use flycrane::scene;
use flycrane::validity::Validator;
use std::hint::black_box;
use std::path::Path;

fn benches(c: &mut Criterion) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/rescue.toml");
    let scene = scene::load_file(&path).expect("scenes/rescue.toml loads");
    let validator = Validator::new(&scene);
    let mut group = c.benchmark_group("cost_slice_256x256");
    group.sample_size(20);
    for (label, axes) in [
        ("alpha16_theta", [Coordinate::Alpha16, Coordinate::Theta]),
        ("x_y", [Coordinate::X, Coordinate::Y]),
    ] {
        for collisions in [false, true] {
            let request = SliceRequest {
                collisions,
                ..SliceRequest::new(axes)
            };
            let name = format!(
                "{label}/{}",
                if collisions {
                    "with_collisions"
                } else {
                    "statics"
                }
            );
            group.bench_function(name, |b| {
                b.iter(|| {
                    black_box(
                        CostSlice::compute(&validator, black_box(&scene.start), request)
                            .expect("a valid request"),
                    )
                })
            });
        }
    }
    group.finish();
}

criterion_group!(slice, benches);
criterion_main!(slice);
