//! The renderer's costs (`cargo bench --bench render`), on whatever adapter wgpu picks (on a
//! machine without a GPU, lavapipe): a headless 1280×720 frame of the Rescue scene with a
//! 50,000-edge tree, the crane, the ghosts, a path and the overlay, read back to an image —
//! with the tree already on the GPU (what every frame of a growing tree costs) and with the
//! whole tree uploaded first (a new tree); and appending 1,000 nodes to the tree's buffer
//! (one `write_buffer`, submitted and waited for); and a 1280×720 frame of a 2-D cost map's
//! landscape (a 192-cell grid, contours, walls) with a 20,000-edge tree on it, a path, the
//! step markers and the overlay.

#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a test or a benchmark: a failure should stop it, naming what failed"
)]

use criterion::{Criterion, criterion_group, criterion_main};
use flycrane::render::lines::TreeBuffer;
use flycrane::render::{Headless, TreeLines, TreeSegment};
use flycrane::spaces::{CostMap, Hill};
use flycrane::views::TreeSegments;
use flycrane::views::costmap::{CostMapContent, CostMapFrameBuilder, StepMarkers};
use flycrane::views::flycrane::{FrameBuilder, FrameContent};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::hint::black_box;

/// `n` random edges inside the Rescue scene's bounds, with log-costs between 0 and 5.
fn random_tree(n: usize) -> Vec<TreeSegment> {
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let point = |rng: &mut ChaCha8Rng| {
        [
            rng.random_range(-6.0..6.0),
            rng.random_range(-7.0..4.0),
            rng.random_range(0.7..8.0),
        ]
    };
    (0..n)
        .map(|_| {
            let a = point(&mut rng);
            let b = a.map(|x: f32| x + rng.random_range(-0.3..0.3));
            TreeSegment {
                a,
                a_value: rng.random_range(0.0..5.0),
                b,
                b_value: rng.random_range(0.0..5.0),
            }
        })
        .collect()
}

fn frame(c: &mut Criterion) {
    let mut headless = match Headless::new() {
        Ok(h) => h,
        Err(e) => {
            eprintln!("render bench skipped: {e}");
            return;
        }
    };
    eprintln!("adapter: {}", headless.gpu.describe());
    let scene = flycrane::scene::builtin::rescue().expect("the built-in scene");
    let builder = FrameBuilder::new(&scene);
    let tree = random_tree(50_000);
    let (w, h) = (1280, 720);
    let path = [scene.start, scene.goal];
    let content = FrameContent {
        ends: None,
        camera: builder.camera(w as f32 / h as f32),
        crane_at: Some(scene.start),
        tree: None,
        path: Some(&path),
        status: Some(vec![
            "planner trrt, seed 1".into(),
            "N 50001  X 250000".into(),
        ]),
        height_px: h,
        gauges: false,
    };
    let mut group = c.benchmark_group("render");
    group.sample_size(10);
    let mut id = 0;
    let with_tree = |id: u64| {
        let mut f = builder.frame(&content);
        f.tree = TreeLines {
            id,
            segments: &tree,
            rewritten: &[],
            value_range: (0.0, 5.0),
            width_px: 1.5,
            alpha: 1.0,
        };
        f
    };
    group.bench_function("frame_1280x720_50k_edges", |b| {
        let f = with_tree(0);
        b.iter(|| black_box(headless.render(&f, w, h).expect("a picture")))
    });
    group.bench_function("frame_1280x720_50k_edges_uploaded", |b| {
        b.iter(|| {
            id += 1;
            let f = with_tree(id);
            black_box(headless.render(&f, w, h).expect("a picture"))
        })
    });
    big_trees(&mut group, &mut headless, &builder, &content);
    let gpu = &headless.gpu;
    let mut buffer = TreeBuffer::new(&gpu.device, 1 << 20);
    let batch = random_tree(1_000);
    group.bench_function("append_1000_nodes", |b| {
        b.iter(|| {
            if buffer.len() + 1_000 > buffer.capacity() {
                buffer.clear();
            }
            buffer.append(&gpu.device, &gpu.queue, &batch);
            gpu.queue.submit([]);
            let _ = gpu.device.poll(wgpu::PollType::wait_indefinitely());
        })
    });
    group.finish();
}

