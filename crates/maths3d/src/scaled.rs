//! Lengths and directions that neither overflow nor underflow on the way: a vector of entries
//! 10³⁰⁰ has a length, and one of subnormal entries a direction. A result is ∞ only when the
//! exact value itself is beyond `f64::MAX`.
//!
//! Method: when the squared length is out of range (∞, or below the smallest normal), scale by
//! 2⁻⁶⁰⁰ or 2⁶⁰⁰ (exact), compute, and scale back. One step is enough for every finite vector
//! of 3 or 4 entries: 2⁻⁶⁰⁰ brings f64::MAX to 10¹²⁷, 2⁶⁰⁰ brings 5 · 10⁻³²⁴ to 10⁻¹⁴³.

use glam::DVec3;

/// 2⁶⁰⁰.
pub const UP: f64 = 4.149515568880993e180;
/// 2⁻⁶⁰⁰.
pub const DOWN: f64 = 2.409919865102884e-181;

/// The factor (1, 2⁻⁶⁰⁰ or 2⁶⁰⁰) that brings a squared length `l2` into the normal range.
#[inline]
pub fn factor(l2: f64) -> f64 {
    if l2 > f64::MAX {
        DOWN
    } else if l2 < f64::MIN_POSITIVE {
        UP
    } else {
        1.0
    }
}

/// `‖v‖`, without overflow or underflow: finite whenever ‖v‖ ≤ `f64::MAX`.
///
/// ```
/// use maths3d::scaled::length;
/// use glam::DVec3;
/// assert_eq!(length(DVec3::new(3e300, 0.0, 4e300)), 5e300);
/// assert_eq!(length(DVec3::new(3e-320, 0.0, 4e-320)), 5e-320);
/// ```
pub fn length(v: DVec3) -> f64 {
    let k = factor(v.length_squared());
    (v * k).length() / k
}

/// `v / ‖v‖`, for every finite non-zero v (subnormal or huge entries included); `None` for
/// the zero vector.
///
/// ```
/// use maths3d::scaled::unit;
/// use glam::DVec3;
/// assert_eq!(unit(DVec3::new(0.0, 1e308, 0.0)), Some(DVec3::Y));
/// assert_eq!(unit(DVec3::new(0.0, 0.0, -5e-324)), Some(-DVec3::Z));
/// assert_eq!(unit(DVec3::ZERO), None);
/// ```
pub fn unit(v: DVec3) -> Option<DVec3> {
    let s = v * factor(v.length_squared());
    let l = s.length();
    (l > 0.0).then(|| s / l)
}
