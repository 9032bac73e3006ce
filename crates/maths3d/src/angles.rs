//! Angles: the course's `atan2`, `wrapPi`, degree/radian conversion and clamped inverse
//! trigonometric functions.
//!
//! Everything is in radians; degrees exist only at the user interface.

use crate::trig::quarter_turns;
use core::f64::consts::{FRAC_PI_2, PI, TAU};

/// Angles closer than this to ±π/2 are treated as exactly ±π/2 where a canonical form asks
/// for a test `|p| = 90°` (four units in the last place of π/2, about 8.9 × 10⁻¹⁶ rad).
pub const POLE_TOLERANCE: f64 = 4.0 * f64::EPSILON;

/// The angle of the point (x, y) from the +x axis, in radians, in (−π, π].
///
/// Follows the course's case table: `atan2(0, 0) = 0`; `+π/2` on the positive y axis;
/// `−π/2` on the negative y axis; `arctan(y/x)` for x > 0; `arctan(y/x) + π` for x < 0 and
/// y ≥ 0; `arctan(y/x) − π` for x < 0 and y < 0. Two details differ from the C library's
/// `atan2`: the result is never −π (due west is +π, also for y = −0), and both zeros give +0.
///
/// Precondition: x and y finite.
///
/// ```
/// use maths3d::angles::atan2;
/// use std::f64::consts::PI;
/// assert_eq!(atan2(0.0, 0.0), 0.0);
/// assert_eq!(atan2(-0.0, -1.0), PI); // due west is +π, even with a negative zero
/// let (x, y) = (-3.0_f64, -4.0_f64);
/// let a = atan2(y, x);
/// // defining identity: (x, y) = r (cos a, sin a)
/// assert!((5.0 * a.cos() - x).abs() < 1e-12 && (5.0 * a.sin() - y).abs() < 1e-12);
/// ```
pub fn atan2(y: f64, x: f64) -> f64 {
    if x == 0.0 && y == 0.0 {
        return 0.0;
    }
    let a = y.atan2(x);
    if a <= -PI {
        PI
    } else {
        a
    }
}

/// Wraps an angle into (−π, π]: `a − 2π ⌊(a + π) / 2π⌋`, with −π mapped to +π.
///
/// An angle already in (−π, π] is returned unchanged, bit for bit, so wrapping is idempotent.
/// From 10⁶ rad on the reduction is exact (Payne–Hanek, as in [`crate::trig`]): wrapPi(10³⁰⁸)
/// is the true angle of 10³⁰⁸ rad on the circle, within 10⁻¹⁵.
/// `wrap_pi(π) = π` and `wrap_pi(−π) = π` (the book's code returns −π: a bug).
///
/// Precondition: `a` finite.
///
/// ```
/// use maths3d::angles::wrap_pi;
/// use std::f64::consts::PI;
/// assert_eq!(wrap_pi(PI), PI);
/// assert_eq!(wrap_pi(-PI), PI);
/// let a = 7.0;
/// let w = wrap_pi(a);
/// // defining identity: same angle, modulo a whole number of turns
/// let turns = (a - w) / (2.0 * PI);
/// assert!((turns - turns.round()).abs() < 1e-12 && w > -PI && w <= PI);
/// ```
pub fn wrap_pi(a: f64) -> f64 {
    if a > -PI && a <= PI {
        return a;
    }
    let w = if a.abs() < EXACT_WRAP_FROM {
        a - TAU * ((a + PI) / TAU).floor()
    } else {
        wrap_huge(a)
    };
    if w <= -PI {
        w + TAU
    } else if w > PI {
        w - TAU
    } else {
        w
    }
}

/// From this |a| on (radians), [`wrap_pi`] reduces exactly (the bits of 2/π) rather than with
/// `a − 2π⌊…⌋`, whose rounding error grows like |a| · 10⁻¹⁶ (it would be 10²⁹² at 10³⁰⁸).
const EXACT_WRAP_FROM: f64 = 1e6;

/// `a` modulo 2π for |a| ≥ [`EXACT_WRAP_FROM`], from its exact quarter turns: `a = kπ/2 + r`.
#[cold]
fn wrap_huge(a: f64) -> f64 {
    let (k, r) = quarter_turns(a);
    match k {
        0 => r,
        1 => FRAC_PI_2 + r,
        2 if r > 0.0 => r - PI,
        2 => PI + r,
        _ => r - FRAC_PI_2,
    }
}

