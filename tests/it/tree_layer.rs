//! The tree's kept layer: a frame that only adds segments draws only them onto the layer,
//! and the picture equals a full redraw by a fresh renderer, after a camera move too; a
//! rewired edge, another colour scale or another camera redraws the layer whole. Needs a
//! graphics adapter (Mesa's lavapipe without a GPU) with 4× MSAA, which the layer needs.

use flycrane::render::tree_layer::LayerStats;
use flycrane::render::{Camera, FrameDesc, Headless, TreeLines, TreeSegment};
use flycrane::scene;
use flycrane::views::flycrane::{FrameBuilder, FrameContent};
use image::RgbaImage;

const SIZE: (u32, u32) = (480, 300);

/// A seeded tangle of segments over Rescue's street, values spread over the scale.
fn tangle(n: usize) -> Vec<TreeSegment> {
    let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut next = || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f32 / (1u64 << 53) as f32
    };
    (0..n)
        .map(|_| {
            let a = [next() * 12.0 - 6.0, next() * 14.0 - 9.0, next() * 4.0];
            let b = [
                a[0] + next() - 0.5,
                a[1] + next() - 0.5,
                a[2] + next() * 0.5,
            ];
            TreeSegment {
                a,
                a_value: next() * 3.0,
                b,
                b_value: next() * 3.0,
            }
        })
        .collect()
}

/// A frame of Rescue with the first `n` segments of `tree` (tree id 7, scale 0..3).
fn frame<'a>(
    builder: &'a FrameBuilder,
    camera: Camera,
    tree: &'a [TreeSegment],
    rewritten: &'a [u32],
) -> FrameDesc<'a> {
    let mut f = builder.frame(&FrameContent {
        ends: None,
        camera,
        crane_at: None,
        tree: None,
        path: None,
        status: Some(vec!["layer test".into()]),
        height_px: SIZE.1,
        gauges: false,
    });
    f.tree = TreeLines {
        id: 7,
        segments: tree,
        rewritten,
        value_range: (0.0, 3.0),
        width_px: 1.5,
        alpha: 1.0,
    };
    f
}

/// Rescue's frame builder and its camera at the test's size.
fn rescue() -> (FrameBuilder, Camera) {
    let path = crate::common::manifest_dir().join("scenes/rescue.toml");
    let scene = scene::load_file(&path).expect("rescue loads");
    let builder = FrameBuilder::new(&scene);
    let camera = builder.camera(SIZE.0 as f32 / SIZE.1 as f32);
    (builder, camera)
}

fn draw(h: &mut Headless, f: &FrameDesc<'_>) -> RgbaImage {
    h.render(f, SIZE.0, SIZE.1).expect("a picture")
}

/// Pixels that differ by more than a rounding between the two pictures.
fn differing(a: &RgbaImage, b: &RgbaImage) -> usize {
    a.pixels()
        .zip(b.pixels())
        .filter(|(p, q)| (0..3).any(|c| p[c].abs_diff(q[c]) > 2))
        .count()
}

#[test]
fn growing_draws_only_new_segments_and_equals_a_full_redraw() {
    let Some(mut h) = crate::common::gpu_or_skip() else {
        return;
    };
    let (builder, camera) = rescue();
    let tree = tangle(30_000);
    if h.renderer.samples() < 2 {
        eprintln!("skipped: no MSAA, so no layer");
        return;
    }
    let start = h.renderer.layer_stats();
    draw(&mut h, &frame(&builder, camera, &tree[..10_000], &[]));
    let mut moved = camera;
    moved.orbit(0.4, 0.1);
    draw(&mut h, &frame(&builder, moved, &tree[..20_000], &[]));
    draw(&mut h, &frame(&builder, camera, &tree[..25_000], &[]));
    let grown = draw(&mut h, &frame(&builder, camera, &tree, &[]));
    let again = draw(&mut h, &frame(&builder, camera, &tree, &[]));
    let s = h.renderer.layer_stats();
    let counts = LayerStats {
        whole: s.whole - start.whole,
        appended: s.appended - start.appended,
        reused: s.reused - start.reused,
        reduced: s.reduced - start.reduced,
    };
    assert_eq!(
        counts,
        LayerStats {
            whole: 3,
            appended: 1,
            reused: 1,
            reduced: 0,
        },
        "the first frame, the camera move and the move back draw it whole; then one append and one reuse"
    );
    let mut fresh = Headless::new().expect("an adapter");
    let full = draw(&mut fresh, &frame(&builder, camera, &tree, &[]));
    assert_eq!(
        differing(&grown, &full),
        0,
        "the layer differs from a full redraw"
    );
    assert_eq!(differing(&again, &full), 0);
    // A rewired edge redraws the layer whole.
    let mut rewired = tree.clone();
    rewired[5].b = [0.0, 0.0, 3.0];
    draw(&mut h, &frame(&builder, camera, &rewired, &[5]));
    assert_eq!(h.renderer.layer_stats().whole, s.whole + 1);
}

#[test]
fn a_moving_camera_draws_the_newest_segments_and_a_still_one_all() {
    let Some(mut h) = crate::common::gpu_or_skip() else {
        return;
    };
    let (builder, camera) = rescue();
    let tree = tangle(20_000);
    if h.renderer.samples() < 2 {
        eprintln!("skipped: no MSAA, so no layer");
        return;
    }
    h.renderer.set_level_of_detail(Some(2_000));
    let full_at_rest = draw(&mut h, &frame(&builder, camera, &tree, &[]));
    let mut moved = camera;
    moved.orbit(0.3, 0.0);
    let moving = draw(&mut h, &frame(&builder, moved, &tree, &[]));
    let stopped = draw(&mut h, &frame(&builder, moved, &tree, &[]));
    assert_eq!(
        h.renderer.layer_stats().reduced,
        1,
        "the moving frame was not reduced"
    );
    let mut fresh = Headless::new().expect("an adapter");
    let full = draw(&mut fresh, &frame(&builder, moved, &tree, &[]));
    assert!(
        differing(&moving, &full) > 1000,
        "the moving frame drew the whole tree"
    );
    assert_eq!(
        differing(&stopped, &full),
        0,
        "the still camera's frame is not whole"
    );
    assert_ne!(full_at_rest, stopped, "the camera did not move");
}
