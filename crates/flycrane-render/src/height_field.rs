//! A height field as lit geometry: a regular grid of vertex heights and colours over a
//! rectangle of the plane z = 0 becomes a smooth surface with per-vertex colours, the cells
//! marked *raised* become walls (the surface lifted by a height, with vertical sides where a
//! raised cell meets a lowered one or the edge), and a skirt hangs from the edge down to a
//! base, so that the field reads as a block of terrain. Plain numbers in, [`Geometry`] out:
//! what the heights and colours mean is the caller's.

use super::frame::{Geometry, Rgba};
use super::primitives::flat_quad;
use glam::Vec3;

/// Why a height field cannot be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum HeightFieldError {
    /// The rectangle is empty or not finite.
    #[error("the rectangle {min:?}..{max:?} is empty or not finite")]
    Rectangle {
        /// Lowest corner.
        min: [f32; 2],
        /// Highest corner.
        max: [f32; 2],
    },
    /// Fewer than one cell along a side.
    #[error("a height field needs at least one cell along each side, not {0:?}")]
    NoCells([usize; 2]),
    /// A list has the wrong length.
    #[error("{what}: {got} values where the grid needs {needed}")]
    Length {
        /// Which list.
        what: &'static str,
        /// Its length.
        got: usize,
        /// The grid's count.
        needed: usize,
    },
}

/// A grid of `cells[0] × cells[1]` cells over `[min, max]`, with a height and a colour at
/// each of the `(cells[0] + 1) × (cells[1] + 1)` vertices (index `j · (cells[0] + 1) + i` for
/// the vertex at column `i`, row `j`) and a raised flag per cell (index `j · cells[0] + i`).
#[derive(Clone, Debug, PartialEq)]
pub struct HeightField {
    min: [f32; 2],
    max: [f32; 2],
    cells: [usize; 2],
    heights: Vec<f32>,
    colors: Vec<Rgba>,
    raised: Vec<bool>,
}

/// The geometry of a height field, in world coordinates.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct HeightFieldMeshes {
    /// The lowered cells: shared vertices, per-vertex colours, smooth normals.
    pub surface: Geometry,
    /// The raised cells: their tops and the vertical sides around them (no colours).
    pub walls: Geometry,
    /// The field's sides, from the base up to the surface (no colours).
    pub skirt: Geometry,
}

impl HeightField {
    /// Checks that the lists fit the grid.
    pub fn new(
        min: [f32; 2],
        max: [f32; 2],
        cells: [usize; 2],
        heights: Vec<f32>,
        colors: Vec<Rgba>,
        raised: Vec<bool>,
    ) -> Result<Self, HeightFieldError> {
        let finite = min.iter().chain(&max).all(|v| v.is_finite());
        if !finite || min[0] >= max[0] || min[1] >= max[1] {
            return Err(HeightFieldError::Rectangle { min, max });
        }
        if cells[0] == 0 || cells[1] == 0 {
            return Err(HeightFieldError::NoCells(cells));
        }
        let vertices = (cells[0] + 1) * (cells[1] + 1);
        for (what, got, needed) in [
            ("heights", heights.len(), vertices),
            ("colours", colors.len(), vertices),
            ("raised cells", raised.len(), cells[0] * cells[1]),
        ] {
            if got != needed {
                return Err(HeightFieldError::Length { what, got, needed });
            }
        }
        Ok(Self {
            min,
            max,
            cells,
            heights,
            colors,
            raised,
        })
    }

    /// Cells along x and y.
    pub fn cells(&self) -> [usize; 2] {
        self.cells
    }

    fn step(&self) -> [f32; 2] {
        std::array::from_fn(|k| (self.max[k] - self.min[k]) / self.cells[k] as f32)
    }

    fn vertex(&self, i: usize, j: usize) -> usize {
        j * (self.cells[0] + 1) + i
    }

    /// The vertex at column `i`, row `j` (world).
    pub fn vertex_position(&self, i: usize, j: usize) -> Vec3 {
        let d = self.step();
        Vec3::new(
            self.min[0] + i as f32 * d[0],
            self.min[1] + j as f32 * d[1],
            self.heights[self.vertex(i, j)],
        )
    }

    /// Whether cell `(i, j)` is raised (`false` outside the grid).
    pub fn is_raised(&self, i: usize, j: usize) -> bool {
        i < self.cells[0] && j < self.cells[1] && self.raised[j * self.cells[0] + i]
    }

