//! A 2-D cost map drawn as a landscape, as a user sees it: a small map (a valley, a hill, one
//! disc obstacle) planned on with the library's own RRT and T-RRT, rendered headless; the
//! pixels where the camera projects the hill's top, the valley's floor, the obstacle, the path
//! and the step markers must show what they should, and two frames joined side by side must
//! each be the picture it would be alone. Needs a Vulkan or GL adapter: on a machine without a
//! GPU, Mesa's lavapipe (`apt-get install mesa-vulkan-drivers libvulkan1`).
//!
//! The pictures are written under `target/render-tests/` for a look.

use crate::common;

use common::manifest_dir;
use flycrane::planner::{Algorithm, Params, Space, TreePlanner};
use flycrane::render::colormap::{srgb_to_linear, viridis};
use flycrane::render::compare::render_side_by_side;
use flycrane::render::palette::PATH;
use flycrane::render::{FrameDesc, Headless};
use flycrane::spaces::{CostMap, Hill};
use flycrane::views::TreeSegments;
use flycrane::views::costmap::draw::{
    CostMapContent, CostMapFrameBuilder, OBSTACLE, Q_NEAR, Q_NEW, Q_RAND, StepMarkers,
};
use image::{Rgba, RgbaImage};
use std::path::PathBuf;

/// Every tolerance of the pixel checks, in one place.
mod tolerance {
    /// A colour "is" an expected one when every channel is within this (0..255).
    pub const SAME_COLOR: i32 = 45;
    /// Grey: the channels differ by at most this.
    pub const GREY_SPREAD: i32 = 14;
    /// How far from a projected point its mark may be found, pixels.
    pub const SEARCH_PX: i32 = 2;
    /// The colormap position that counts as its high end (hill) / low end (valley).
    pub const COLORMAP_END: f32 = 0.15;
    /// Two renders of one frame may differ this much per channel, on average.
    pub const MEAN_CHANNEL: f64 = 1.0;
}

const HILL_TOP: [f64; 2] = [5.2, 5.8];
const VALLEY_FLOOR: [f64; 2] = [4.2, 2.2];
const DISC: ([f64; 2], f64) = ([7.6, 3.4], 0.8);
const START: [f64; 2] = [1.0, 5.0];
const GOAL: [f64; 2] = [9.0, 5.5];
const SIZE: (u32, u32) = (640, 480);
/// The step markers' places: a node near the first, the sample at the second.
const STEP_NEAR: [f64; 2] = [2.5, 3.5];
const STEP_RAND: [f64; 2] = [6.0, 1.0];

/// A 10 × 10 plain with a hill between start and goal, a valley in front of it (low y) and
/// a disc near the goal.
fn map() -> CostMap {
    CostMap {
        min: [0.0, 0.0],
        max: [10.0, 10.0],
        base: 2.0,
        hills: vec![
            Hill {
                centre: HILL_TOP,
                height: 18.0,
                sigma: 1.5,
            },
            Hill {
                centre: VALLEY_FLOOR,
                height: -1.7,
                sigma: 1.6,
            },
        ],
        discs: vec![DISC],
        floor: 0.2,
        ..CostMap::default()
    }
}

/// Another renderer, once [`common::gpu_or_skip`] has found an adapter.
fn headless() -> Headless {
    Headless::new().expect("the adapter found before")
}

fn output_dir() -> PathBuf {
    let dir = manifest_dir().join("target/render-tests");
    std::fs::create_dir_all(&dir).expect("target/render-tests can be made");
    dir
}

fn save(name: &str, img: &RgbaImage) {
    let path = output_dir().join(name);
    img.save(&path)
        .unwrap_or_else(|e| panic!("{} can be written: {e}", path.display()));
}

/// A plan: the tree drawn on the landscape, the path, the planner's last step.
struct Plan {
    tree: TreeSegments,
    /// The planner's node count.
    nodes: usize,
    path: Vec<[f64; 2]>,
    step: StepMarkers,
}

