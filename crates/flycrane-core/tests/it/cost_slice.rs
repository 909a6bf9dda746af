//! Cost slices of the FlyCrane: through a configuration found on the feasibility boundary by
//! bisection with the real model, a slice shows feasible and infeasible cells; its cells are
//! the model's cost at the configurations they stand for (recomputed here from the grid's
//! definition, not from the slice's own helpers); the configuration's own cell is its cost;
//! collisions are a separate, opt-in class.

use flycrane_core::cost_slice::{
    Cell, Coordinate, CostSlice, Infeasible, SliceError, SliceRequest,
};
use flycrane_core::model::{Configuration, Violation, feasibility};
use flycrane_core::scene::{Scene, builtin};
use flycrane_core::validity::Validator;

fn rescue() -> (Scene, Validator) {
    let scene = builtin::rescue().expect("the built-in scene loads");
    let validator = Validator::new(&scene);
    (scene, validator)
}

fn statics_cost(v: &Validator, q: &Configuration) -> f64 {
    v.crane.evaluate(q).cost(&v.crane)
}

/// A configuration on the feasibility boundary along `axis`: from the feasible `q`, the first
/// infeasible value on a scan of the axis's range (toward its top, else its bottom), then 60
/// bisections. Returns the last feasible configuration, the first infeasible one and the
/// direction (+1 toward the top).
fn boundary(
    v: &Validator,
    q: &Configuration,
    axis: Coordinate,
) -> (Configuration, Configuration, i32) {
    let at = |x: f64| {
        let mut c = *q;
        axis.set(&mut c, x);
        c
    };
    let start = axis.get(q);
    assert!(statics_cost(v, q).is_finite(), "the start is feasible");
    let [lo, hi] = axis.range(&v.bounds);
    for (end, direction) in [(hi, 1), (lo, -1)] {
        let Some(mut bad) = (1..=400)
            .map(|k| start + (end - start) * k as f64 / 400.0)
            .find(|&x| !statics_cost(v, &at(x)).is_finite())
        else {
            continue;
        };
        let mut good = start;
        for _ in 0..60 {
            let mid = 0.5 * (good + bad);
            if statics_cost(v, &at(mid)).is_finite() {
                good = mid;
            } else {
                bad = mid;
            }
        }
        return (at(good), at(bad), direction);
    }
    panic!(
        "{} never leaves the feasible set in its range",
        axis.label()
    )
}

/// The value cell `i` of `n` along `[lo, hi]` stands for, by the documented rule.
fn cell_centre([lo, hi]: [f64; 2], n: usize, i: usize) -> f64 {
    lo + (i as f64 + 0.5) * (hi - lo) / n as f64
}

/// The violation of the model that matches a slice's reason.
fn model_agrees(reason: Infeasible, violations: &[Violation]) -> bool {
    violations.iter().any(|v| match (reason, v) {
        (Infeasible::Singular, Violation::SingularJacobian { .. }) => true,
        (Infeasible::Slack { cable }, Violation::TensionLow { cable: c, .. }) => {
            cable as usize == *c
        }
        (Infeasible::Overload { cable }, Violation::TensionHigh { cable: c, .. }) => {
            cable as usize == *c
        }
        (Infeasible::Thrust { robot }, Violation::Thrust { robot: r, .. }) => robot as usize == *r,
        _ => false,
    })
}

#[test]
fn a_slice_through_a_boundary_configuration_is_the_models_cost_cell_by_cell() {
    let (scene, v) = rescue();
    let (q, outside, direction) = boundary(&v, &scene.start, Coordinate::Alpha16);
    let first = feasibility::violations(&v.crane, &v.crane.evaluate(&outside));
    assert!(!first.is_empty(), "just past the boundary something fails");
    let axes = [Coordinate::Alpha16, Coordinate::Theta];
    let (nx, ny) = (64, 48);
    let slice = CostSlice::compute(
        &v,
        &q,
        SliceRequest {
            axes,
            resolution: [nx, ny],
            collisions: false,
        },
    )
    .expect("a valid request");
    assert_eq!(slice.cells.len(), nx * ny);
    let feasible = slice.cells.iter().filter(|c| c.cost().is_some()).count();
    assert!(
        feasible > 0 && feasible < nx * ny,
        "{feasible} of {}",
        nx * ny
    );

    // The configuration's own cell is its cost, exactly.
    let (ci, cj) = slice.centre_cell().expect("q lies inside the bounds");
    assert_eq!(slice.cell(ci, cj), Some(Cell::Cost(statics_cost(&v, &q))));
    // Along α16, the cell past the boundary is infeasible for the reason the model gives.
    let past_i = ci
        .checked_add_signed(direction as isize)
        .expect("a cell past the boundary");
    let past = slice.cell(past_i, cj).expect("a cell past the boundary");
    let Cell::Infeasible(reason) = past else {
        panic!("the cell past the boundary is {past:?}")
    };
    let mut beyond = q;
    Coordinate::Alpha16.set(&mut beyond, cell_centre(slice.ranges[0], nx, past_i));
    let violations = feasibility::violations(&v.crane, &v.crane.evaluate(&beyond));
    assert!(
        model_agrees(reason, &violations),
        "{reason:?} vs {violations:?}"
    );

    // Sampled cells away from q's row and column: the model's cost at the cell's centre.
    let ranges = [axes[0].range(&v.bounds), axes[1].range(&v.bounds)];
    assert_eq!(slice.ranges, ranges);
    let mut checked = [0usize; 2];
    for (i, j) in (0..nx)
        .step_by(7)
        .flat_map(|i| (0..ny).step_by(5).map(move |j| (i, j)))
    {
        if i == ci || j == cj {
            continue;
        }
        let mut c = q;
        axes[0].set(&mut c, cell_centre(ranges[0], nx, i));
        axes[1].set(&mut c, cell_centre(ranges[1], ny, j));
        let eval = v.crane.evaluate(&c);
        let expected = eval.cost(&v.crane);
        match slice.cell(i, j).expect("inside the grid") {
            Cell::Cost(cost) => {
                assert_eq!(cost, expected, "cell ({i}, {j})");
                checked[0] += 1;
            }
            Cell::Infeasible(reason) => {
                assert!(
                    expected.is_infinite(),
                    "cell ({i}, {j}) has cost {expected}"
                );
                let violations = feasibility::violations(&v.crane, &eval);
                assert!(
                    model_agrees(reason, &violations),
                    "{reason:?} vs {violations:?}"
                );
                checked[1] += 1;
            }
            Cell::Collision => panic!("collisions were not asked for"),
        }
    }
    assert!(checked[0] > 0 && checked[1] > 0, "{checked:?}");
    // q's row and column are exact cuts through q.
    assert_eq!(slice.value(0, ci), Coordinate::Alpha16.get(&q));
    assert_eq!(slice.value(1, cj), Coordinate::Theta.get(&q));
    let mut on_row = q;
    axes[0].set(&mut on_row, cell_centre(ranges[0], nx, 3));
    assert_eq!(
        slice.cell(3, cj).and_then(Cell::cost),
        Some(statics_cost(&v, &on_row)).filter(|c| c.is_finite())
    );
}

