//! 3×3 rotation matrices.
//!
//! A [`DMat3`] here is glam's R for column vectors; the course's matrix is `M = Rᵀ` for row
//! vectors (`v · M = R v`). Row i of M, the object's i-th axis expressed in upright space, is
//! column i of R. [`course_rows`] gives M's entries as the course indexes them.

use crate::error::{MathError, ROTATION_TOLERANCE};
use crate::scaled::{factor, unit};
use crate::trig::sin_cos;
use glam::{DMat3, DVec3};

/// The course's M as rows: `course_rows(r)[i][j]` is `m_(i+1)(j+1)`.
///
/// ```
/// use maths3d::matrix::{course_rows, heading};
/// // heading 90°: the object's x axis (row 1) points along −z in upright space
/// let m = course_rows(heading(std::f64::consts::FRAC_PI_2));
/// assert!((m[0][2] + 1.0).abs() < 1e-15);
/// ```
pub fn course_rows(r: DMat3) -> [[f64; 3]; 3] {
    [
        r.x_axis.to_array(),
        r.y_axis.to_array(),
        r.z_axis.to_array(),
    ]
}

/// The course's M, row-major `[m11, m12, m13, m21, …, m33]`, as glam's R.
///
/// ```
/// use maths3d::matrix::{from_row_major, to_row_major};
/// let a = [0.0, 0.0, -1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0];
/// assert_eq!(to_row_major(from_row_major(a)), a);
/// ```
pub fn from_row_major(m: [f64; 9]) -> DMat3 {
    DMat3::from_cols_array(&m)
}

/// glam's R as the course's M, row-major: `R.to_cols_array()`.
///
/// ```
/// use maths3d::matrix::{heading, to_row_major};
/// // heading 90°: row 3 of M, the nose, is +x
/// assert_eq!(to_row_major(heading(std::f64::consts::FRAC_PI_2))[6], 1.0);
/// ```
pub fn to_row_major(r: DMat3) -> [f64; 9] {
    r.to_cols_array()
}

/// Heading h about y. The course's
/// `H = [[cos h, 0, −sin h], [0, 1, 0], [sin h, 0, cos h]]`, which turns +z toward +x.
///
/// ```
/// use maths3d::matrix::heading;
/// let forward = heading(std::f64::consts::FRAC_PI_2) * glam::DVec3::Z;
/// assert!(forward.distance(glam::DVec3::X) < 1e-15); // the nose turns right
/// ```
pub fn heading(h: f64) -> DMat3 {
    let (s, c) = sin_cos(h);
    DMat3::from_cols(DVec3::new(c, 0.0, -s), DVec3::Y, DVec3::new(s, 0.0, c))
}

/// Pitch p about x. The course's `P = [[1, 0, 0], [0, cos p, sin p], [0, −sin p, cos p]]`,
/// which turns +z toward −y (positive pitch looks down).
///
/// ```
/// use maths3d::matrix::pitch;
/// let forward = pitch(std::f64::consts::FRAC_PI_2) * glam::DVec3::Z;
/// assert!(forward.distance(-glam::DVec3::Y) < 1e-15);
/// ```
pub fn pitch(p: f64) -> DMat3 {
    let (s, c) = sin_cos(p);
    DMat3::from_cols(DVec3::X, DVec3::new(0.0, c, s), DVec3::new(0.0, -s, c))
}

/// Bank b about z. The course's `B = [[cos b, sin b, 0], [−sin b, cos b, 0], [0, 0, 1]]`,
/// which turns +x toward +y.
///
/// ```
/// use maths3d::matrix::bank;
/// let right = bank(std::f64::consts::FRAC_PI_2) * glam::DVec3::X;
/// assert!(right.distance(glam::DVec3::Y) < 1e-15);
/// ```
pub fn bank(b: f64) -> DMat3 {
    let (s, c) = sin_cos(b);
    DMat3::from_cols(DVec3::new(c, s, 0.0), DVec3::new(-s, c, 0.0), DVec3::Z)
}

/// Applies the course's M to a row vector: `v · M` (which is `R v`).
///
/// ```
/// use maths3d::matrix::{apply, heading};
/// let v = apply(heading(1.0), glam::DVec3::Y);
/// assert!(v.distance(glam::DVec3::Y) < 1e-15); // heading leaves the vertical alone
/// ```
pub fn apply(r: DMat3, v: DVec3) -> DVec3 {
    r * v
}

/// The rotation "first `first`, then `second`": the course's `M₁ · M₂` for row vectors
/// (`v · M₁ · M₂`), which is `R₂ R₁` for glam.
///
/// ```
/// use maths3d::matrix::{concat, heading};
/// let r = concat(heading(0.25), heading(0.5));
/// assert!(r.abs_diff_eq(heading(0.75), 1e-15));
/// ```
pub fn concat(first: DMat3, second: DMat3) -> DMat3 {
    second * first
}

/// The inverse of a rotation is its transpose: `M⁻¹ = Mᵀ`.
///
/// ```
/// use maths3d::matrix::{heading, inverse};
/// let r = heading(0.7);
/// assert!((inverse(r) * r).abs_diff_eq(glam::DMat3::IDENTITY, 1e-15));
/// ```
pub fn inverse(r: DMat3) -> DMat3 {
    r.transpose()
}

