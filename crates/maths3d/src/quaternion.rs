//! Quaternions `[w (x y z)]`, stored as glam's [`DQuat`]. A unit quaternion
//! `[cos(θ/2), sin(θ/2) n̂]` is the rotation by θ about the unit axis n̂; q and −q are the same
//! rotation. Products follow Hamilton; `a·b` rotates by b first, then by a.

use crate::angles::atan2;
use crate::error::MathError;
use crate::scaled;
use crate::trig::{sin_cos, sin_cos_product};
use glam::{DQuat, DVec3};

/// Builds a quaternion from the course's order `[w, x, y, z]`.
///
/// ```
/// let q = maths3d::quaternion::from_wxyz([1.0, 2.0, 3.0, 4.0]);
/// assert_eq!((q.w, q.x, q.y, q.z), (1.0, 2.0, 3.0, 4.0));
/// ```
pub fn from_wxyz(q: [f64; 4]) -> DQuat {
    DQuat::from_xyzw(q[1], q[2], q[3], q[0])
}

/// The course's order `[w, x, y, z]` (glam stores x, y, z, w).
///
/// ```
/// use maths3d::quaternion::{from_wxyz, to_wxyz};
/// assert_eq!(to_wxyz(from_wxyz([0.5, 0.1, 0.2, 0.3])), [0.5, 0.1, 0.2, 0.3]);
/// ```
pub fn to_wxyz(q: DQuat) -> [f64; 4] {
    [q.w, q.x, q.y, q.z]
}

/// `Err(ZeroQuaternion)` when every component is 0: such a q describes no rotation.
///
/// ```
/// use maths3d::quaternion::{check_nonzero, from_wxyz};
/// assert!(check_nonzero(from_wxyz([0.0; 4])).is_err());
/// assert!(check_nonzero(from_wxyz([0.0, 0.0, 0.0, 1e-300])).is_ok());
/// ```
pub fn check_nonzero(q: DQuat) -> Result<(), MathError> {
    if q.x == 0.0 && q.y == 0.0 && q.z == 0.0 && q.w == 0.0 {
        Err(MathError::ZeroQuaternion)
    } else {
        Ok(())
    }
}

/// The rotation by `angle` (radians) about `axis`: `[cos(θ/2), sin(θ/2) n̂]` with n̂ = axis/‖axis‖.
///
/// Precondition: axis non-zero (else `Err(ZeroVector)`); huge or subnormal axes are
/// directions like any other.
///
/// ```
/// use maths3d::quaternion::{from_axis_angle, to_wxyz};
/// let q = from_axis_angle(glam::DVec3::new(0.0, 2.0, 0.0), std::f64::consts::FRAC_PI_2).unwrap();
/// let s = std::f64::consts::FRAC_1_SQRT_2;
/// let e = [s, 0.0, s, 0.0];
/// for (a, b) in to_wxyz(q).iter().zip(e) { assert!((a - b).abs() < 1e-15); }
/// ```
pub fn from_axis_angle(axis: DVec3, angle: f64) -> Result<DQuat, MathError> {
    let n = scaled::unit(axis).ok_or(MathError::ZeroVector)?;
    let (s, c) = sin_cos(0.5 * angle);
    Ok(DQuat::from_xyzw(s * n.x, s * n.y, s * n.z, c))
}

/// Axis and angle of a rotation quaternion: `θ = 2 atan2(‖v‖, w)` in [0, 2π], `n̂ = v / ‖v‖`.
/// For the identity (v = 0) the axis is conventionally +x and θ = 0 (or 2π for [−1 0]).
///
/// Precondition: q non-zero (need not be unit).
///
/// ```
/// use maths3d::quaternion::{from_axis_angle, to_axis_angle};
/// let axis = glam::DVec3::new(1.0, 2.0, 2.0) / 3.0;
/// let (n, theta) = to_axis_angle(from_axis_angle(axis, 2.0).unwrap());
/// assert!(n.distance(axis) < 1e-15 && (theta - 2.0).abs() < 1e-15);
/// ```
pub fn to_axis_angle(q: DQuat) -> (DVec3, f64) {
    let v = q.xyz();
    let theta = 2.0 * atan2(scaled::length(v), q.w);
    (scaled::unit(v).unwrap_or(DVec3::X), theta)
}

