//! Conversions between the three representations: Euler angles, matrices, quaternions.
//!
//! The Euler extractions are accurate at and near the poles (gimbal lock): no `asin`, no
//! threshold. The orientation rebuilt from the returned angles matches the input to about
//! 10⁻¹⁵ in every matrix entry, however close pitch is to ±90°.

use crate::angles::{atan2, is_pole, wrap_pi};
use crate::euler::Euler;
use crate::matrix::{bank, course_rows, heading, pitch};
use crate::quaternion::{from_wxyz, normalize};
use crate::trig::sin_cos;
use core::f64::consts::FRAC_PI_2;
use glam::{DMat3, DQuat};

/// Euler → matrix: the course's `M = B·P·H` (object → upright, row vectors), that is glam's
/// `R = R_y(h) R_x(p) R_z(b)`.
///
/// ```
/// use maths3d::conversions::euler_to_matrix;
/// use maths3d::matrix::to_row_major;
/// use maths3d::Euler;
/// let m = to_row_major(euler_to_matrix(Euler::from_degrees(90.0, 0.0, 0.0)));
/// let e = [0.0, 0.0, -1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0];
/// for i in 0..9 { assert!((m[i] - e[i]).abs() < 1e-15); }
/// ```
pub fn euler_to_matrix(e: Euler) -> DMat3 {
    heading(e.h) * pitch(e.p) * bank(e.b)
}

/// Euler → quaternion: `q = h·p·b`, the product of `[cos(h/2), (0, sin(h/2), 0)]`,
/// `[cos(p/2), (sin(p/2), 0, 0)]` and `[cos(b/2), (0, 0, sin(b/2))]`, whose closed form is
/// `w = ch cp cb + sh sp sb`, `x = ch sp cb + sh cp sb`, `y = sh cp cb − ch sp sb`,
/// `z = ch cp sb − sh sp cb` (half angles).
///
/// ```
/// use maths3d::conversions::euler_to_quaternion;
/// use maths3d::quaternion::to_wxyz;
/// use maths3d::Euler;
/// let q = to_wxyz(euler_to_quaternion(Euler::from_degrees(30.0, 45.0, 60.0)));
/// let e = [0.8223632, 0.4396797, 0.0222600, 0.3604234];
/// for i in 0..4 { assert!((q[i] - e[i]).abs() < 1e-7); }
/// ```
pub fn euler_to_quaternion(e: Euler) -> DQuat {
    hpb_with(e, sin_cos)
}

/// The closed form of `h·p·b`, with the (sin, cos) function given: the batch form passes the
/// inlined one. One formula, two call sites.
#[inline(always)]
pub(crate) fn hpb_with(e: Euler, sin_cos: impl Fn(f64) -> (f64, f64)) -> DQuat {
    let (sh, ch) = sin_cos(0.5 * e.h);
    let (sp, cp) = sin_cos(0.5 * e.p);
    let (sb, cb) = sin_cos(0.5 * e.b);
    DQuat::from_xyzw(
        ch * sp * cb + sh * cp * sb,
        sh * cp * cb - ch * sp * sb,
        ch * cp * sb - sh * sp * cb,
        ch * cp * cb + sh * sp * sb,
    )
}

/// Quaternion → matrix, the course's
/// `M = [[1 − 2y² − 2z², 2xy + 2wz, 2xz − 2wy], [2xy − 2wz, 1 − 2x² − 2z², 2yz + 2wx],
/// [2xz + 2wy, 2yz − 2wx, 1 − 2x² − 2y²]]` (as glam's R = Mᵀ). q is normalized first.
/// Precondition: q ≠ 0.
///
/// ```
/// use maths3d::conversions::quaternion_to_matrix;
/// use maths3d::matrix::to_row_major;
/// let q = maths3d::quaternion::from_wxyz([0.0, 0.0, 1.0, 0.0]); // heading 180°
/// assert_eq!(to_row_major(quaternion_to_matrix(q)), [-1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0]);
/// ```
pub fn quaternion_to_matrix(q: DQuat) -> DMat3 {
    DMat3::from_quat(normalize(q))
}