    /// The surface's height at `(x, y)`, bilinear between the vertices (clamped to the
    /// rectangle).
    pub fn height_at(&self, x: f32, y: f32) -> f32 {
        let d = self.step();
        let u = ((x - self.min[0]) / d[0]).clamp(0.0, self.cells[0] as f32);
        let v = ((y - self.min[1]) / d[1]).clamp(0.0, self.cells[1] as f32);
        let i = (u.floor() as usize).min(self.cells[0] - 1);
        let j = (v.floor() as usize).min(self.cells[1] - 1);
        let (fu, fv) = (u - i as f32, v - j as f32);
        let h = |i, j| self.heights[self.vertex(i, j)];
        let low = h(i, j) * (1.0 - fu) + h(i + 1, j) * fu;
        let high = h(i, j + 1) * (1.0 - fu) + h(i + 1, j + 1) * fu;
        low * (1.0 - fv) + high * fv
    }

    /// The unit normal at vertex `(i, j)`, from the heights' differences.
    fn normal(&self, i: usize, j: usize) -> Vec3 {
        let d = self.step();
        let h = |i, j| self.heights[self.vertex(i, j)];
        let slope = |lo: usize, hi: usize, dh: f32, step: f32| dh / ((hi - lo) as f32 * step);
        let (i0, i1) = (i.saturating_sub(1), (i + 1).min(self.cells[0]));
        let (j0, j1) = (j.saturating_sub(1), (j + 1).min(self.cells[1]));
        let dx = slope(i0, i1, h(i1, j) - h(i0, j), d[0]);
        let dy = slope(j0, j1, h(i, j1) - h(i, j0), d[1]);
        Vec3::new(-dx, -dy, 1.0).normalize_or(Vec3::Z)
    }

