//! The wrench ellipsoid `W = {ŵ : (ŵ − ŵ0)ᵀ E (ŵ − ŵ0) ≤ 1}` (Section III-A): the uncertainty of
//! the wrench applied on the platform, in frame PXYZ (at P, axes parallel to the world).
//!
//! It owns the validation of `E` (symmetric positive-definite) and the factor `L` with
//! `L Lᵀ = E⁻¹` that the closed form of Eq. 4 needs (`K⁻¹ = J⁻¹ E⁻¹ J⁻ᵀ`).

use super::{Mat6, Vec6};

/// A validated wrench ellipsoid.
#[derive(Clone, Debug, PartialEq)]
pub struct WrenchEllipsoid {
    /// `E`, the ellipsoid's matrix.
    matrix: Mat6,
    /// Lower-triangular `L` with `L Lᵀ = E⁻¹`; the ellipsoid's surface is `ŵ0 + L s`, |s| = 1.
    inverse_factor: Mat6,
}

/// Why a matrix is not a wrench ellipsoid.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum WrenchEllipsoidError {
    /// A semi-axis is zero, negative or not finite.
    #[error("semi-axis {index} is {value}: every semi-axis must be positive and finite")]
    SemiAxis {
        /// 1-based position of the offending semi-axis.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// `E` has a non-finite entry.
    #[error("the ellipsoid matrix has a non-finite entry at row {row}, column {col}")]
    NotFinite {
        /// 1-based row.
        row: usize,
        /// 1-based column.
        col: usize,
    },
    /// `E ≠ Eᵀ`.
    #[error(
        "the ellipsoid matrix is not symmetric: entry ({row},{col}) is {a} but ({col},{row}) is {b}"
    )]
    NotSymmetric {
        /// 1-based row.
        row: usize,
        /// 1-based column.
        col: usize,
        /// `E[row, col]`.
        a: f64,
        /// `E[col, row]`.
        b: f64,
    },
    /// `E` is not positive-definite.
    #[error("the ellipsoid matrix is not positive-definite (its Cholesky factorisation fails)")]
    NotPositiveDefinite,
}

impl WrenchEllipsoid {
    /// `E = diag(1/a_k²)` from the semi-axes `a` (force in N ×3, then torque in N·m ×3).
    pub fn from_semi_axes(semi_axes: [f64; 6]) -> Result<Self, WrenchEllipsoidError> {
        for (k, &a) in semi_axes.iter().enumerate() {
            if !(a.is_finite() && a > 0.0) {
                return Err(WrenchEllipsoidError::SemiAxis {
                    index: k + 1,
                    value: a,
                });
            }
        }
        let matrix = Mat6::from_diagonal(&Vec6::from(semi_axes.map(|a| 1.0 / (a * a))));
        let inverse_factor = Mat6::from_diagonal(&Vec6::from(semi_axes));
        Ok(Self {
            matrix,
            inverse_factor,
        })
    }

    /// A full symmetric positive-definite `E`. Symmetry is checked to 1e-9 relative.
    pub fn from_matrix(matrix: Mat6) -> Result<Self, WrenchEllipsoidError> {
        for row in 0..6 {
            for col in 0..6 {
                if !matrix[(row, col)].is_finite() {
                    return Err(WrenchEllipsoidError::NotFinite {
                        row: row + 1,
                        col: col + 1,
                    });
                }
            }
        }
        let scale = matrix.abs().max();
        for row in 0..6 {
            for col in row + 1..6 {
                let (a, b) = (matrix[(row, col)], matrix[(col, row)]);
                if (a - b).abs() > 1e-9 * scale {
                    return Err(WrenchEllipsoidError::NotSymmetric {
                        row: row + 1,
                        col: col + 1,
                        a,
                        b,
                    });
                }
            }
        }
        let symmetric = (matrix + matrix.transpose()) * 0.5;
        let inverse = symmetric
            .cholesky()
            .map(|c| c.inverse())
            .ok_or(WrenchEllipsoidError::NotPositiveDefinite)?;
        let inverse_factor = ((inverse + inverse.transpose()) * 0.5)
            .cholesky()
            .ok_or(WrenchEllipsoidError::NotPositiveDefinite)?
            .l();
        if inverse_factor.iter().any(|v| !v.is_finite()) {
            return Err(WrenchEllipsoidError::NotPositiveDefinite);
        }
        Ok(Self {
            matrix: symmetric,
            inverse_factor,
        })
    }

    /// `E`.
    pub fn matrix(&self) -> &Mat6 {
        &self.matrix
    }

    /// `L` with `L Lᵀ = E⁻¹`: maps the unit sphere onto the ellipsoid's surface (centred at 0).
    pub fn inverse_factor(&self) -> &Mat6 {
        &self.inverse_factor
    }

    /// The same ellipsoid seen in a frame turned by `t` (a 6×6 block rotation diag(R, R)):
    /// `E' = T E Tᵀ`, so that `ŵ' = T ŵ` keeps its ellipsoid membership.
    pub fn rotated(&self, t: &Mat6) -> Self {
        let matrix = t * self.matrix * t.transpose();
        let inverse_factor = t * self.inverse_factor;
        Self {
            matrix,
            inverse_factor,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn semi_axes_and_matrix_agree() {
        let a = [1.0, 2.0, 0.5, 0.1, 0.2, 0.3];
        let from_axes = WrenchEllipsoid::from_semi_axes(a).unwrap();
        let from_matrix = WrenchEllipsoid::from_matrix(*from_axes.matrix()).unwrap();
        let l1 = from_axes.inverse_factor();
        let l2 = from_matrix.inverse_factor();
        assert!((l1 * l1.transpose() - l2 * l2.transpose()).norm() < 1e-9);
        assert!((l1 * l1.transpose() * from_axes.matrix() - Mat6::identity()).norm() < 1e-9);
    }

    #[test]
    fn rejects_bad_matrices() {
        assert!(matches!(
            WrenchEllipsoid::from_semi_axes([1.0, 0.0, 1.0, 1.0, 1.0, 1.0]),
            Err(WrenchEllipsoidError::SemiAxis { index: 2, .. })
        ));
        let mut m = Mat6::identity();
        m[(0, 1)] = 0.5;
        assert!(matches!(
            WrenchEllipsoid::from_matrix(m),
            Err(WrenchEllipsoidError::NotSymmetric { row: 1, col: 2, .. })
        ));
        let mut m = Mat6::identity();
        m[(3, 3)] = -1.0;
        assert_eq!(
            WrenchEllipsoid::from_matrix(m),
            Err(WrenchEllipsoidError::NotPositiveDefinite)
        );
    }
}