/// What the largest-component method of matrix → quaternion weighs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QuaternionCandidates {
    /// `[w², x², y², z²]` estimated from the diagonal: `(m11 + m22 + m33 + 1)/4`,
    /// `(m11 − m22 − m33 + 1)/4`, `(−m11 + m22 − m33 + 1)/4`, `(−m11 − m22 + m33 + 1)/4`.
    pub squares: [f64; 4],
    /// Index (0 = w, 1 = x, 2 = y, 3 = z) of the largest, the one the method takes the root of
    /// (ties go to the first).
    pub chosen: usize,
    /// The quaternion each branch would give (`None` when its square is not positive), each
    /// normalized. They agree up to sign; the chosen one divides by the largest number.
    pub branches: [Option<DQuat>; 4],
}

/// The four candidates of the largest-component method, and the one chosen.
///
/// ```
/// use maths3d::conversions::{euler_to_matrix, quaternion_candidates};
/// use maths3d::Euler;
/// let c = quaternion_candidates(euler_to_matrix(Euler::from_degrees(180.0, 0.0, 0.0)));
/// assert_eq!(c.chosen, 2); // w = 0: only y can be divided by
/// assert!(c.branches[0].is_none());
/// ```
pub fn quaternion_candidates(r: DMat3) -> QuaternionCandidates {
    let (squares, chosen) = diagonal_squares(r);
    let each = |i: usize| (squares[i] > 0.0).then(|| branch(r, squares[i], i));
    QuaternionCandidates {
        squares,
        chosen,
        branches: [each(0), each(1), each(2), each(3)],
    }
}

/// Matrix → quaternion by the largest-component method: the largest of w², x², y², z² (from
/// the diagonal) is rooted, the other three come from sums and differences of off-diagonal
/// entries divided by 4 times it. The result is unit; it may have w < 0 (q and −q are the
/// same rotation). Precondition: r is a rotation ([`crate::matrix::check_rotation`]).
///
/// ```
/// use maths3d::conversions::{matrix_to_quaternion, quaternion_to_matrix};
/// let q = glam::DQuat::from_axis_angle(glam::DVec3::ONE.normalize(), 2.0 * std::f64::consts::FRAC_PI_3);
/// let back = matrix_to_quaternion(quaternion_to_matrix(q)); // a tie: w² = x² = y² = z²
/// assert!((back.length() - 1.0).abs() < 1e-15);
/// assert!(back.abs_diff_eq(q, 1e-15) || back.abs_diff_eq(-q, 1e-15));
/// ```
pub fn matrix_to_quaternion(r: DMat3) -> DQuat {
    let (squares, chosen) = diagonal_squares(r);
    branch(r, squares[chosen], chosen)
}

/// `[w², x², y², z²]` from the diagonal, and the index of the largest (ties to the first).
fn diagonal_squares(r: DMat3) -> ([f64; 4], usize) {
    let m = course_rows(r);
    let (m11, m22, m33) = (m[0][0], m[1][1], m[2][2]);
    let squares = [
        (m11 + m22 + m33 + 1.0) / 4.0,
        (m11 - m22 - m33 + 1.0) / 4.0,
        (-m11 + m22 - m33 + 1.0) / 4.0,
        (-m11 - m22 + m33 + 1.0) / 4.0,
    ];
    let mut chosen = 0;
    for i in 1..4 {
        if squares[i] > squares[chosen] {
            chosen = i;
        }
    }
    (squares, chosen)
}

/// The quaternion of branch i (0 = w, 1 = x, 2 = y, 3 = z), whose square is `square` > 0:
/// that component is `√square`, the others are sums and differences of off-diagonal entries
/// divided by 4 times it. Normalized.
#[inline(never)]
fn branch(r: DMat3, square: f64, i: usize) -> DQuat {
    let m = course_rows(r);
    let (m12, m13, m21) = (m[0][1], m[0][2], m[1][0]);
    let (m23, m31, m32) = (m[1][2], m[2][0], m[2][1]);
    let v = square.sqrt();
    let k = 0.25 / v;
    let q = match i {
        0 => [v, (m23 - m32) * k, (m31 - m13) * k, (m12 - m21) * k],
        1 => [(m23 - m32) * k, v, (m12 + m21) * k, (m31 + m13) * k],
        2 => [(m31 - m13) * k, (m12 + m21) * k, v, (m23 + m32) * k],
        _ => [(m12 - m21) * k, (m31 + m13) * k, (m23 + m32) * k, v],
    };
    normalize(from_wxyz(q))
}