    /// The geometry: raised cells stand `wall_height` above the surface, the skirt reaches
    /// down to z = `base_z`.
    pub fn meshes(&self, wall_height: f32, base_z: f32) -> HeightFieldMeshes {
        let [nx, ny] = self.cells;
        let mut surface = Geometry::default();
        for j in 0..=ny {
            for i in 0..=nx {
                surface
                    .positions
                    .push(self.vertex_position(i, j).to_array());
                surface.normals.push(self.normal(i, j).to_array());
                surface.colors.push(self.colors[self.vertex(i, j)]);
            }
        }
        let mut walls = Geometry::default();
        let lift = Vec3::Z * wall_height;
        for j in 0..ny {
            for i in 0..nx {
                // The corners counter-clockwise seen from above.
                let corners = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)];
                if !self.is_raised(i, j) {
                    let [a, b, c, d] = corners.map(|(i, j)| self.vertex(i, j) as u32);
                    surface.indices.extend([a, b, c, a, c, d]);
                    continue;
                }
                let base = walls.positions.len() as u32;
                for (ci, cj) in corners {
                    walls
                        .positions
                        .push((self.vertex_position(ci, cj) + lift).to_array());
                    walls.normals.push(self.normal(ci, cj).to_array());
                }
                walls
                    .indices
                    .extend([base, base + 1, base + 2, base, base + 2, base + 3]);
                // A side along each edge whose neighbour across it is not raised.
                let lowered_across = [
                    j == 0 || !self.is_raised(i, j - 1),
                    !self.is_raised(i + 1, j),
                    !self.is_raised(i, j + 1),
                    i == 0 || !self.is_raised(i - 1, j),
                ];
                for (k, lowered) in lowered_across.into_iter().enumerate() {
                    if lowered {
                        let (p, q) = (corners[k], corners[(k + 1) % 4]);
                        let (p, q) = (
                            self.vertex_position(p.0, p.1),
                            self.vertex_position(q.0, q.1),
                        );
                        flat_quad(&mut walls, p, q, q + lift, p + lift);
                    }
                }
            }
        }
        let mut skirt = Geometry::default();
        let down = |p: Vec3| Vec3::new(p.x, p.y, base_z);
        // The rim counter-clockwise seen from above: each edge seen from outside.
        let rim: Vec<(usize, usize)> = (0..nx)
            .map(|i| (i, 0))
            .chain((0..ny).map(|j| (nx, j)))
            .chain((1..=nx).rev().map(|i| (i, ny)))
            .chain((1..=ny).rev().map(|j| (0, j)))
            .collect();
        for (k, &(pi, pj)) in rim.iter().enumerate() {
            let (qi, qj) = rim[(k + 1) % rim.len()];
            let (p, q) = (self.vertex_position(pi, pj), self.vertex_position(qi, qj));
            flat_quad(&mut skirt, down(p), down(q), q, p);
        }
        HeightFieldMeshes {
            surface,
            walls,
            skirt,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 4 × 2 field over [0, 4] × [0, 2] with height x + 0.5 y, cell (1, 0) raised.
    fn field() -> HeightField {
        let cells = [4, 2];
        let mut heights = Vec::new();
        for j in 0..=2 {
            for i in 0..=4 {
                heights.push(i as f32 + 0.5 * j as f32);
            }
        }
        let colors = (0..heights.len())
            .map(|k| [k as f32, 0.0, 0.0, 1.0])
            .collect();
        let mut raised = vec![false; 8];
        raised[1] = true;
        HeightField::new([0.0, 0.0], [4.0, 2.0], cells, heights, colors, raised)
            .expect("lists fit the grid")
    }

    #[test]
    fn lists_that_do_not_fit_the_grid_are_refused() {
        let e = HeightField::new(
            [0.0; 2],
            [1.0; 2],
            [1, 1],
            vec![0.0; 3],
            vec![[1.0; 4]; 4],
            vec![false],
        );
        assert!(matches!(
            e,
            Err(HeightFieldError::Length {
                what: "heights",
                got: 3,
                needed: 4
            })
        ));
        let e = HeightField::new(
            [0.0; 2],
            [0.0, 1.0],
            [1, 1],
            vec![0.0; 4],
            vec![[1.0; 4]; 4],
            vec![false],
        );
        assert!(matches!(e, Err(HeightFieldError::Rectangle { .. })));
        let e = HeightField::new([0.0; 2], [1.0; 2], [0, 1], vec![], vec![], vec![]);
        assert!(matches!(e, Err(HeightFieldError::NoCells(_))));
    }

    #[test]
    fn the_surface_skips_raised_cells_and_keeps_its_colours() {
        let m = field().meshes(0.25, -1.0);
        assert_eq!(m.surface.positions.len(), 15);
        assert_eq!(m.surface.colors.len(), 15);
        assert_eq!(m.surface.colors[7], [7.0, 0.0, 0.0, 1.0]);
        assert_eq!(m.surface.triangles(), 2 * 7, "seven lowered cells");
        // The normals of the plane z = x + y / 2 point up against its slope.
        let n = Vec3::from(m.surface.normals[6]);
        let expected = Vec3::new(-1.0, -0.5, 1.0).normalize();
        assert!((n - expected).length() < 1e-5, "{n}");
        // A wall: its top and four sides (its neighbours are all lowered or outside).
        assert_eq!(m.walls.triangles(), 2 * 5);
        let top = m.walls.positions[..4].iter().map(|p| p[2]);
        let under = [1.0, 2.0, 2.5, 1.5].map(|z: f32| z + 0.25);
        for (z, e) in top.zip(under) {
            assert!((z - e).abs() < 1e-6);
        }
        // Every side's normal is horizontal and points away from the cell's centre.
        let centre = Vec3::new(1.5, 0.5, 0.0);
        for side in m.walls.positions[4..]
            .chunks(4)
            .zip(m.walls.normals[4..].chunks(4))
        {
            let mid = side.0.iter().map(|&p| Vec3::from(p)).sum::<Vec3>() / 4.0;
            let n = Vec3::from(side.1[0]);
            assert!(n.z.abs() < 1e-6);
            assert!((mid - centre).with_z(0.0).dot(n) > 0.0, "{n} at {mid}");
        }
    }

    #[test]
    fn the_skirt_rings_the_field_facing_out_down_to_the_base() {
        let m = field().meshes(0.25, -1.0);
        assert_eq!(m.skirt.triangles(), 2 * 2 * (4 + 2));
        let centre = Vec3::new(2.0, 1.0, 0.0);
        for (p, n) in m.skirt.positions.chunks(4).zip(m.skirt.normals.chunks(4)) {
            let mid = p.iter().map(|&p| Vec3::from(p)).sum::<Vec3>() / 4.0;
            assert!((mid - centre).with_z(0.0).dot(Vec3::from(n[0])) > 0.0);
            assert_eq!(p[0][2], -1.0);
        }
    }

    #[test]
    fn height_at_interpolates_between_vertices() {
        let f = field();
        assert!((f.height_at(2.5, 1.5) - 3.25).abs() < 1e-5);
        assert!((f.height_at(-3.0, 0.0) - 0.0).abs() < 1e-6, "clamped");
        assert!((f.height_at(4.0, 2.0) - 5.0).abs() < 1e-6);
    }
}