fn plan(builder: &CostMapFrameBuilder, algorithm: Algorithm, tree_id: u64) -> Plan {
    let params = Params {
        bidirectional: false,
        step: 0.35,
        edge_resolution: 0.05,
        ..Params::default()
    };
    let mut planner =
        TreePlanner::new(map(), START, GOAL, (algorithm, params), 4).expect("a valid start");
    while !planner.is_solved() {
        planner.step();
        assert!(
            planner.expansions() < 100_000,
            "{algorithm:?} does not solve the map"
        );
    }
    let mut tree = TreeSegments::new(tree_id);
    builder.extend_tree(&mut tree, planner.trees());
    let path = planner.path().expect("solved");
    // A step as the teaching mode shows it: a node, its parent and a sample beyond, all on
    // the near side of the hill (markers behind it would be hidden, as anything there is).
    let space = planner.space();
    let t = planner.tree();
    let node = t
        .nodes()
        .iter()
        .filter(|n| n.parent.is_some())
        .min_by(|a, b| {
            let d = |q: &[f64; 2]| space.distance(q, &STEP_NEAR);
            d(&a.state).total_cmp(&d(&b.state))
        })
        .expect("a tree of more than its root");
    let parent = t.node(node.parent.expect("not the root"));
    Plan {
        tree,
        nodes: planner.nodes(),
        path,
        step: StepMarkers {
            q_rand: STEP_RAND,
            q_near: parent.state,
            q_new: Some(node.state),
        },
    }
}

fn content<'a>(builder: &CostMapFrameBuilder, plan: Option<&'a Plan>) -> CostMapContent<'a> {
    CostMapContent {
        ends_valid: [true, true],
        camera: builder.camera(SIZE.0 as f32 / SIZE.1 as f32),
        tree: plan.map(|p| &p.tree),
        path: plan.map(|p| p.path.as_slice()),
        start: Some(START),
        goal: Some(GOAL),
        step: plan.map(|p| p.step),
        status: None,
        height_px: SIZE.1,
    }
}

fn close_to(p: Rgba<u8>, c: [u8; 3]) -> bool {
    (0..3).all(|k| (i32::from(p[k]) - i32::from(c[k])).abs() <= tolerance::SAME_COLOR)
}

fn pixel_at(img: &RgbaImage, at: [f32; 2]) -> Rgba<u8> {
    let x = (at[0].floor().max(0.0) as u32).min(img.width() - 1);
    let y = (at[1].floor().max(0.0) as u32).min(img.height() - 1);
    *img.get_pixel(x, y)
}

/// Whether some pixel within [`tolerance::SEARCH_PX`] of `at` satisfies `test`.
fn near(img: &RgbaImage, at: [f32; 2], test: impl Fn(Rgba<u8>) -> bool) -> bool {
    let r = tolerance::SEARCH_PX;
    (-r..=r)
        .any(|dy| (-r..=r).any(|dx| test(pixel_at(img, [at[0] + dx as f32, at[1] + dy as f32]))))
}

/// Where along viridis (0..1) a lit pixel's colour lies: the position whose colour has the
/// nearest chromaticity (linear channels over their sum), so shading does not matter.
fn colormap_position(p: Rgba<u8>) -> f32 {
    let chroma = |c: [f32; 3]| {
        let l = c.map(srgb_to_linear);
        let sum = (l[0] + l[1] + l[2]).max(1e-6);
        l.map(|x| x / sum)
    };
    let pixel = chroma([p[0], p[1], p[2]].map(|v| f32::from(v) / 255.0));
    let steps = 200;
    (0..=steps)
        .map(|k| k as f32 / steps as f32)
        .min_by(|a, b| {
            let d = |t: f32| {
                let c = chroma(viridis(t));
                (0..3).map(|k| (c[k] - pixel[k]).powi(2)).sum::<f32>()
            };
            d(*a).total_cmp(&d(*b))
        })
        .unwrap_or(0.5)
}

fn project(frame: &FrameDesc<'_>, world: glam::Vec3) -> [f32; 2] {
    frame
        .camera
        .project(world, SIZE.0, SIZE.1)
        .expect("in front of the eye")
}