/// `−q = [−w (−x −y −z)]`: the same angular displacement.
///
/// ```
/// use maths3d::quaternion::{negate, rotate_vector};
/// let q = glam::DQuat::from_rotation_y(0.5);
/// let v = glam::DVec3::new(1.0, 2.0, 3.0);
/// assert!(rotate_vector(negate(q), v).distance(rotate_vector(q, v)) < 1e-14);
/// ```
pub fn negate(q: DQuat) -> DQuat {
    -q
}

/// `‖q‖ = √(w² + x² + y² + z²)`, without overflow or underflow on the way: exact to an ulp for
/// subnormal entries and for entries up to 10³⁰⁸ (∞ only when ‖q‖ itself exceeds `f64::MAX`).
///
/// ```
/// let q = maths3d::quaternion::from_wxyz([1.0, 1.0, 1.0, 1.0]);
/// assert_eq!(maths3d::quaternion::norm(q), 2.0);
/// ```
pub fn norm(q: DQuat) -> f64 {
    let k = scaled::factor(q.length_squared());
    (q * k).length() / k
}

/// `q / ‖q‖`, for every finite non-zero q: when ‖q‖² would underflow (subnormal entries) or
/// overflow (entries past 10¹⁵⁴), q is first scaled by 2⁶⁰⁰ or 2⁻⁶⁰⁰ ([`crate::scaled`]), so that a
/// quaternion of entries 10⁻³¹⁰ or 10³⁰⁸ is a direction like any other. Precondition: q
/// non-zero (else NaN; the wasm layer checks it).
///
/// ```
/// use maths3d::quaternion::{from_wxyz, norm, normalize, to_wxyz};
/// assert!((norm(normalize(from_wxyz([3.0, 0.0, 4.0, 0.0]))) - 1.0).abs() < 1e-15);
/// let tiny = normalize(from_wxyz([3e-320, 0.0, 4e-320, 0.0])); // subnormal entries
/// assert!((to_wxyz(tiny)[2] - 0.8).abs() < 1e-3); // 4e-320 has few significant bits
/// let huge = normalize(from_wxyz([1e308, 1e308, 1e308, 1e308]));
/// assert_eq!(to_wxyz(huge), [0.5; 4]);
/// ```
pub fn normalize(q: DQuat) -> DQuat {
    let s = q * scaled::factor(q.length_squared());
    s / s.length()
}

/// The conjugate `q* = [w (−x −y −z)]`: the opposite displacement when q is unit.
///
/// ```
/// use maths3d::quaternion::{conjugate, multiply};
/// let q = glam::DQuat::from_rotation_x(0.9);
/// assert!(multiply(q, conjugate(q)).abs_diff_eq(glam::DQuat::IDENTITY, 1e-15));
/// ```
pub fn conjugate(q: DQuat) -> DQuat {
    q.conjugate()
}

/// The inverse `q⁻¹ = q* / ‖q‖²` (the deck writes `/‖q‖`: an erratum), computed as
/// `(q / ‖q‖)* / ‖q‖` so that it is finite whenever the result is. Precondition: q ≠ 0.
///
/// ```
/// use maths3d::quaternion::{from_wxyz, inverse, multiply};
/// let q = from_wxyz([1.0, 2.0, -1.0, 0.5]); // not unit
/// assert!(multiply(q, inverse(q)).abs_diff_eq(glam::DQuat::IDENTITY, 1e-15));
/// ```
pub fn inverse(q: DQuat) -> DQuat {
    // (q / ‖q‖)* / ‖q‖: no ‖q‖² to overflow or underflow on the way
    normalize(q).conjugate() / norm(q)
}

