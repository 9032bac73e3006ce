//! Interpolation: lerp of numbers and points, of angles (naive and wrapped), and of
//! orientations (slerp, nlerp). t = 0 gives the start, t = 1 the end; t outside [0, 1]
//! extrapolates.

use crate::angles::wrap_pi;
use crate::euler::Euler;
use crate::quaternion::normalize;
use crate::trig::{sin, sin_cos_inline};
use glam::{DQuat, DVec3};

/// Below this angle ω between the two quaternions (radians), slerp falls back to nlerp:
/// the two differ by less than ω³ ≈ 10⁻¹⁸ there, and sin ω no longer divides safely at 0.
pub const SLERP_NLERP_BELOW: f64 = 1e-6;

/// `lerp(a, b, t) = a + t (b − a)`.
///
/// ```
/// assert_eq!(maths3d::interpolation::lerp(2.0, 4.0, 0.25), 2.5);
/// ```
pub fn lerp(a: f64, b: f64, t: f64) -> f64 {
    a + t * (b - a)
}

/// `lerp(a, b, t) = (1 − t) a + t b` for points: the point at fraction t of segment [a, b].
///
/// ```
/// use glam::DVec3;
/// let m = maths3d::interpolation::lerp_point(DVec3::ZERO, DVec3::new(2.0, 4.0, 6.0), 0.5);
/// assert_eq!(m, DVec3::new(1.0, 2.0, 3.0));
/// ```
pub fn lerp_point(a: DVec3, b: DVec3, t: f64) -> DVec3 {
    a * (1.0 - t) + b * t
}

/// The naive angle lerp `θ₀ + t (θ₁ − θ₀)`: from 720° to 45° it turns the long way, twice.
///
/// ```
/// use maths3d::interpolation::lerp_angle_naive;
/// use maths3d::angles::radians;
/// let mid = lerp_angle_naive(radians(720.0), radians(45.0), 0.5);
/// assert!((mid - radians(382.5)).abs() < 1e-12);
/// ```
pub fn lerp_angle_naive(a0: f64, a1: f64, t: f64) -> f64 {
    lerp(a0, a1, t)
}

/// The wrapped angle lerp `θ₀ + t · wrapPi(θ₁ − θ₀)`: the short way round, at most 180°.
///
/// ```
/// use maths3d::interpolation::lerp_angle_wrapped;
/// use maths3d::angles::{radians, wrap_pi};
/// // −170° → 170° goes through ±180°, not through 0°
/// let mid = lerp_angle_wrapped(radians(-170.0), radians(170.0), 0.5);
/// assert!((wrap_pi(mid) - radians(180.0)).abs() < 1e-12);
/// ```
pub fn lerp_angle_wrapped(a0: f64, a1: f64, t: f64) -> f64 {
    a0 + t * wrap_pi(a1 - a0)
}

/// Naive Euler lerp, angle by angle: `θ₀ + t (θ₁ − θ₀)` for h, p and b.
///
/// ```
/// use maths3d::interpolation::lerp_euler_naive;
/// use maths3d::Euler;
/// // 720° → 45°: the naive way turns back through 382,5° at mid-course
/// let e = lerp_euler_naive(Euler::from_degrees(720.0, 0.0, 0.0), Euler::from_degrees(45.0, 0.0, 0.0), 0.5);
/// assert!((e.to_degrees()[0] - 382.5).abs() < 1e-12);
/// ```
pub fn lerp_euler_naive(e0: Euler, e1: Euler, t: f64) -> Euler {
    Euler::new(
        lerp_angle_naive(e0.h, e1.h, t),
        lerp_angle_naive(e0.p, e1.p, t),
        lerp_angle_naive(e0.b, e1.b, t),
    )
}

