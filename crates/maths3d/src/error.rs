//! Why an input is not what a function needs. The core reports the reason as data; the wasm
//! layer turns it into a French sentence that names the function and the argument
//! (`crates/maths3d-wasm/js/errors.js`).

use core::fmt;

/// Maximum entry of `|RᵀR − I|` accepted for a rotation matrix.
pub const ROTATION_TOLERANCE: f64 = 1e-6;

/// A precondition that the input violates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MathError {
    /// All four components are zero: no rotation is described.
    ZeroQuaternion,
    /// A direction (rotation axis, vector to normalize) of length zero.
    ZeroVector,
    /// Every entry of the matrix is zero.
    ZeroMatrix,
    /// The determinant is negative: a reflection, not a rotation.
    Reflection { determinant: f64 },
    /// The rows are not orthonormal (scaled, sheared or drifted): `max |MᵀM − I|`.
    NotOrthonormal { error: f64 },
}

impl fmt::Display for MathError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MathError::ZeroQuaternion => f.write_str("zero quaternion"),
            MathError::ZeroVector => f.write_str("zero vector"),
            MathError::ZeroMatrix => f.write_str("zero matrix"),
            MathError::Reflection { determinant } => {
                write!(f, "reflection (determinant {determinant})")
            }
            MathError::NotOrthonormal { error } => {
                write!(f, "rows not orthonormal (max |MᵀM − I| = {error:e})")
            }
        }
    }
}

impl std::error::Error for MathError {}