/// The Hamilton product `a·b = [w₁w₂ − v₁·v₂, w₁v₂ + w₂v₁ + v₁ × v₂]`. As rotations: b first,
/// then a. Not commutative; ‖ab‖ = ‖a‖‖b‖.
///
/// ```
/// use maths3d::quaternion::{from_wxyz, multiply, to_wxyz};
/// // i·j = k
/// let k = multiply(from_wxyz([0.0, 1.0, 0.0, 0.0]), from_wxyz([0.0, 0.0, 1.0, 0.0]));
/// assert_eq!(to_wxyz(k), [0.0, 0.0, 0.0, 1.0]);
/// ```
pub fn multiply(a: DQuat, b: DQuat) -> DQuat {
    a * b
}

/// Rotates v by q: `q [0 v] q⁻¹`, equal to `v · M` with M the course's matrix of q.
/// q need not be unit (its length cancels). Finite for every finite v whose rotated entries fit
/// in f64 (huge v is scaled by 2⁻⁶⁰⁰ on the way). Precondition: q ≠ 0.
///
/// ```
/// use maths3d::quaternion::rotate_vector;
/// // heading 90°: forward (+z) becomes right (+x)
/// let v = rotate_vector(glam::DQuat::from_rotation_y(std::f64::consts::FRAC_PI_2), glam::DVec3::Z);
/// assert!(v.distance(glam::DVec3::X) < 1e-15);
/// ```
pub fn rotate_vector(q: DQuat, v: DVec3) -> DVec3 {
    // entries past 10¹⁵⁴ would overflow on the way: rotate v · 2⁻⁶⁰⁰ and scale back
    let k = if v.length_squared() > f64::MAX {
        scaled::DOWN
    } else {
        1.0
    };
    (normalize(q) * (v * k)) / k
}

/// The displacement d from orientation a to orientation b: `d = b·a⁻¹`, so that `d·a = b`.
/// Precondition: a ≠ 0.
///
/// ```
/// use maths3d::quaternion::{difference, multiply};
/// let a = glam::DQuat::from_rotation_x(0.3);
/// let b = glam::DQuat::from_rotation_y(1.1);
/// assert!(multiply(difference(a, b), a).abs_diff_eq(b, 1e-15));
/// ```
pub fn difference(a: DQuat, b: DQuat) -> DQuat {
    b * inverse(a)
}

/// `a · b = w₁w₂ + x₁x₂ + y₁y₂ + z₁z₂`; for unit quaternions, `cos(Δθ/2)` up to sign,
/// where Δθ is the angle of the displacement from a to b.
///
/// ```
/// use maths3d::quaternion::dot;
/// let d = dot(glam::DQuat::IDENTITY, glam::DQuat::from_rotation_z(1.0));
/// assert!((d - 0.5f64.cos()).abs() < 1e-15);
/// ```
pub fn dot(a: DQuat, b: DQuat) -> f64 {
    a.dot(b)
}

/// The angle (radians, in [0, π]) of the shortest rotation from orientation a to orientation b:
/// `2 atan2(‖v‖, |w|)` of `d = b·a*` — the same for a or −a, b or −b.
/// Preconditions: a, b unit.
///
/// ```
/// use maths3d::quaternion::angle_between;
/// let a = glam::DQuat::from_rotation_y(0.25);
/// let b = glam::DQuat::from_rotation_y(1.0);
/// assert!((angle_between(a, b) - 0.75).abs() < 1e-15);
/// assert!((angle_between(a, -b) - 0.75).abs() < 1e-15);
/// ```
pub fn angle_between(a: DQuat, b: DQuat) -> f64 {
    let d = b * a.conjugate();
    2.0 * atan2(d.xyz().length(), d.w.abs())
}