/// Wrapped Euler lerp, angle by angle, each the short way (gimbal lock is still there).
///
/// ```
/// use maths3d::interpolation::lerp_euler_wrapped;
/// use maths3d::Euler;
/// let e = lerp_euler_wrapped(Euler::from_degrees(-170.0, 0.0, 0.0), Euler::from_degrees(170.0, 0.0, 0.0), 0.25);
/// assert!((e.to_degrees()[0] + 175.0).abs() < 1e-12);
/// ```
pub fn lerp_euler_wrapped(e0: Euler, e1: Euler, t: f64) -> Euler {
    Euler::new(
        lerp_angle_wrapped(e0.h, e1.h, t),
        lerp_angle_wrapped(e0.p, e1.p, t),
        lerp_angle_wrapped(e0.b, e1.b, t),
    )
}

/// The weights of slerp: `k₀ = sin((1 − t)ω) / sin ω`, `k₁ = sin(tω) / sin ω`, so that the point
/// at fraction t of an arc of angle ω (radians) between unit vectors v₀ and v₁ is
/// `k₀ v₀ + k₁ v₁` — in the plane as on the 4D sphere of quaternions.
/// Precondition: 0 < ω < π.
///
/// ```
/// use maths3d::interpolation::slerp_weights;
/// let (k0, k1) = slerp_weights(std::f64::consts::FRAC_PI_2, 0.5);
/// let s = std::f64::consts::FRAC_1_SQRT_2;
/// assert!((k0 - s).abs() < 1e-15 && (k1 - s).abs() < 1e-15); // sin 45° / sin 90°
/// ```
pub fn slerp_weights(omega: f64, t: f64) -> (f64, f64) {
    weights(omega, 1.0 / sin(omega), t)
}

#[inline(always)]
fn weights(omega: f64, inv_sin_omega: f64, t: f64) -> (f64, f64) {
    (
        sin_cos_inline((1.0 - t) * omega).0 * inv_sin_omega,
        sin_cos_inline(t * omega).0 * inv_sin_omega,
    )
}

/// The arc slerp walks: both ends unit, `q1` signed for the chosen way, and the angle ω.
#[derive(Clone, Copy, Debug)]
pub struct Arc {
    pub q0: DQuat,
    pub q1: DQuat,
    /// The angle between q0 and q1 on the 4D unit sphere, in [0, π].
    pub omega: f64,
    /// 1 / sin ω, computed once for the whole arc.
    inv_sin_omega: f64,
}

impl Arc {
    /// The arc from q0 to q1 (normalized); the short way flips q1 when `q0 · q1 < 0`, the long
    /// way when `q0 · q1 > 0`. Precondition: q0, q1 ≠ 0.
    ///
    /// ```
    /// use maths3d::interpolation::Arc;
    /// use glam::DQuat;
    /// let q1 = DQuat::from_rotation_y(1.0);
    /// let arc = Arc::new(DQuat::IDENTITY, -q1, false); // −q1: the same orientation
    /// assert!(arc.q1.abs_diff_eq(q1, 1e-15)); // flipped back for the short way
    /// assert!((arc.omega - 0.5).abs() < 1e-15); // the 4D angle is half the rotation's
    /// ```
    pub fn new(q0: DQuat, q1: DQuat, long_way: bool) -> Arc {
        let q0 = normalize(q0);
        let mut q1 = normalize(q1);
        let d = q0.dot(q1);
        if (d < 0.0) != long_way && d != 0.0 {
            q1 = -q1;
        }
        // ω = 2 atan2(‖q1 − q0‖, ‖q1 + q0‖): accurate for every angle, unlike acos(q0 · q1).
        let omega = 2.0 * (q1 - q0).length().atan2((q1 + q0).length());
        Arc {
            q0,
            q1,
            omega,
            inv_sin_omega: 1.0 / sin(omega),
        }
    }

