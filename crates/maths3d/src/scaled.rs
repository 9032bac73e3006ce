//! Lengths, normalizations and products that neither overflow nor underflow on the way: a
//! vector of entries 10³⁰⁰ has a length, and one of subnormal entries a direction. The
//! result is ∞ only when the exact value itself is beyond `f64::MAX`.
//!
//! Method: scale by a power of two (exact) that brings the largest entry near 1, compute,
//! then scale back.

use glam::DVec3;

/// The binary exponent e of x ≠ 0 finite, such that `2ᵉ ≤ |x| < 2ᵉ⁺¹` (subnormals included).
///
/// ```
/// use maths3d::scaled::exponent;
/// assert_eq!(exponent(1.0), 0);
/// assert_eq!(exponent(-3.0), 1);
/// assert_eq!(exponent(f64::MIN_POSITIVE / 4.0), -1024);
/// ```
pub fn exponent(x: f64) -> i32 {
    let biased = ((x.to_bits() >> 52) & 0x7ff) as i32;
    if biased == 0 {
        // subnormal: 2⁵⁴ x is normal
        return exponent(x * 18_014_398_509_481_984.0) - 54;
    }
    biased - 1023
}

/// `x · 2ⁿ`, exact unless the result overflows (±∞) or falls into the subnormals (rounded).
///
/// ```
/// use maths3d::scaled::ldexp;
/// assert_eq!(ldexp(3.0, 4), 48.0);
/// assert_eq!(ldexp(1.0, -1074), 5e-324);
/// assert_eq!(ldexp(1.5, 2000), f64::INFINITY);
/// ```
pub fn ldexp(mut x: f64, mut n: i32) -> f64 {
    let step = |k: i32| f64::from_bits(((1023 + k) as u64) << 52);
    while n > 1000 {
        x *= step(1000);
        n -= 1000;
        if x.is_infinite() {
            return x;
        }
    }
    while n < -1000 {
        x *= step(-1000);
        n += 1000;
    }
    x * step(n)
}

/// The power of two 2⁻ᵉ that brings the largest |entry| of `entries` into [1, 2), as the
/// exponent e; `None` when every entry is 0.
///
/// ```
/// assert_eq!(maths3d::scaled::scale_exponent(&[3.0, -0.5]), Some(1));
/// assert_eq!(maths3d::scaled::scale_exponent(&[0.0, -0.0]), None);
/// ```
pub fn scale_exponent(entries: &[f64]) -> Option<i32> {
    let m = entries.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    (m > 0.0).then(|| exponent(m))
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
    let l2 = v.length_squared();
    if (f64::MIN_POSITIVE..=f64::MAX).contains(&l2) {
        return l2.sqrt();
    }
    match scale_exponent(&v.to_array()) {
        None => 0.0,
        Some(e) => ldexp(ldexp_vec(v, -e).length(), e),
    }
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
    let l2 = v.length_squared();
    if (f64::MIN_POSITIVE..=f64::MAX).contains(&l2) {
        return Some(v / l2.sqrt());
    }
    let e = scale_exponent(&v.to_array())?;
    let s = ldexp_vec(v, -e);
    Some(s / s.length())
}

/// `v · 2ⁿ`, entry by entry.
pub fn ldexp_vec(v: DVec3, n: i32) -> DVec3 {
    DVec3::new(ldexp(v.x, n), ldexp(v.y, n), ldexp(v.z, n))
}