#[test]
fn the_landscape_is_coloured_by_cost_and_the_obstacle_is_grey() {
    let Some(mut headless) = common::gpu_or_skip() else {
        return;
    };
    let builder = CostMapFrameBuilder::new(&map(), "valley and hill").expect("a map");
    assert!(builder.has_obstacles());
    let c = content(&builder, None);
    let frame = builder.frame(&c);
    let img = headless.render(&frame, SIZE.0, SIZE.1).expect("a picture");
    save("costmap_landscape.png", &img);

    let top = pixel_at(&img, project(&frame, builder.surface_point(&HILL_TOP)));
    let t_top = colormap_position(top);
    assert!(
        t_top >= 1.0 - tolerance::COLORMAP_END,
        "the hill's top {top:?} is at {t_top} along the colormap, not its high end"
    );
    let valley = pixel_at(&img, project(&frame, builder.surface_point(&VALLEY_FLOOR)));
    let t_valley = colormap_position(valley);
    assert!(
        t_valley <= tolerance::COLORMAP_END,
        "the valley's floor {valley:?} is at {t_valley} along the colormap, not its low end"
    );
    // Between them, on the hill's flank, a colour between.
    let flank = [
        0.5 * (HILL_TOP[0] + VALLEY_FLOOR[0]),
        0.5 * (HILL_TOP[1] + VALLEY_FLOOR[1]),
    ];
    let t_flank = colormap_position(pixel_at(
        &img,
        project(&frame, builder.surface_point(&flank)),
    ));
    assert!(
        t_valley < t_flank && t_flank < t_top,
        "{t_valley} {t_flank} {t_top}"
    );

    // The obstacle: the disc's centre and points around it are dark grey (the wall).
    let (centre, radius) = DISC;
    for (dx, dy) in [(0.0, 0.0), (0.5, 0.0), (-0.5, 0.0), (0.0, 0.5), (0.0, -0.5)] {
        let p = [centre[0] + dx * radius, centre[1] + dy * radius];
        let px = pixel_at(&img, project(&frame, builder.surface_point(&p)));
        let spread = (0..3).map(|k| i32::from(px[k])).max().unwrap_or(0)
            - (0..3).map(|k| i32::from(px[k])).min().unwrap_or(0);
        assert!(
            spread <= tolerance::GREY_SPREAD && i32::from(px[1]) <= i32::from(OBSTACLE[1]) + 50,
            "the obstacle at {p:?} is drawn {px:?}, not dark grey"
        );
    }
    // Outside the disc the ground is coloured, not grey.
    let outside = [centre[0] - 2.0 * radius, centre[1]];
    let px = pixel_at(&img, project(&frame, builder.surface_point(&outside)));
    let spread = (0..3).map(|k| i32::from(px[k])).max().unwrap_or(0)
        - (0..3).map(|k| i32::from(px[k])).min().unwrap_or(0);
    assert!(
        spread > tolerance::GREY_SPREAD,
        "beside the obstacle: {px:?}"
    );
}

#[test]
fn the_tree_path_and_step_markers_are_drawn_where_the_camera_projects_them() {
    let Some(mut h) = common::gpu_or_skip() else {
        return;
    };
    let builder = CostMapFrameBuilder::new(&map(), "T-RRT on a valley and a hill").expect("a map");
    let plan = plan(&builder, Algorithm::Trrt, 1);
    assert!(plan.tree.segments().len() > 20, "a tree of some size");
    let mut c = content(&builder, Some(&plan));
    c.status = Some(vec![
        "planner trrt, seed 4".into(),
        format!("N {}", plan.tree.segments().len() + 1),
    ]);
    let frame = builder.frame(&c);
    let img = h.render(&frame, SIZE.0, SIZE.1).expect("a picture");
    save("costmap_trrt.png", &img);
    let bare = h
        .render(&builder.frame(&content(&builder, None)), SIZE.0, SIZE.1)
        .expect("a picture");

    // The path: most of its nodes show the path's colour (a hill may hide a few), where the
    // bare landscape does not.
    let on_path = |img: &RgbaImage, q: &[f64; 2]| {
        near(img, project(&frame, builder.surface_point(q)), |p| {
            close_to(p, PATH)
        })
    };
    let inner = &plan.path[1..plan.path.len() - 1];
    let shown = inner.iter().filter(|q| on_path(&img, q)).count();
    assert!(
        shown * 10 >= inner.len() * 7,
        "only {shown} of {} path nodes are drawn in the path's colour",
        inner.len()
    );
    let in_bare = inner.iter().filter(|q| on_path(&bare, q)).count();
    assert!(
        in_bare * 10 < inner.len(),
        "the bare landscape has the path's colour"
    );

    // The step markers: each its own colour at its projected centre.
    let step = plan.step;
    let q_new = step.q_new.expect("a new node");
    for (q, colour, name) in [
        (step.q_rand, Q_RAND, "q_rand"),
        (step.q_near, Q_NEAR, "q_near"),
        (q_new, Q_NEW, "q_new"),
    ] {
        let at = project(&frame, builder.marker_point(&q));
        let px = pixel_at(&img, at);
        assert!(
            close_to(px, colour),
            "{name} at {at:?} is {px:?}, not {colour:?}"
        );
        assert!(
            !close_to(pixel_at(&bare, at), colour),
            "{name}: the bare picture has it"
        );
    }

    // The tree: where its edges are, the picture differs from the bare landscape.
    let differs = plan
        .tree
        .segments()
        .iter()
        .take(200)
        .filter(|s| {
            let mid = glam::Vec3::from(s.a).lerp(glam::Vec3::from(s.b), 0.5);
            let at = project(&frame, mid);
            pixel_at(&img, at) != pixel_at(&bare, at)
        })
        .count();
    assert!(
        differs >= 100,
        "only {differs} of 200 tree edges changed the picture"
    );
}