    /// The unit quaternion at parameter t: `k₀ q0 + k₁ q1` with `k₀ = sin((1 − t)ω) / sin ω`,
    /// `k₁ = sin(tω) / sin ω`; for ω below [`SLERP_NLERP_BELOW`], the normalized lerp.
    ///
    /// ```
    /// use maths3d::interpolation::Arc;
    /// use glam::DQuat;
    /// let arc = Arc::new(DQuat::IDENTITY, DQuat::from_rotation_x(1.0), false);
    /// assert!(arc.at(0.25).abs_diff_eq(DQuat::from_rotation_x(0.25), 1e-15));
    /// ```
    #[inline]
    pub fn at(&self, t: f64) -> DQuat {
        if self.omega < SLERP_NLERP_BELOW {
            return normalize(self.q0 * (1.0 - t) + self.q1 * t);
        }
        let (k0, k1) = weights(self.omega, self.inv_sin_omega, t);
        normalize(self.q0 * k0 + self.q1 * k1)
    }
}

/// Spherical linear interpolation, the short way: `slerp(q0, q1, t) = (q1 q0⁻¹)ᵗ q0`,
/// computed as `k₀ q0 + k₁ q1` on the 4D arc (see [`Arc::at`]). Constant angular speed;
/// `slerp(q, −q, t) = q` (never NaN); t outside [0, 1] extrapolates. Unit result.
/// Preconditions: q0, q1 ≠ 0 (they are normalized first).
///
/// ```
/// use maths3d::interpolation::slerp;
/// use glam::DQuat;
/// use std::f64::consts::FRAC_PI_2;
/// let half = slerp(DQuat::IDENTITY, DQuat::from_rotation_y(FRAC_PI_2), 0.5);
/// assert!(half.abs_diff_eq(DQuat::from_rotation_y(FRAC_PI_2 / 2.0), 1e-15));
/// let q = DQuat::from_rotation_x(1.0);
/// assert!(slerp(q, -q, 0.3).abs_diff_eq(q, 1e-15));
/// ```
pub fn slerp(q0: DQuat, q1: DQuat, t: f64) -> DQuat {
    Arc::new(q0, q1, false).at(t)
}

/// Slerp the long way round (the sign of q1 chosen so that `q0 · q1 ≤ 0`): the same two
/// orientations, joined by the other arc, of angle 2π − Δθ.
///
/// ```
/// use maths3d::interpolation::slerp_long;
/// use glam::DQuat;
/// let half = slerp_long(DQuat::IDENTITY, DQuat::from_rotation_y(1.0), 0.5);
/// // the long way turns by 2π − 1 rad the other way: half of it is 0.5 − π
/// let expected = DQuat::from_rotation_y(0.5 - std::f64::consts::PI);
/// assert!(half.abs_diff_eq(expected, 1e-14) || half.abs_diff_eq(-expected, 1e-14));
/// ```
pub fn slerp_long(q0: DQuat, q1: DQuat, t: f64) -> DQuat {
    Arc::new(q0, q1, true).at(t)
}

/// Normalized lerp, the short way: `((1 − t) q0 + t q1) / ‖(1 − t) q0 + t q1‖` with q1 negated
/// when `q0 · q1 < 0`. Same path as slerp, not the same speed (fast in the middle).
/// Preconditions: q0, q1 ≠ 0.
///
/// ```
/// use maths3d::interpolation::{nlerp, slerp};
/// use glam::DQuat;
/// let (a, b) = (DQuat::IDENTITY, DQuat::from_rotation_z(2.0));
/// assert!(nlerp(a, b, 0.5).abs_diff_eq(slerp(a, b, 0.5), 1e-15)); // same at the middle
/// assert!(!nlerp(a, b, 0.25).abs_diff_eq(slerp(a, b, 0.25), 1e-3)); // not elsewhere
/// ```
pub fn nlerp(q0: DQuat, q1: DQuat, t: f64) -> DQuat {
    let q0 = normalize(q0);
    let mut q1 = normalize(q1);
    if q0.dot(q1) < 0.0 {
        q1 = -q1;
    }
    normalize(q0 * (1.0 - t) + q1 * t)
}
