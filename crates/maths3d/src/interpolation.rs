//! Interpolation: lerp of numbers and points, of angles (naive and wrapped), and of
//! orientations (slerp, nlerp). t = 0 gives the start, t = 1 the end; t outside [0, 1]
//! extrapolates.

use crate::angles::wrap_pi;
use crate::euler::Euler;
use crate::quaternion::normalize;
use crate::trig::{sin, sin_cos_product, sin_cos_product_inline};
use core::f64::consts::FRAC_PI_2;
use glam::{DQuat, DVec3};

/// Below this angle ω (radians), [`slerp_weights`] replaces `sin x / x` by its series
/// `1 − x²/6` (exact to 10⁻²⁶ there): ω = 0 and subnormal ω then give the lerp weights
/// `(1 − t, t)` rather than 0/0. (Slerp itself needs no fallback: see [`Arc::at`].)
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
///
/// Total on finite input with 0 ≤ ω < π: at ω = 0 (and below [`SLERP_NLERP_BELOW`]) the
/// weights are their limit `k = a · sinc(aω) / sinc(ω)` (a = 1 − t or t), which is `(1 − t, t)` at
/// ω = 0; t outside [0, 1] extrapolates, also for |t| up to `f64::MAX`. As ω nears π the
/// weights grow like 1 / sin ω (about 8 · 10¹⁵ at the double nearest π): the ends are then
/// nearly opposite and `k₀ v₀ + k₁ v₁` cancels, which is why [`Arc`] does not use them.
///
/// ```
/// use maths3d::interpolation::slerp_weights;
/// let (k0, k1) = slerp_weights(std::f64::consts::FRAC_PI_2, 0.5);
/// let s = std::f64::consts::FRAC_1_SQRT_2;
/// assert!((k0 - s).abs() < 1e-15 && (k1 - s).abs() < 1e-15); // sin 45° / sin 90°
/// assert_eq!(slerp_weights(0.0, 0.25), (0.75, 0.25)); // the limit: lerp's weights
/// ```
pub fn slerp_weights(omega: f64, t: f64) -> (f64, f64) {
    if omega.abs() < SLERP_NLERP_BELOW {
        let sinc = |x: f64| {
            if x.abs() < SLERP_NLERP_BELOW {
                1.0 - x * x / 6.0
            } else {
                sin(x) / x
            }
        };
        let k = |a: f64| a * (sinc(a * omega) / sinc(omega));
        return (k(1.0 - t), k(t));
    }
    let inv_sin_omega = 1.0 / sin(omega);
    (
        sin_cos_product(1.0 - t, omega).0 * inv_sin_omega,
        sin_cos_product(t, omega).0 * inv_sin_omega,
    )
}

/// The arc slerp walks: both ends unit, `q1` signed for the chosen way, the angle ω, and the
/// unit tangent u at q0 (the direction of q1 seen from q0, perpendicular to q0 in 4D).
#[derive(Clone, Copy, Debug)]
pub struct Arc {
    pub q0: DQuat,
    pub q1: DQuat,
    /// The angle between q0 and q1 on the 4D unit sphere, in [0, π].
    pub omega: f64,
    /// `(q1 − (q0 · q1) q0) / ‖…‖`, so that `q1 = cos ω q0 + sin ω u`.
    tangent: DQuat,
}

/// Below this length the tangent of a long-way arc is no direction at all (q1 = −q0 up to
/// rounding): [`Arc::new`] then takes the stated one.
const NO_TANGENT: f64 = 4.0 * f64::EPSILON;

