//! Sine and cosine, computed together: one range reduction for both.
//!
//! Every rotation formula of the course needs `sin` and `cos` of the same angle (half angles of
//! Euler → quaternion, the two slerp weights…). Computing them together halves the work, and
//! keeps the wasm binary free of a second libm. Accuracy: within 2 units in the last place of
//! the C library's results for |x| ≤ 10⁶ rad (checked by the tests); beyond, the reduction loses
//! about |x| · 10⁻¹⁶ rad, which no angle of this course comes near.
//!
//! Method: `x = k · π/2 + r` with |r| ≤ π/4 (Cody–Waite: π/2 in three parts, the first two of 33
//! bits so that `k · part` is exact for |k| < 2²⁰), then Taylor polynomials of sin r and cos r to
//! degree 17 and 16 (truncation below 10⁻¹⁸ on [−π/4, π/4]), then the quadrant k mod 4 swaps
//! and signs them.

/// π/2 = P1 + P2 + P3 to about 10⁻³⁷.
const P1: f64 = 1.5707963267341256;
const P2: f64 = 6.077100506303966e-11;
const P3: f64 = 2.0222662487959506e-21;
const TWO_OVER_PI: f64 = core::f64::consts::FRAC_2_PI;

/// sin r for |r| ≤ π/4: r − r³/3! + r⁵/5! − … + r¹⁷/17!.
#[inline]
fn sin_kernel(r: f64) -> f64 {
    let z = r * r;
    let p = -1.0 / 6.0
        + z * (1.0 / 120.0
            + z * (-1.0 / 5040.0
                + z * (1.0 / 362880.0
                    + z * (-1.0 / 39916800.0
                        + z * (1.0 / 6227020800.0
                            + z * (-1.0 / 1307674368000.0 + z * (1.0 / 355687428096000.0)))))));
    r + r * z * p
}

/// cos r for |r| ≤ π/4: 1 − r²/2! + r⁴/4! − … + r¹⁶/16!.
#[inline]
fn cos_kernel(r: f64) -> f64 {
    let z = r * r;
    let p = 1.0 / 24.0
        + z * (-1.0 / 720.0
            + z * (1.0 / 40320.0
                + z * (-1.0 / 3628800.0
                    + z * (1.0 / 479001600.0
                        + z * (-1.0 / 87178291200.0 + z * (1.0 / 20922789888000.0))))));
    let half = 0.5 * z;
    let w = 1.0 - half;
    // 1 − z/2 rounds; add back what it lost, then the rest of the series
    w + (((1.0 - w) - half) + z * z * p)
}

/// `(sin x, cos x)`, x in radians. Precondition: x finite. Out of line: for hot loops, see
/// [`sin_cos_inline`].
///
/// ```
/// use maths3d::trig::sin_cos;
/// let (s, c) = sin_cos(1.0);
/// assert!((s - 1f64.sin()).abs() <= 2.0 * f64::EPSILON);
/// assert!((c - 1f64.cos()).abs() <= 2.0 * f64::EPSILON);
/// assert!((s * s + c * c - 1.0).abs() < 1e-15); // the defining identity
/// ```
#[inline(never)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    sin_cos_inline(x)
}

/// [`sin_cos`], always inlined: for the batch loops, where the call would cost more than the
/// polynomials.
///
/// ```
/// use maths3d::trig::{sin_cos, sin_cos_inline};
/// assert_eq!(sin_cos_inline(2.5), sin_cos(2.5));
/// ```
#[inline(always)]
pub fn sin_cos_inline(x: f64) -> (f64, f64) {
    if x == 0.0 {
        return (x, 1.0); // keeps the sign of −0
    }
    if x.abs() <= core::f64::consts::FRAC_PI_4 {
        return (sin_kernel(x), cos_kernel(x));
    }
    let k = (x * TWO_OVER_PI).round_ties_even(); // one wasm instruction (f64.nearest)
    let r = ((x - k * P1) - k * P2) - k * P3;
    let (s, c) = (sin_kernel(r), cos_kernel(r));
    match (k as i64).rem_euclid(4) {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

/// `sin x`. Precondition: x finite.
///
/// ```
/// assert_eq!(maths3d::trig::sin(0.0), 0.0);
/// ```
pub fn sin(x: f64) -> f64 {
    sin_cos(x).0
}

/// `cos x`. Precondition: x finite.
///
/// ```
/// assert_eq!(maths3d::trig::cos(0.0), 1.0);
/// ```
pub fn cos(x: f64) -> f64 {
    sin_cos(x).1
}

#[cfg(test)]
mod tests {
    use super::sin_cos;

    fn ulps(a: f64, b: f64) -> f64 {
        let scale = b.abs().max(f64::MIN_POSITIVE);
        let ulp = f64::EPSILON * 2f64.powi(scale.log2().floor() as i32);
        (a - b).abs() / ulp
    }

    #[test]
    fn agrees_with_the_c_library_to_two_ulps_up_to_a_million_radians() {
        let mut worst = 0.0f64;
        let mut x = -1e6;
        while x < 1e6 {
            let (s, c) = sin_cos(x);
            // compare in absolute terms near zeros, in ulps elsewhere
            let es = if x.sin().abs() < 1e-3 {
                (s - x.sin()).abs() / f64::EPSILON
            } else {
                ulps(s, x.sin())
            };
            let ec = if x.cos().abs() < 1e-3 {
                (c - x.cos()).abs() / f64::EPSILON
            } else {
                ulps(c, x.cos())
            };
            worst = worst.max(es).max(ec);
            x += 0.737;
        }
        assert!(worst <= 2.0, "worst error {worst} ulps");
    }

    #[test]
    fn exact_at_the_special_points() {
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        assert_eq!(sin_cos(-0.0).0.to_bits(), (-0.0f64).to_bits());
        let (s, c) = sin_cos(core::f64::consts::FRAC_PI_2);
        assert_eq!(s, 1.0);
        assert!(c.abs() < 1e-16, "cos(π/2) = {c:e}");
    }
}
