//! Triangle meshes read from Wavefront OBJ text (via `tobj`), for loads and obstacles.

/// Why OBJ text is no usable mesh.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum MeshError {
    /// `tobj` cannot read it.
    #[error("not a valid OBJ file ({0})")]
    NotObj(String),
    /// More vertices than 32-bit indices reach.
    #[error("too many vertices")]
    TooManyVertices,
    /// A position is NaN or infinite (after scaling).
    #[error("a vertex position is not finite")]
    NotFinite,
    /// A face names a vertex that is not there.
    #[error("a face refers to vertex {vertex} of {count}")]
    NoSuchVertex {
        /// 1-based.
        vertex: usize,
        /// How many there are.
        count: usize,
    },
    /// Nothing to collide with or draw.
    #[error("it has no triangles")]
    NoTriangles,
}

/// A triangle mesh, in the body's frame, already scaled.
#[derive(Clone, Debug, PartialEq)]
pub struct TriangleMesh {
    /// Vertex positions, m.
    pub vertices: Vec<[f32; 3]>,
    /// Triangles as vertex indices.
    pub triangles: Vec<[u32; 3]>,
}

impl TriangleMesh {
    /// Parses OBJ text (every object and group, triangulated), scaling positions by `scale`.
    pub fn from_obj(text: &str, scale: f64) -> Result<Self, MeshError> {
        let options = tobj::LoadOptions {
            single_index: true,
            triangulate: true,
            ignore_points: true,
            ignore_lines: true,
        };
        let mut reader = std::io::Cursor::new(text.as_bytes());
        let (models, _materials) = tobj::load_obj_buf(&mut reader, &options, |_| {
            Err(tobj::LoadError::OpenFileFailed)
        })
        .map_err(|e| MeshError::NotObj(e.to_string()))?;
        let mut mesh = TriangleMesh {
            vertices: Vec::new(),
            triangles: Vec::new(),
        };
        for model in &models {
            let m = &model.mesh;
            let base =
                u32::try_from(mesh.vertices.len()).map_err(|_| MeshError::TooManyVertices)?;
            let count = m.positions.len() / 3;
            for v in m.positions.chunks_exact(3) {
                let p = [v[0], v[1], v[2]].map(|c| (c as f64 * scale) as f32);
                if p.iter().any(|c| !c.is_finite()) {
                    return Err(MeshError::NotFinite);
                }
                mesh.vertices.push(p);
            }
            for t in m.indices.chunks_exact(3) {
                if t.iter().any(|&i| i as usize >= count) {
                    return Err(MeshError::NoSuchVertex {
                        vertex: t.iter().max().copied().unwrap_or(0) as usize + 1,
                        count,
                    });
                }
                mesh.triangles.push([t[0] + base, t[1] + base, t[2] + base]);
            }
        }
        if mesh.triangles.is_empty() {
            return Err(MeshError::NoTriangles);
        }
        Ok(mesh)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_and_triangulates_quads() {
        let obj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
        let m = TriangleMesh::from_obj(obj, 2.0).unwrap();
        assert_eq!(m.triangles.len(), 2);
        assert_eq!(m.vertices[2], [2.0, 2.0, 0.0]);
    }

    #[test]
    fn refuses_text_without_triangles() {
        assert!(TriangleMesh::from_obj("hello world\n", 1.0).is_err());
        assert!(TriangleMesh::from_obj("v 0 0 0\n", 1.0).is_err());
    }
}
