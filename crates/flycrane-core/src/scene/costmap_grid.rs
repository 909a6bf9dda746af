//! A cost-map scene made from a grid of costs in memory rather than a file (the Python
//! bindings' `Scene.costmap`, a teaching map drawn with numpy): the grid is the map's height
//! field, sampled bilinearly, over the rectangle it spans, with disc and polygon obstacles.
//! Checked as a scene file is, each error naming its argument as the key.

use super::SceneError;
use super::costmap::{CostMapScene, DEFAULT_FLOOR};
use crate::map2d::{CostMap, HeightField, Polygon};
use crate::scene::PlannerSettings;

/// A grid of costs: `values[j * columns + i]` is the cost at column `i`, row `j`, row 0 at
/// the rectangle's lowest y (as numpy's `Z[j, i] = f(x[i], y[j])` of a meshgrid).
#[derive(Clone, Copy, Debug)]
pub struct Grid<'a> {
    /// Row by row from the lowest y.
    pub values: &'a [f64],
    /// Rows (along y), at least 2.
    pub rows: usize,
    /// Columns (along x), at least 2.
    pub columns: usize,
}

/// What a cost map from a grid has besides its grid.
#[derive(Clone, Debug, Default)]
pub struct GridMap {
    /// The scene's name.
    pub name: String,
    /// Where it came from, as errors and reports name it (`<numpy>`).
    pub source: String,
    /// `[x_min, x_max, y_min, y_max]`: the rectangle the grid spans, its bounds.
    pub extent: [f64; 4],
    /// The start point.
    pub start: [f64; 2],
    /// The goal point.
    pub goal: [f64; 2],
    /// Disc obstacles: centre and radius.
    pub discs: Vec<([f64; 2], f64)>,
    /// Polygon obstacles, each at least 3 points.
    pub polygons: Vec<Vec<[f64; 2]>>,
    /// The lowest cost anywhere (costs below it count as it); `None`: the scene files'
    /// default.
    pub floor: Option<f64>,
}

impl GridMap {
    /// An error at argument `key`.
    fn err(&self, key: &str, message: impl Into<String>) -> SceneError {
        SceneError {
            file: self.source.clone(),
            location: None,
            key: Some(key.to_string()),
            message: message.into(),
        }
    }
}

/// The cost-map scene of `grid` and `map`, or what is wrong with them.
pub fn costmap_from_grid(grid: Grid, map: &GridMap) -> Result<CostMapScene, SceneError> {
    let Grid {
        values,
        rows,
        columns,
    } = grid;
    if rows < 2 || columns < 2 || values.len() != rows * columns {
        return Err(map.err(
            "grid",
            format!(
                "needs at least 2 rows and 2 columns, got {rows} x {columns} ({} values)",
                values.len()
            ),
        ));
    }
    if let Some(k) = values.iter().position(|v| !v.is_finite()) {
        let (j, i) = (k / columns, k % columns);
        return Err(map.err(
            "grid",
            format!("the cost at row {j}, column {i} is {}", values[k]),
        ));
    }
    let [x0, x1, y0, y1] = map.extent;
    for (axis, lo, hi) in [("x", x0, x1), ("y", y0, y1)] {
        if lo.partial_cmp(&hi) != Some(std::cmp::Ordering::Less) || !(hi - lo).is_finite() {
            return Err(map.err(
                "extent",
                format!("needs {axis}_min < {axis}_max, both finite, got [{lo}, {hi}]"),
            ));
        }
    }
    let floor = map.floor.unwrap_or(DEFAULT_FLOOR);
    if floor <= 0.0 || !floor.is_finite() {
        return Err(map.err("floor", format!("must be positive and finite, got {floor}")));
    }
    // The height field's rows run from the top of the picture: the grid's last row first.
    let levels: Vec<f64> = values.chunks(columns).rev().flatten().copied().collect();
    let mut cost_map = CostMap {
        min: [x0, y0],
        max: [x1, y1],
        base: 0.0,
        floor,
        heightfield: Some(HeightField {
            width: columns,
            height: rows,
            levels: levels.into(),
            scale: 1.0,
        }),
        ..CostMap::default()
    };
    for (k, &(centre, radius)) in map.discs.iter().enumerate() {
        let fine = centre.iter().all(|c| c.is_finite()) && radius > 0.0 && radius.is_finite();
        if !fine {
            return Err(map.err(
                &format!("discs[{k}]"),
                format!("needs a finite centre and a positive radius, got {centre:?}, {radius}"),
            ));
        }
        cost_map.discs.push((centre, radius));
    }
    for (k, points) in map.polygons.iter().enumerate() {
        let polygon = Polygon {
            points: points.clone(),
        };
        let area = polygon.doubled_area();
        if points.len() < 3
            || polygon.self_intersection().is_some()
            || area == 0.0
            || !area.is_finite()
        {
            return Err(map.err(
                &format!("polygons[{k}]"),
                "needs at least 3 points in a simple (not self-crossing) outline with an area",
            ));
        }
        cost_map.polygons.push(polygon);
    }
    for (key, p) in [("start", map.start), ("goal", map.goal)] {
        let outside = cost_map.bounds_violations(&p);
        if !outside.is_empty() {
            return Err(map.err(
                key,
                format!("is outside the extent: {}", outside.join("; ")),
            ));
        }
    }
    Ok(CostMapScene {
        name: map.name.clone(),
        description: String::new(),
        source: map.source.clone(),
        map: cost_map,
        start: map.start,
        goal: map.goal,
        planner: PlannerSettings::default(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn map() -> GridMap {
        GridMap {
            name: "grid".into(),
            source: "<test>".into(),
            extent: [0.0, 2.0, 0.0, 1.0],
            start: [0.1, 0.1],
            goal: [1.9, 0.9],
            ..GridMap::default()
        }
    }

    #[test]
    fn row_zero_is_the_lowest_y() {
        // Cost 1 along the bottom row, 5 along the top.
        let values = [1.0, 1.0, 1.0, 5.0, 5.0, 5.0];
        let grid = Grid {
            values: &values,
            rows: 2,
            columns: 3,
        };
        let scene = costmap_from_grid(grid, &map()).expect("a map");
        assert_eq!(scene.map.height(&[1.0, 0.0]), 1.0);
        assert_eq!(scene.map.height(&[1.0, 1.0]), 5.0);
        assert!((scene.map.height(&[0.3, 0.5]) - 3.0).abs() < 1e-12);
    }

    #[test]
    fn bad_arguments_are_named() {
        let values = [1.0, f64::NAN, 1.0, 1.0];
        let grid = Grid {
            values: &values,
            rows: 2,
            columns: 2,
        };
        let e = costmap_from_grid(grid, &map()).expect_err("NaN");
        assert_eq!(e.key.as_deref(), Some("grid"));
        assert!(e.message.contains("row 0, column 1"), "{e}");
        let ok = [1.0; 4];
        let grid = Grid {
            values: &ok,
            ..grid
        };
        let far = GridMap {
            goal: [3.0, 0.5],
            ..map()
        };
        let e = costmap_from_grid(grid, &far).expect_err("outside");
        assert_eq!(e.key.as_deref(), Some("goal"));
        let flat = GridMap {
            polygons: vec![vec![[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]],
            ..map()
        };
        let e = costmap_from_grid(grid, &flat).expect_err("no area");
        assert_eq!(e.key.as_deref(), Some("polygons[0]"));
    }
}