/// `a + b` as an angle: the plain sum while both are below 10⁶ rad, else the sum of their
/// [`wrap_pi`]s (the same angle modulo 2π), so that a half turn added to 10²² rad is not
/// rounded away and the sum of two angles near 10³⁰⁸ does not overflow. Precondition: finite.
///
/// ```
/// use maths3d::angles::{angle_sum, wrap_pi};
/// use std::f64::consts::PI;
/// assert_eq!(angle_sum(1.0, PI), 1.0 + PI);
/// let a = angle_sum(1e22, PI); // 1e22 + π would round to 1e22
/// assert!((wrap_pi(a - PI) - wrap_pi(1e22)).abs() < 1e-15);
/// assert!(angle_sum(1e308, 1e308).is_finite());
/// ```
#[inline(never)] // shared by every canonical form
pub fn angle_sum(a: f64, b: f64) -> f64 {
    if a.abs() < EXACT_WRAP_FROM && b.abs() < EXACT_WRAP_FROM {
        a + b
    } else {
        wrap_pi(a) + wrap_pi(b)
    }
}

/// `a` wrapped into [0, 2π): the same angle, for every finite a (exact reduction past 10⁶).
///
/// ```
/// use maths3d::angles::wrap_two_pi;
/// use std::f64::consts::{PI, TAU};
/// assert_eq!(wrap_two_pi(-PI / 2.0), 1.5 * PI);
/// let w = wrap_two_pi(1e308);
/// assert!((0.0..TAU).contains(&w));
/// ```
pub fn wrap_two_pi(a: f64) -> f64 {
    let w = if a.abs() < EXACT_WRAP_FROM {
        a - TAU * (a / TAU).floor()
    } else {
        let w = wrap_pi(a);
        if w < 0.0 {
            w + TAU
        } else {
            w
        }
    };
    if (0.0..TAU).contains(&w) {
        w
    } else {
        0.0
    }
}

/// The whole number of turns k such that `wrap_pi(a) = a + 2πk` (k > 0 when turns are added),
/// saturated to the range of i64 (|a| past 5.8 · 10¹⁹ rad).
///
/// ```
/// use maths3d::angles::{turns_to_wrap, wrap_pi};
/// use std::f64::consts::PI;
/// let a = -3.0 * PI; // −540°: one turn added gives −180°, two give +180°
/// assert_eq!(turns_to_wrap(a), 2);
/// assert!((a + 2.0 * 2.0 * PI - wrap_pi(a)).abs() < 1e-12);
/// ```
pub fn turns_to_wrap(a: f64) -> i64 {
    ((wrap_pi(a) - a) / TAU).round() as i64
}

/// Degrees → radians: `x · π / 180`.
///
/// ```
/// assert_eq!(maths3d::angles::radians(180.0), std::f64::consts::PI);
/// ```
pub fn radians(degrees: f64) -> f64 {
    degrees.to_radians()
}

/// Radians → degrees: `x · 180 / π`.
///
/// ```
/// assert_eq!(maths3d::angles::degrees(std::f64::consts::PI), 180.0);
/// ```
pub fn degrees(radians: f64) -> f64 {
    radians.to_degrees()
}

/// `asin` with its argument clamped to [−1, 1], so that rounding (1.0000000000000002) never
/// gives NaN. Result in [−π/2, π/2].
///
/// ```
/// use maths3d::angles::asin_clamped;
/// assert_eq!(asin_clamped(1.0 + 1e-15), std::f64::consts::FRAC_PI_2);
/// ```
pub fn asin_clamped(x: f64) -> f64 {
    x.clamp(-1.0, 1.0).asin()
}

/// `acos` with its argument clamped to [−1, 1]. Result in [0, π].
///
/// ```
/// use maths3d::angles::acos_clamped;
/// assert_eq!(acos_clamped(-1.0 - 1e-15), std::f64::consts::PI);
/// ```
pub fn acos_clamped(x: f64) -> f64 {
    x.clamp(-1.0, 1.0).acos()
}

/// True when `p` is within [`POLE_TOLERANCE`] of +π/2 or −π/2.
///
/// ```
/// use maths3d::angles::is_pole;
/// assert!(is_pole(maths3d::angles::radians(90.0)));
/// assert!(!is_pole(std::f64::consts::FRAC_PI_2 - 1e-12));
/// ```
pub fn is_pole(p: f64) -> bool {
    (p.abs() - core::f64::consts::FRAC_PI_2).abs() <= POLE_TOLERANCE
}
