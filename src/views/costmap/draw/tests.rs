//! Tests of the cost-map frame: the grid and relief, refused maps, the tree's colour scale
//! and the legends.

use super::*;
use crate::spaces::{CostMap, Hill};
use crate::views::TreeSegments;

fn map() -> CostMap {
    CostMap {
        min: [0.0, 0.0],
        max: [20.0, 10.0],
        base: 2.0,
        hills: vec![Hill {
            centre: [10.0, 5.0],
            height: 8.0,
            sigma: 2.0,
        }],
        discs: vec![([4.0, 4.0], 1.0)],
        floor: 0.1,
        ..CostMap::default()
    }
}

#[test]
fn the_grid_follows_the_longer_side_and_the_relief_the_cost() {
    let b = CostMapFrameBuilder::with_cells(&map(), "m", 40).expect("a map");
    assert_eq!(b.field.cells(), [40, 20]);
    assert!(b.has_obstacles());
    let (lo, hi) = b.cost_scale().bounds();
    assert!(
        (lo - 2.0).abs() < 1e-3 && hi > 9.5 && hi <= 10.0 + 1e-9,
        "{lo} {hi}"
    );
    let top = b.surface_point(&[10.0, 5.0]).z;
    let plain = b.surface_point(&[18.0, 1.0]).z;
    assert!((top - RELIEF_FRACTION * 20.0).abs() < 0.05, "{top}");
    assert!(plain.abs() < 0.01, "{plain}");
    assert!(b.tree_point(&[18.0, 1.0])[2] > plain);
    let (vmin, vmax) = b.view_box();
    assert!(vmin.z < 0.0 && vmax.z > top);
}

#[test]
fn bad_maps_are_refused() {
    let mut m = map();
    m.max = [0.0, 10.0];
    assert!(matches!(
        CostMapFrameBuilder::new(&m, "m"),
        Err(CostMapFrameError::Bounds { .. })
    ));
    assert!(matches!(
        CostMapFrameBuilder::with_cells(&map(), "m", 1),
        Err(CostMapFrameError::Cells(1))
    ));
    let mut blocked = map();
    blocked.discs = vec![([10.0, 5.0], 100.0)];
    assert!(matches!(
        CostMapFrameBuilder::with_cells(&blocked, "m", 8),
        Err(CostMapFrameError::NoCost)
    ));
}

#[test]
fn the_tree_uses_the_landscape_scale_and_the_legend_names_the_markers() {
    let b = CostMapFrameBuilder::with_cells(&map(), "valleys", 16).expect("a map");
    let mut tree = TreeSegments::new(3);
    tree.push_edge(
        (b.tree_point(&[1.0, 1.0]), 2.5),
        (b.tree_point(&[2.0, 1.0]), 3.0),
    );
    let content = CostMapContent {
        ends_valid: [true, true],
        camera: b.camera(1.5),
        tree: Some(&tree),
        path: Some(&[[1.0, 1.0], [19.0, 9.0]]),
        start: Some([1.0, 1.0]),
        goal: Some([19.0, 9.0]),
        step: Some(StepMarkers {
            q_rand: [15.0, 2.0],
            q_near: [2.0, 1.0],
            q_new: None,
        }),
        status: Some(vec!["planner trrt".into()]),
        height_px: 720,
    };
    let f = b.frame(&content);
    let s = b.cost_scale();
    assert_eq!(f.tree.value_range, (s.ln_low as f32, s.ln_high as f32));
    assert_ne!(f.tree.value_range, tree.lines(1.0).value_range);
    let overlay = f.overlay.expect("an overlay");
    assert_eq!(overlay.title, "valleys");
    let names: Vec<&str> = overlay.swatches.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(
        names,
        ["path", "start", "goal", "obstacle", "q_rand", "q_near"]
    );
    // The path lies on the surface: every point above the ground under it.
    let path = f.lines.iter().find(|l| l.label == "path").expect("a path");
    assert!(path.segments.len() >= 15, "cut into cell-sized pieces");
    for s in &path.segments {
        let [x, y, z] = s.a.position;
        assert!(z > b.field.height_at(x, y));
    }
    let markers = f.lines.iter().find(|l| l.label == "step markers");
    assert_eq!(markers.map(|l| l.segments.len()), Some(2));
}