/// Matrix → canonical Euler angles, accurate at and near the poles.
///
/// - `p = atan2(−m32, √(m31² + m33²))`, not `asin(−m32)`, which loses half the digits
///   near ±90°.
/// - `h = atan2(m31, m33)`, the course's formula.
/// - b from the entries that stay large near the pole: `h − b = atan2(m21 − m13, m11 + m23)`
///   (these are (1 + sin p)·(sin, cos)(h − b)) when p ≥ 0, and
///   `h + b = atan2(−m21 − m13, m11 − m23)` ((1 − sin p)·(sin, cos)(h + b)) when p < 0.
///   The course's `b = atan2(m12, m22)` divides two entries of size cos p and loses accuracy.
/// - At the pole (|p| = π/2), b = 0 and h is that sum or difference.
///
/// Precondition: r is a rotation.
///
/// ```
/// use maths3d::conversions::{euler_to_matrix, matrix_to_euler};
/// use maths3d::Euler;
/// let e = matrix_to_euler(euler_to_matrix(Euler::from_degrees(30.0, 45.0, 60.0))).to_degrees();
/// for (a, b) in e.iter().zip([30.0, 45.0, 60.0]) { assert!((a - b).abs() < 1e-12); }
/// // gimbal lock: pitch 90° then bank −45° is heading 45° then pitch 90°, canonical (45, 90, 0)
/// let g = matrix_to_euler(euler_to_matrix(Euler::from_degrees(0.0, 90.0, -45.0))).to_degrees();
/// assert!((g[0] - 45.0).abs() < 1e-12 && (g[1] - 90.0).abs() < 1e-12 && g[2] == 0.0);
/// ```
pub fn matrix_to_euler(r: DMat3) -> Euler {
    let m = course_rows(r);
    let (m11, m13) = (m[0][0], m[0][2]);
    let (m21, m23) = (m[1][0], m[1][2]);
    let (m31, m32, m33) = (m[2][0], m[2][1], m[2][2]);
    let p = atan2(-m32, m31.hypot(m33)).clamp(-FRAC_PI_2, FRAC_PI_2);
    let h_minus_b = atan2(m21 - m13, m11 + m23);
    let h_plus_b = atan2(-m21 - m13, m11 - m23);
    if is_pole(p) {
        let h = if p > 0.0 { h_minus_b } else { h_plus_b };
        return Euler::new(wrap_pi(h), FRAC_PI_2.copysign(p), 0.0);
    }
    let h = atan2(m31, m33);
    let b = if p >= 0.0 {
        h - h_minus_b
    } else {
        h_plus_b - h
    };
    Euler::new(h, p, wrap_pi(b))
}

/// Quaternion → canonical Euler angles, directly (the half-angle method of Bernardes & Viollet,
/// 2022, derived for the course's order), accurate everywhere, for q or −q, unit or not.
///
/// With half angles, `w + x = (cos p/2 + sin p/2) cos((h − b)/2)`,
/// `y − z = (cos p/2 + sin p/2) sin((h − b)/2)`, `w − x = (cos p/2 − sin p/2) cos((h + b)/2)`,
/// `y + z = (cos p/2 − sin p/2) sin((h + b)/2)`. Hence
/// `p = 2 atan2(‖(w + x, y − z)‖, ‖(w − x, y + z)‖) − π/2`, and h, b from the two angles.
/// At the pole, b = 0. Precondition: q ≠ 0.
///
/// ```
/// use maths3d::conversions::{euler_to_quaternion, quaternion_to_euler};
/// use maths3d::Euler;
/// let q = euler_to_quaternion(Euler::from_degrees(30.0, 45.0, 60.0));
/// for qq in [q, -q] {
///     let e = quaternion_to_euler(qq).to_degrees();
///     for (a, b) in e.iter().zip([30.0, 45.0, 60.0]) { assert!((a - b).abs() < 1e-12); }
/// }
/// ```
pub fn quaternion_to_euler(q: DQuat) -> Euler {
    let q = normalize(q);
    let (u, v) = (q.w + q.x, q.y - q.z);
    let (s, t) = (q.w - q.x, q.y + q.z);
    let p = (2.0 * atan2(u.hypot(v), s.hypot(t)) - FRAC_PI_2).clamp(-FRAC_PI_2, FRAC_PI_2);
    let half_diff = atan2(v, u);
    let half_sum = atan2(t, s);
    if is_pole(p) {
        let h = if p > 0.0 {
            2.0 * half_diff
        } else {
            2.0 * half_sum
        };
        return Euler::new(wrap_pi(h), FRAC_PI_2.copysign(p), 0.0);
    }
    Euler::new(
        wrap_pi(half_sum + half_diff),
        p,
        wrap_pi(half_sum - half_diff),
    )
}