/// `max |(MᵀM − I)_ij|`: 0 for a rotation or reflection, grows as a matrix drifts.
///
/// ```
/// use maths3d::matrix::{heading, orthonormality_error};
/// assert!(orthonormality_error(heading(1.0)) < 1e-15);
/// assert!((orthonormality_error(heading(1.0) * 2.0) - 3.0).abs() < 1e-12);
/// ```
pub fn orthonormality_error(r: DMat3) -> f64 {
    let g = r.transpose() * r - DMat3::IDENTITY;
    // entries past 10¹⁵⁴ overflow MᵀM: report f64::MAX, never ∞ or NaN
    let e = g.to_cols_array().iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if g.is_finite() {
        e
    } else {
        f64::MAX
    }
}

/// The determinant `det M` (= det R), computed on columns divided by their largest entries sᵢ,
/// so that entries of 10²⁰⁰ or subnormal ones give the right value whenever it fits in f64:
/// `det R = s₁ s₂ s₃ det(R with column i divided by sᵢ)`, the product taken in the order that
/// keeps it in range. ±∞ only when |det M| is beyond
/// `f64::MAX` (e.g. 10²⁰⁰ · I, of determinant 10⁶⁰⁰); 0 for a zero column.
///
/// ```
/// use maths3d::matrix::{determinant, heading};
/// use glam::{DMat3, DVec3};
/// assert!((determinant(heading(0.3)) - 1.0).abs() < 1e-15);
/// let m = DMat3::from_diagonal(DVec3::new(1e200, 1e-200, -3.0));
/// assert!((determinant(m) + 3.0).abs() < 1e-15); // 1e200 · 1e-200 · (−3)
/// assert_eq!(determinant(DMat3::IDENTITY * 1e200), f64::INFINITY); // 10⁶⁰⁰
/// ```
pub fn determinant(r: DMat3) -> f64 {
    let cols = [r.x_axis, r.y_axis, r.z_axis];
    let mut scales = [0.0; 3];
    for (s, c) in scales.iter_mut().zip(cols) {
        *s = c.abs().max_element();
        if *s == 0.0 {
            return 0.0;
        }
    }
    let [a, b, c] = scales;
    let d = DMat3::from_cols(cols[0] / a, cols[1] / b, cols[2] / c).determinant();
    // d · a · b · c, multiplying by whichever scale keeps the running product nearest 1
    let mut rest = scales;
    for (i, j) in [(0, 1), (1, 2), (0, 1)] {
        if rest[i] > rest[j] {
            rest.swap(i, j);
        }
    }
    let (mut p, mut lo, mut hi) = (d, 0, 3); // rest[lo..hi] still to multiply
    while lo < hi {
        if p.abs() >= 1.0 {
            p *= rest[lo];
            lo += 1;
        } else {
            hi -= 1;
            p *= rest[hi];
        }
    }
    p
}

/// Checks that the matrix is a rotation: not zero, determinant positive, rows orthonormal to
/// [`ROTATION_TOLERANCE`].
///
/// ```
/// use maths3d::matrix::{check_rotation, heading};
/// use maths3d::error::MathError;
/// assert!(check_rotation(heading(0.3)).is_ok());
/// let mirror = glam::DMat3::from_diagonal(glam::DVec3::new(-1.0, 1.0, 1.0));
/// assert!(matches!(check_rotation(mirror), Err(MathError::Reflection { .. })));
/// ```
pub fn check_rotation(r: DMat3) -> Result<(), MathError> {
    if r.to_cols_array().iter().all(|&x| x == 0.0) {
        return Err(MathError::ZeroMatrix);
    }
    let determinant = determinant(r).clamp(-f64::MAX, f64::MAX);
    if determinant < 0.0 {
        return Err(MathError::Reflection { determinant });
    }
    let error = orthonormality_error(r);
    if error > ROTATION_TOLERANCE {
        return Err(MathError::NotOrthonormal { error });
    }
    Ok(())
}

/// Gram–Schmidt re-orthonormalization of the course's rows: row 1 is normalized, row 2 loses
/// its component along row 1 and is normalized, row 3 is `row1 × row2`. The first row keeps
/// its direction exactly; the result is a rotation (det = +1).
///
/// Huge or subnormal rows are scaled first (by 2⁻⁶⁰⁰ or 2⁶⁰⁰). Precondition: rows 1 and 2 are
/// linearly independent (else NaN).
///
/// ```
/// use maths3d::matrix::{heading, orthonormalize, orthonormality_error};
/// let drifted = heading(0.4) * 1.001 + glam::DMat3::from_cols_array(&[0.0, 1e-3, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
/// let fixed = orthonormalize(drifted);
/// assert!(orthonormality_error(fixed) < 1e-15);
/// assert!((fixed.determinant() - 1.0).abs() < 1e-15);
/// ```
pub fn orthonormalize(r: DMat3) -> DMat3 {
    let nan = DVec3::splat(f64::NAN);
    let r1 = unit(r.x_axis).unwrap_or(nan);
    let y = r.y_axis * factor(r.y_axis.length_squared());
    let r2 = unit(y - r1 * r1.dot(y)).unwrap_or(nan);
    let r3 = r1.cross(r2);
    DMat3::from_cols(r1, r2, r3)
}
