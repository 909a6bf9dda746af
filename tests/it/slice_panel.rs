//! The viewer's cost-slice panel through `egui_kittest`, with no window: it computes a slice
//! in the background and shows it with its read-out and legend, hovering reads a cell,
//! switching an axis recomputes, and a result for an outdated configuration is dropped; in
//! rows between frames (the browser's way) it makes the same slice.

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use flycrane::app::SlicePanel;
use flycrane::cost_slice::{Cell, Coordinate, CostSlice, SliceRequest};
use flycrane::model::Configuration;
use flycrane::scene::builtin;
use flycrane::spaces::FlyCraneSpace;
use std::sync::Arc;
use std::time::{Duration, Instant};

struct Shown {
    panel: SlicePanel,
    space: Arc<FlyCraneSpace>,
    q: Configuration,
}

fn harness() -> Harness<'static, Shown> {
    let scene = builtin::rescue().expect("the built-in scene loads");
    let shown = Shown {
        panel: SlicePanel::default(),
        space: Arc::new(FlyCraneSpace::new(&scene)),
        q: scene.start,
    };
    Harness::builder()
        .with_size(egui::vec2(360.0, 700.0))
        .build_ui_state(|ui, s: &mut Shown| s.panel.ui(ui, &s.space, &s.q), shown)
}

/// Steps the UI until `done` holds (30 s at most).
fn wait_for(h: &mut Harness<'static, Shown>, what: &str, done: impl Fn(&Shown) -> bool) {
    let start = Instant::now();
    loop {
        h.step();
        if done(h.state()) {
            h.step();
            return;
        }
        assert!(
            start.elapsed() < Duration::from_secs(30),
            "waited 30 s for {what}"
        );
        std::thread::sleep(Duration::from_millis(5));
    }
}

fn shows(s: &Shown, axes: [Coordinate; 2]) -> bool {
    !s.panel.is_computing()
        && s.panel
            .slice()
            .is_some_and(|slice| slice.request.axes == axes && slice.centre == s.q)
}

fn own_cost(s: &Shown) -> Cell {
    let v = s.space.validator();
    Cell::Cost(v.crane.evaluate(&s.q).cost(&v.crane))
}

#[test]
fn it_computes_and_shows_a_slice_and_switching_an_axis_recomputes() {
    let mut h = harness();
    let first = [Coordinate::Alpha16, Coordinate::Theta];
    wait_for(&mut h, "the first slice", |s| shows(s, first));
    let slice = h.state().panel.slice().expect("a slice").clone();
    assert_eq!(slice.resolution(), [256, 256]);
    let (c, r) = slice.centre_cell().expect("the start is inside the bounds");
    assert_eq!(slice.cell(c, r), Some(own_cost(h.state())));
    h.get_by_label_contains("256 × 256 cells");
    h.get_by_label_contains("current point: c = ");
    h.get_by_label_contains("cost (log scale)");
    h.get_by_label_contains("infeasible");

    // Hovering the picture (just above the read-out, at its left) reads that cell.
    let read_out = h.get_by_label_contains("current point").rect();
    h.hover_at(egui::pos2(read_out.left() + 10.0, read_out.top() - 20.0));
    h.step();
    h.step();
    h.get_by_label_contains("α16 = ");
    h.get_by_label_contains("θ = ");

    // Choosing σ for the horizontal axis recomputes over σ and θ.
    h.get_by_role_and_label(Role::ComboBox, "horizontal")
        .click();
    h.step();
    h.step();
    h.get_by_role(Role::ListBox).get_by_label("σ").click();
    h.step();
    assert_eq!(
        h.state().panel.axes(),
        [Coordinate::Sigma, Coordinate::Theta]
    );
    let second = [Coordinate::Sigma, Coordinate::Theta];
    wait_for(&mut h, "the slice over σ and θ", |s| shows(s, second));
    let slice = h.state().panel.slice().expect("a slice");
    let (c, r) = slice.centre_cell().expect("inside the bounds");
    assert_eq!(slice.cell(c, r), Some(own_cost(h.state())));
    assert_ne!(slice.ranges[0], [30f64.to_radians(), 80f64.to_radians()]);
}

#[test]
fn picking_the_other_axis_swaps_the_two() {
    let mut h = harness();
    h.get_by_role_and_label(Role::ComboBox, "vertical").click();
    h.step();
    h.step();
    h.get_by_role(Role::ListBox).get_by_label("α16").click();
    h.step();
    assert_eq!(
        h.state().panel.axes(),
        [Coordinate::Theta, Coordinate::Alpha16]
    );
}

#[test]
fn a_slice_for_an_outdated_configuration_is_dropped() {
    let mut h = harness();
    h.step();
    assert!(h.state().panel.is_computing());
    // Move the configuration while the first slice is computed: the first result answers
    // an outdated request and must not be shown; the slice shown is the new configuration's.
    let moved = {
        let mut q = h.state().q;
        q.alpha[0] += 5f64.to_radians();
        q
    };
    h.state_mut().q = moved;
    let axes = [Coordinate::Alpha16, Coordinate::Theta];
    wait_for(&mut h, "the moved configuration's slice", |s| {
        shows(s, axes)
    });
    let panel = &h.state().panel;
    assert_eq!(panel.slice().map(|s| s.centre), Some(moved));
    assert_eq!(panel.dropped_results(), 1);
    assert_eq!(
        panel
            .slice()
            .and_then(|s| s.centre_cell())
            .and_then(|(c, r)| panel.slice()?.cell(c, r)),
        Some(own_cost(h.state()))
    );
}

#[test]
fn in_rows_as_in_the_browser_it_spreads_the_slice_over_frames_and_drops_an_outdated_one() {
    let mut h = harness();
    h.state_mut().panel.set_in_rows(true);
    h.step();
    assert!(h.state().panel.is_computing());
    // An 8 ms budget a frame: 256 rows of statics take more than one frame.
    h.step();
    assert!(
        h.state().panel.is_computing(),
        "the whole slice in two frames"
    );
    let moved = {
        let mut q = h.state().q;
        q.alpha[1] -= 4f64.to_radians();
        q
    };
    h.state_mut().q = moved;
    let axes = [Coordinate::Alpha16, Coordinate::Theta];
    wait_for(&mut h, "the moved configuration's slice", |s| {
        shows(s, axes)
    });
    let s = h.state();
    // The outdated computation was given up at the next frame, not finished.
    assert_eq!(s.panel.dropped_results(), 1);
    let whole =
        CostSlice::compute(s.space.validator(), &moved, SliceRequest::new(axes)).expect("a slice");
    assert_eq!(s.panel.slice(), Some(&whole), "rows make the same slice");
}