impl Arc {
    /// The arc from q0 to q1 (normalized); the short way flips q1 when `q0 · q1 < 0`, the long
    /// way when `q0 · q1 > 0`. Precondition: q0, q1 ≠ 0.
    ///
    /// Equal orientations (q1 = ±q0, up to rounding) have a short way of angle 0 (slerp stays
    /// at q0) and a long way that is a half great circle of the 4D sphere, from q0 to −q0,
    /// along which any tangent would do. The long way then takes, by convention, the full turn
    /// about the upright y axis (the heading axis): `u = [0 (0 1 0)] · q0`, so that
    /// `slerp_long(q, q, t) = [cos πt (0 sin πt 0)] · q`, the orientation q turned by 2πt about
    /// y (t = ½: heading + 180°; t = 1: −q, the same orientation as q).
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
        let (minus, plus) = (q1 - q0, q1 + q0);
        let omega = 2.0 * minus.length().atan2(plus.length());
        // q1 − (q0 · q1) q0, from whichever of q1 ∓ q0 is the smaller: no cancellation
        let near = if omega <= FRAC_PI_2 { minus } else { plus };
        let perp = near - q0 * near.dot(q0);
        let none = if omega > FRAC_PI_2 {
            perp.length() < NO_TANGENT
        } else {
            perp == DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0) // ω = 0: the tangent is never used
        };
        let tangent = if none {
            DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0) * q0
        } else {
            normalize(perp)
        };
        Arc {
            q0,
            q1,
            omega,
            tangent,
        }
    }

    /// The unit quaternion at parameter t: `cos(tω) q0 + sin(tω) u`, the same point as
    /// `k₀ q0 + k₁ q1` with the weights of [`slerp_weights`], without their division by sin ω:
    /// exact at ω = 0, ω = π and every angle between, for every finite t.
    ///
    /// ```
    /// use maths3d::interpolation::Arc;
    /// use glam::DQuat;
    /// let arc = Arc::new(DQuat::IDENTITY, DQuat::from_rotation_x(1.0), false);
    /// assert!(arc.at(0.25).abs_diff_eq(DQuat::from_rotation_x(0.25), 1e-15));
    /// ```
    #[inline]
    pub fn at(&self, t: f64) -> DQuat {
        let (s, c) = sin_cos_product_inline(t, self.omega);
        normalize(self.q0 * c + self.tangent * s)
    }
}

/// Spherical linear interpolation, the short way: `slerp(q0, q1, t) = (q1 q0⁻¹)ᵗ q0`,
/// computed on the 4D arc (see [`Arc::at`]). Constant angular speed; `slerp(q, ±q, t) = q`
/// (never NaN); t outside [0, 1] extrapolates, for every finite t. Unit result.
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
/// orientations, joined by the other arc, of angle 2π − Δθ. Between equal orientations
/// (q1 = ±q0) the long way is the full turn about the upright y axis:
/// `slerp_long(q, q, t) = [cos πt (0 sin πt 0)] · q` (see [`Arc::new`]). Unit result for every
/// finite t. Preconditions: q0, q1 ≠ 0.
///
/// ```
/// use maths3d::interpolation::slerp_long;
/// use glam::DQuat;
/// let half = slerp_long(DQuat::IDENTITY, DQuat::from_rotation_y(1.0), 0.5);
/// // the long way turns by 2π − 1 rad the other way: half of it is 0.5 − π
/// let expected = DQuat::from_rotation_y(0.5 - std::f64::consts::PI);
/// assert!(half.abs_diff_eq(expected, 1e-14) || half.abs_diff_eq(-expected, 1e-14));
/// // equal orientations: half of the full turn about y is heading 180°
/// let q = DQuat::from_rotation_x(0.3);
/// let turned = DQuat::from_rotation_y(std::f64::consts::PI) * q;
/// assert!(slerp_long(q, q, 0.5).abs_diff_eq(turned, 1e-15));
/// ```
pub fn slerp_long(q0: DQuat, q1: DQuat, t: f64) -> DQuat {
    Arc::new(q0, q1, true).at(t)
}

/// Normalized lerp, the short way: `((1 − t) q0 + t q1) / ‖(1 − t) q0 + t q1‖` with q1 negated
/// when `q0 · q1 < 0`. Same path as slerp, not the same speed (fast in the middle). t outside
/// [0, 1] extrapolates along the same great circle (towards q1 − q0 as |t| grows), for every
/// finite t; nlerp(q, ±q, t) = q. Preconditions: q0, q1 ≠ 0.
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
    nlerp_unit(q0, q1, t)
}

/// [`nlerp`] of ends already unit and with `q0 · q1 ≥ 0` (the short way chosen), as an
/// [`Arc`] holds them: the batch of nlerp samples calls it without normalizing its ends again.
///
/// ```
/// use maths3d::interpolation::{nlerp, nlerp_unit, Arc};
/// use glam::DQuat;
/// let (a, b) = (DQuat::from_rotation_x(0.5), -DQuat::from_rotation_y(2.5));
/// let arc = Arc::new(a, b, false);
/// assert_eq!(nlerp_unit(arc.q0, arc.q1, 0.3), nlerp(a, b, 0.3));
/// ```
#[inline(never)] // one copy, shared by the scalar export and the batch
pub fn nlerp_unit(q0: DQuat, q1: DQuat, t: f64) -> DQuat {
    if t.abs() <= 1.0 {
        return normalize(q0 * (1.0 - t) + q1 * t);
    }
    // the same direction divided by |t|, which cannot overflow: q0 / |t| ± (q1 − q0)
    normalize(q0 * (1.0 / t.abs()) + (q1 - q0) * t.signum())
}