/// The logarithm `log q = [ln‖q‖, α n̂]` with `q = ‖q‖[cos α, sin α n̂]`, α = atan2(‖v‖, w) in
/// [0, π]; for a unit quaternion, `[0, α n̂]`. For a real q ([w 0]) the vector part is 0 when
/// w > 0, and π·x̂ when w < 0 (any axis would do; x is the convention here).
/// Precondition: q ≠ 0.
///
/// ```
/// use maths3d::quaternion::{exp, log, to_wxyz};
/// let q = glam::DQuat::from_rotation_y(std::f64::consts::FRAC_PI_2);
/// let l = to_wxyz(log(q));
/// assert!(l[0].abs() < 1e-15 && (l[2] - std::f64::consts::FRAC_PI_4).abs() < 1e-15);
/// assert!(exp(log(q)).abs_diff_eq(q, 1e-15)); // exp is the inverse of log
/// ```
pub fn log(q: DQuat) -> DQuat {
    let v = q.xyz();
    let n = norm(q); // ∞ only past f64::MAX: see ln_norm
    let alpha = atan2(scaled::length(v), q.w);
    let a = if let Some(axis) = scaled::unit(v) {
        axis * alpha
    } else if q.w < 0.0 {
        DVec3::new(alpha, 0.0, 0.0)
    } else {
        DVec3::ZERO
    };
    DQuat::from_xyzw(a.x, a.y, a.z, ln_norm(q, n))
}

/// `ln ‖q‖`, also when ‖q‖ is beyond f64::MAX (entries near 10³⁰⁸): `e ln 2 + ln ‖q / 2ᵉ‖`.
fn ln_norm(q: DQuat, n: f64) -> f64 {
    if n.is_finite() {
        return n.ln();
    }
    (q * scaled::DOWN).length().ln() + 600.0 * core::f64::consts::LN_2
}

/// The exponential `exp [w, α n̂] = e^w [cos α, sin α n̂]`; `exp [0, 0] = [1, 0]` (never NaN).
///
/// ```
/// use maths3d::quaternion::exp;
/// assert_eq!(exp(glam::DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0)), glam::DQuat::IDENTITY);
/// ```
pub fn exp(p: DQuat) -> DQuat {
    let v = p.xyz();
    let alpha = scaled::length(v);
    let scale = p.w.exp();
    let (s, c) = sin_cos(alpha);
    let k = if alpha > 0.0 { s / alpha } else { 1.0 };
    let u = v * (k * scale);
    DQuat::from_xyzw(u.x, u.y, u.z, c * scale)
}

/// The power `qᵗ = exp(t log q)`: t times the displacement of q (a fraction when 0 < t < 1,
/// the reverse when t < 0). It depends on the sign of q: q and −q give different qᵗ. No
/// small-angle shortcut (the book's code returns q unchanged below 1.6°: a bug). Computed as
/// `‖q‖ᵗ [cos tα, sin tα n̂]` (α, n̂ as in [`log`]): a unit q gives a unit qᵗ for every finite t
/// (|t| up to f64::MAX); ‖q‖ᵗ beyond f64::MAX gives ±∞ entries, never NaN.
/// Precondition: q ≠ 0.
///
/// ```
/// use maths3d::quaternion::pow;
/// let q = glam::DQuat::from_rotation_y(0.9);
/// assert!(pow(q, 1.0 / 3.0).abs_diff_eq(glam::DQuat::from_rotation_y(0.3), 1e-15));
/// assert!(pow(q, 2.0).abs_diff_eq(q * q, 1e-15));
/// ```
pub fn pow(q: DQuat, t: f64) -> DQuat {
    let v = q.xyz();
    let alpha = atan2(scaled::length(v), q.w);
    let axis = scaled::unit(v).unwrap_or(DVec3::X); // a real q: log's convention, π about x
    let (s, c) = sin_cos_product(t, alpha);
    let scale = (t * ln_norm(q, norm(q))).exp();
    // ‖q‖ᵗ past f64::MAX: ±∞ where the direction has a component, 0 (not NaN) where it has none
    let times = |x: f64| if x == 0.0 { x } else { x * scale };
    DQuat::from_xyzw(
        times(s * axis.x),
        times(s * axis.y),
        times(s * axis.z),
        times(c),
    )
}
