//! Why an input is not what a function needs. The messages are French, as the course is:
//! the wasm layer prefixes them with the function and the argument at fault.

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
    /// The rows are not orthonormal (scaled, sheared or drifted).
    NotOrthonormal { error: f64 },
}

/// Formats a number the French way, in scientific notation when small: `2,5 × 10⁻⁷`.
pub fn french_number(x: f64) -> String {
    if x == 0.0 {
        return "0".into();
    }
    if (1e-3..1e6).contains(&x.abs()) {
        let s = format!("{:.4}", x);
        let s = s.trim_end_matches('0').trim_end_matches('.');
        return s.replace('.', ",").replace('-', "−");
    }
    let e = x.abs().log10().floor() as i32;
    let m = x / 10f64.powi(e);
    let sup: String = e
        .to_string()
        .chars()
        .map(|c| match c {
            '-' => '⁻',
            '0' => '⁰',
            '1' => '¹',
            '2' => '²',
            '3' => '³',
            '4' => '⁴',
            '5' => '⁵',
            '6' => '⁶',
            '7' => '⁷',
            '8' => '⁸',
            _ => '⁹',
        })
        .collect();
    format!(
        "{} × 10{}",
        format!("{:.1}", m).replace('.', ",").replace('-', "−"),
        sup
    )
}

impl fmt::Display for MathError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MathError::ZeroQuaternion => write!(
                f,
                "c'est le quaternion nul [0, 0, 0, 0]\u{a0}; il ne représente aucune rotation"
            ),
            MathError::ZeroVector => write!(
                f,
                "c'est le vecteur nul\u{a0}; il n'a pas de direction"
            ),
            MathError::ZeroMatrix => write!(
                f,
                "c'est la matrice nulle\u{a0}; elle ne représente aucune rotation"
            ),
            MathError::Reflection { determinant } => write!(
                f,
                "son déterminant vaut {}\u{a0}: c'est une réflexion (repère retourné), pas une rotation",
                french_number(*determinant)
            ),
            MathError::NotOrthonormal { error } => write!(
                f,
                "ce n'est pas une matrice de rotation\u{a0}: ses lignes ne sont pas orthonormées \
                 (écart maximal à l'identité de MᵀM\u{a0}: {}, tolérance\u{a0}: {})",
                french_number(*error),
                french_number(ROTATION_TOLERANCE)
            ),
        }
    }
}

impl std::error::Error for MathError {}

#[cfg(test)]
mod tests {
    use super::french_number;

    #[test]
    fn french_number_uses_decimal_comma_and_superscripts() {
        assert_eq!(french_number(0.25), "0,25");
        assert_eq!(french_number(-1.0), "−1");
        assert_eq!(french_number(2.5e-7), "2,5 × 10⁻⁷");
    }
}