#[test]
fn side_by_side_is_twice_as_wide_and_each_half_is_its_frame_alone() {
    let Some(mut headless) = common::gpu_or_skip() else {
        return;
    };
    let builder = CostMapFrameBuilder::new(&map(), "valley and hill").expect("a map");
    // Both trees share an id: the comparison must not mix them.
    let rrt = plan(&builder, Algorithm::Rrt, 7);
    let trrt = plan(&builder, Algorithm::Trrt, 7);
    let status = |name: &str| Some(vec![format!("planner {name}, seed 4")]);
    let mut left = content(&builder, Some(&rrt));
    left.status = status("rrt");
    let mut right = content(&builder, Some(&trrt));
    right.status = status("trrt");
    let (left, right) = (builder.frame(&left), builder.frame(&right));
    let (w, h) = SIZE;
    let joined = render_side_by_side(&mut headless, &left, &right, w, h).expect("a picture");
    save("costmap_side_by_side.png", &joined);
    assert_eq!(joined.dimensions(), (2 * w, h));

    let half = |x0: u32| image::imageops::crop_imm(&joined, x0, 0, w, h).to_image();
    for (k, (frame, x0)) in [(&left, 0), (&right, w)].into_iter().enumerate() {
        let alone = self::headless().render(frame, w, h).expect("a picture");
        let part = half(x0);
        let first = part.get_pixel(0, 0);
        assert!(part.pixels().any(|p| p != first), "half {k} is blank");
        let total: u64 = part
            .pixels()
            .zip(alone.pixels())
            .map(|(a, b)| (0..3).map(|c| u64::from(a[c].abs_diff(b[c]))).sum::<u64>())
            .sum();
        let mean = total as f64 / f64::from(w * h * 3);
        assert!(
            mean <= tolerance::MEAN_CHANNEL,
            "half {k} differs from its frame rendered alone (mean {mean:.2})"
        );
    }
    assert_ne!(half(0), half(w), "the two plans look the same");
}

#[test]
fn the_tree_and_the_landscape_share_one_colour_scale() {
    let builder = CostMapFrameBuilder::new(&map(), "m").expect("a map");
    let plan = plan(&builder, Algorithm::Rrt, 2);
    let frame = builder.frame(&content(&builder, Some(&plan)));
    let scale = builder.cost_scale();
    assert_eq!(
        frame.tree.value_range,
        (scale.ln_low as f32, scale.ln_high as f32)
    );
    // One segment per node but the root, each end just above the surface at its (x, y).
    assert_eq!(plan.tree.segments().len() + 1, plan.nodes);
    for s in plan.tree.segments() {
        for [x, y, z] in [s.a, s.b] {
            let ground = builder.surface_point(&[f64::from(x), f64::from(y)]).z;
            assert!(z > ground && z < ground + 0.1, "{z} over ground {ground}");
        }
    }
    // Every node's cost lies within the landscape's range (up to the grid's sampling).
    let (lo, hi) = scale.bounds();
    for s in plan.tree.segments() {
        for v in [s.a_value, s.b_value] {
            let cost = f64::from(v).exp();
            assert!(
                cost >= lo * 0.999 && cost <= hi * 1.05,
                "{cost} outside {lo}..{hi}"
            );
        }
    }
}