#[test]
fn the_default_slice_is_256_by_256_and_its_colour_scale_spans_its_costs() {
    let (scene, v) = rescue();
    let slice = CostSlice::compute(
        &v,
        &scene.start,
        SliceRequest::new([Coordinate::Alpha23, Coordinate::Alpha45]),
    )
    .expect("a valid request");
    assert_eq!(slice.resolution(), [256, 256]);
    let (lo, hi) = slice
        .cost_bounds()
        .expect("the start's own cell is feasible");
    let costs: Vec<f64> = slice.cells.iter().filter_map(|c| c.cost()).collect();
    assert!(costs.iter().all(|&c| c >= lo && c <= hi && c > 0.0));
    assert!(costs.contains(&lo) && costs.contains(&hi));
    assert!(lo < hi);
    let fraction = slice.feasible_fraction();
    assert_eq!(fraction, costs.len() as f64 / 65536.0);
}

#[test]
fn collisions_are_a_separate_class_only_when_asked_for() {
    // Over x and y at the start's height, the Rescue scene's obstacles stand in the way.
    let (scene, v) = rescue();
    let axes = [Coordinate::X, Coordinate::Y];
    let request = SliceRequest {
        axes,
        resolution: [48, 48],
        collisions: false,
    };
    let statics = CostSlice::compute(&v, &scene.start, request).unwrap();
    let full = CostSlice::compute(
        &v,
        &scene.start,
        SliceRequest {
            collisions: true,
            ..request
        },
    )
    .unwrap();
    assert!(!statics.cells.contains(&Cell::Collision));
    let mut collisions = 0;
    for (k, (a, b)) in statics.cells.iter().zip(&full.cells).enumerate() {
        match b {
            Cell::Collision => {
                collisions += 1;
                assert!(a.cost().is_some(), "cell {k}: statics said {a:?}");
                let q = full.configuration(k % 48, k / 48);
                assert!(!v.is_valid(&q));
            }
            other => assert_eq!(a, other, "cell {k}"),
        }
    }
    assert!(collisions > 0, "no obstacle met on the x–y slice");
}

#[test]
fn bad_requests_are_errors_not_panics() {
    let (scene, v) = rescue();
    let same = SliceRequest::new([Coordinate::Z, Coordinate::Z]);
    assert_eq!(
        CostSlice::compute(&v, &scene.start, same),
        Err(SliceError::SameAxis("z"))
    );
    let empty = SliceRequest {
        resolution: [0, 10],
        ..SliceRequest::new([Coordinate::X, Coordinate::Z])
    };
    assert_eq!(
        CostSlice::compute(&v, &scene.start, empty),
        Err(SliceError::Resolution(0))
    );
    let mut nan = scene.start;
    nan.alpha[0] = f64::NAN;
    assert_eq!(
        CostSlice::compute(&v, &nan, SliceRequest::new([Coordinate::X, Coordinate::Y])),
        Err(SliceError::NotFinite)
    );
}

#[test]
fn a_configuration_outside_the_ranges_has_no_cell_and_the_grid_is_unsnapped() {
    let (scene, v) = rescue();
    let mut q = scene.start;
    let [_, z_max] = Coordinate::Z.range(&v.bounds);
    Coordinate::Z.set(&mut q, z_max + 1.0);
    let slice = CostSlice::compute(
        &v,
        &q,
        SliceRequest {
            resolution: [16, 16],
            ..SliceRequest::new([Coordinate::Z, Coordinate::Alpha16])
        },
    )
    .unwrap();
    assert_eq!(slice.centre_cell(), None);
    assert!(slice.centre_cell[1].is_some());
    for i in 0..16 {
        assert_eq!(slice.value(0, i), cell_centre(slice.ranges[0], 16, i));
    }
}