/// The tree's layer with trees of Rescue's size and of a million edges: a still camera
/// (the layer reused: a stopped planner's frame), and an orbiting one with the window's
/// level of detail on a software renderer (the newest 50,000 edges) and without it.
fn big_trees(
    group: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    headless: &mut Headless,
    builder: &FrameBuilder,
    content: &FrameContent<'_>,
) {
    let (w, h) = (1280, 720);
    for (label, n) in [("602", 602), ("50k", 50_000), ("1m", 1_000_000)] {
        let tree = random_tree(n);
        let mut f = builder.frame(content);
        f.tree = TreeLines {
            id: 1_000 + n as u64,
            segments: &tree,
            rewritten: &[],
            value_range: (0.0, 5.0),
            width_px: 1.5,
            alpha: 1.0,
        };
        group.bench_function(format!("frame_1280x720_{label}_edges_still"), |b| {
            b.iter(|| black_box(headless.render(&f, w, h).expect("a picture")))
        });
        if n < 1_000_000 {
            continue;
        }
        for (lod, budget) in [("lod_50k", Some(50_000)), ("full", None)] {
            headless.renderer.set_level_of_detail(budget);
            group.bench_function(format!("frame_1280x720_1m_edges_orbit_{lod}"), |b| {
                b.iter(|| {
                    f.camera.orbit(0.01, 0.0);
                    black_box(headless.render(&f, w, h).expect("a picture"))
                })
            });
        }
        headless.renderer.set_level_of_detail(None);
    }
}

/// A 10 × 10 map: a hill, a valley, a disc.
fn cost_map() -> CostMap {
    CostMap {
        min: [0.0, 0.0],
        max: [10.0, 10.0],
        base: 2.0,
        hills: vec![
            Hill {
                centre: [5.2, 5.8],
                height: 18.0,
                sigma: 1.5,
            },
            Hill {
                centre: [4.2, 2.2],
                height: -1.7,
                sigma: 1.6,
            },
        ],
        discs: vec![([7.6, 3.4], 0.8)],
        floor: 0.2,
        ..CostMap::default()
    }
}

fn costmap_frame(c: &mut Criterion) {
    let mut headless = match Headless::new() {
        Ok(h) => h,
        Err(e) => {
            eprintln!("render bench skipped: {e}");
            return;
        }
    };
    let map = cost_map();
    let builder = CostMapFrameBuilder::new(&map, "bench").expect("a drawable map");
    let mut rng = ChaCha8Rng::seed_from_u64(6);
    let mut tree = TreeSegments::new(1);
    for _ in 0..20_000 {
        let a = [rng.random_range(0.0..10.0), rng.random_range(0.0..10.0)];
        let b = [
            a[0] + rng.random_range(-0.3..0.3),
            a[1] + rng.random_range(-0.3..0.3),
        ];
        let cost = |p: &[f64; 2]| map.height(p);
        tree.push_edge(
            (builder.tree_point(&a), cost(&a)),
            (builder.tree_point(&b), cost(&b)),
        );
    }
    let (w, h) = (1280, 720);
    let path = [[1.0, 5.0], [4.2, 2.2], [9.0, 5.5]];
    let content = CostMapContent {
        ends_valid: [true, true],
        camera: builder.camera(w as f32 / h as f32),
        tree: Some(&tree),
        path: Some(&path),
        start: Some(path[0]),
        goal: Some(path[2]),
        step: Some(StepMarkers {
            q_rand: [6.0, 1.0],
            q_near: [2.5, 3.5],
            q_new: Some([2.8, 3.3]),
        }),
        status: Some(vec!["planner trrt, seed 1".into(), "N 20001".into()]),
        height_px: h,
    };
    let frame = builder.frame(&content);
    let mut group = c.benchmark_group("render");
    group.sample_size(10);
    group.bench_function("costmap_frame_1280x720_20k_edges", |b| {
        b.iter(|| black_box(headless.render(&frame, w, h).expect("a picture")))
    });
    group.finish();
}

criterion_group!(benches, frame, costmap_frame);
criterion_main!(benches);
