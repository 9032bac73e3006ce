//! Sine and cosine, computed together: one range reduction for both.
//!
//! Every rotation formula of the course needs `sin` and `cos` of the same angle (half angles of
//! Euler → quaternion, the two slerp weights…). Computing them together halves the work, and
//! keeps the wasm binary free of a second libm. Accuracy: within 2 units in the last place of
//! the C library's results for |x| ≤ 10⁶ rad, and within a few units of 10⁻¹⁶ (absolute) for
//! every finite f64 beyond (checked by the tests against `f64::sin`/`f64::cos`, up to 1.8 · 10³⁰⁸);
//! |sin x| ≤ 1 and |cos x| ≤ 1 always.
//!
//! Method: `x = k · π/2 + r` with |r| ≤ π/4, then Taylor polynomials of sin r and cos r to
//! degree 17 and 16 (truncation below 10⁻¹⁸ on [−π/4, π/4]), then the quadrant k mod 4 swaps
//! and signs them. The reduction is Cody–Waite below 10⁶ rad (π/2 in three parts, the first
//! two of 33 bits so that `k · part` is exact for |k| < 2²⁰), and Payne–Hanek beyond: the
//! 53-bit mantissa times the 192 bits of 2/π that matter at its exponent, in exact integer
//! arithmetic, gives k mod 4 and the fraction of x · 2/π to 128 bits.

/// π/2 = P1 + P2 + P3 to about 10⁻³⁷.
const P1: f64 = 1.5707963267341256;
const P2: f64 = 6.077100506303966e-11;
const P3: f64 = 2.0222662487959506e-21;
const TWO_OVER_PI: f64 = core::f64::consts::FRAC_2_PI;

/// At and beyond this |x| (radians) `k · P1` would no longer be exact: Payne–Hanek takes over.
const CODY_WAITE_BELOW: f64 = 1e6;

/// The first 1216 bits of 2/π: bit i of the table (from the top of word 0, i ≥ 1) weighs 2⁻ⁱ.
/// An f64 of exponent e needs bits e − 53 … e + 138, all within.
static TWO_OVER_PI_BITS: [u64; 19] = [
    0xA2F9836E4E441529,
    0xFC2757D1F534DDC0,
    0xDB6295993C439041,
    0xFE5163ABDEBBC561,
    0xB7246E3A424DD2E0,
    0x06492EEA09D1921C,
    0xFE1DEB1CB129A73E,
    0xE88235F52EBB4484,
    0xE99C7026B45F7E41,
    0x3991D639835339F4,
    0x9C845F8BBDF9283B,
    0x1FF897FFDE05980F,
    0xEF2F118B5A0A6D1F,
    0x6D367ECF27CB09B7,
    0x4F463F669E5FEA2D,
    0x7527BAC7EBE5F17B,
    0x3D0739F78A5292EA,
    0x6BFB5FB11F8D5D08,
    0x56033046FC7B6BAB,
];

/// 2⁻¹²⁸.
const TWO_POW_M128: f64 = 1.0 / 340_282_366_920_938_463_463_374_607_431_768_211_456.0;

/// 64 bits of 2/π from bit `start` on (bit i weighs 2⁻ⁱ; bits i ≤ 0 are zero).
fn two_over_pi_bits(start: i32) -> u64 {
    if start < 1 {
        let shift = 1 - start;
        return if shift >= 64 {
            0
        } else {
            two_over_pi_bits(1) >> shift
        };
    }
    let i = (start - 1) as usize;
    let word = |j: usize| TWO_OVER_PI_BITS.get(j).copied().unwrap_or(0);
    let (j, off) = (i / 64, i % 64);
    if off == 0 {
        word(j)
    } else {
        (word(j) << off) | (word(j + 1) >> (64 - off))
    }
}

/// Payne–Hanek: `a = k · π/2 + r` for a ≥ [`CODY_WAITE_BELOW`], finite; returns `(k mod 4, r)`
/// with |r| ≤ π/4. With `a = m · 2ᵉ` (m the 53-bit integer mantissa), the bits of 2/π of weight
/// above 2¹⁻ᵉ only add multiples of 4 to `a · 2/π`, so the window of 192 bits from 2⁻⁽ᵉ⁻¹⁾ on
/// gives k mod 4 exactly and the fraction to 2⁻¹³⁷: `m · W` has its binary point at bit 190.
#[cold]
#[inline(never)]
fn reduce_large(a: f64) -> (u32, f64) {
    let bits = a.to_bits();
    let m = ((bits & ((1 << 52) - 1)) | (1 << 52)) as u128;
    let start = ((bits >> 52) as i32) - 1075 - 1; // a = m · 2^(start + 1)
    let p2 = m * two_over_pi_bits(start + 128) as u128;
    let mid = m * two_over_pi_bits(start + 64) as u128 + (p2 >> 64);
    let hi = m * two_over_pi_bits(start) as u128 + (mid >> 64);
    let k = (hi >> 62) as u32 & 3;
    // the 128 bits below the point; read as signed, a fraction ≥ ½ becomes f − 1 and k + 1
    let f = ((hi << 66) | ((mid as u64 as u128) << 2) | ((p2 as u64) >> 62) as u128) as i128;
    let r = f as f64 * TWO_POW_M128 * core::f64::consts::FRAC_PI_2;
    ((k + (f < 0) as u32) & 3, r)
}

/// `x = k · π/2 + r` with |r| ≤ π/4 (to rounding), for every finite x: returns `(k mod 4, r)`.
/// The reduction is exact (Payne–Hanek beyond 10⁶ rad), so that an angle of 10³⁰⁸ rad has a
/// well-defined place on the circle. Precondition: x finite.
///
/// ```
/// use maths3d::trig::quarter_turns;
/// let (k, r) = quarter_turns(10.0); // 10 = 6 · π/2 + 0.575…
/// assert_eq!(k, 2);
/// assert!((r - (10.0 - 3.0 * std::f64::consts::PI)).abs() < 1e-15);
/// let (k, r) = quarter_turns(1e300);
/// assert!(k < 4 && r.abs() <= std::f64::consts::FRAC_PI_4);
/// ```
pub fn quarter_turns(x: f64) -> (u32, f64) {
    if x.abs() >= CODY_WAITE_BELOW {
        let (k, r) = reduce_large(x.abs());
        return if x < 0.0 { ((4 - k) & 3, -r) } else { (k, r) };
    }
    let k = (x * TWO_OVER_PI).round_ties_even();
    (k as i64 as u32 & 3, ((x - k * P1) - k * P2) - k * P3)
}

/// The quadrant's swap and signs: `(sin, cos)` of `k · π/2 + r` from those of r.
#[inline(always)]
fn quadrant(k: u32, s: f64, c: f64) -> (f64, f64) {
    match k & 3 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

/// [`sin_cos`] for |x| ≥ [`CODY_WAITE_BELOW`]: out of line, rare.
#[cold]
#[inline(never)]
fn sin_cos_large(x: f64) -> (f64, f64) {
    let (k, r) = reduce_large(x.abs());
    let (s, c) = quadrant(k, sin_kernel(r), cos_kernel(r));
    if x < 0.0 {
        (-s, c)
    } else {
        (s, c)
    }
}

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
    if x.abs() >= CODY_WAITE_BELOW {
        return sin_cos_large(x);
    }
    let k = (x * TWO_OVER_PI).round_ties_even(); // one wasm instruction (f64.nearest)
    let r = ((x - k * P1) - k * P2) - k * P3;
    quadrant(k as i64 as u32, sin_kernel(r), cos_kernel(r))
}

/// `(sin tω, cos tω)` for finite t and |ω| ≤ 4 (an angle of the 4D arc, at most π), also when
/// the product tω overflows f64 (t past 4 · 10³⁰⁷): then `tω/4 = (t/4) ω` is reduced instead
/// and the angle doubled twice (`sin 2u = 2 sin u cos u`, `cos 2u = (cos u − sin u)(cos u +
/// sin u)`), which costs a few ulps.
///
/// ```
/// use maths3d::trig::{sin_cos, sin_cos_product};
/// assert_eq!(sin_cos_product(0.5, 3.0), sin_cos(1.5));
/// let (s, c) = sin_cos_product(f64::MAX, 3.0); // 5.4e308 rad: beyond f64, still an angle
/// assert!((s * s + c * c - 1.0).abs() < 1e-15);
/// ```
pub fn sin_cos_product(t: f64, omega: f64) -> (f64, f64) {
    let x = t * omega;
    if x.is_finite() {
        sin_cos(x)
    } else {
        sin_cos_quadrupled(0.25 * t * omega)
    }
}

/// [`sin_cos_product`], always inlined: for the slerp loops, which call it per sample.
///
/// ```
/// use maths3d::trig::{sin_cos_product, sin_cos_product_inline};
/// assert_eq!(sin_cos_product_inline(1e308, 3.0), sin_cos_product(1e308, 3.0));
/// ```
#[inline(always)]
pub fn sin_cos_product_inline(t: f64, omega: f64) -> (f64, f64) {
    let x = t * omega;
    if x.is_finite() {
        sin_cos_inline(x)
    } else {
        sin_cos_quadrupled(0.25 * t * omega)
    }
}

#[cold]
#[inline(never)]
fn sin_cos_quadrupled(u: f64) -> (f64, f64) {
    let (mut s, mut c) = sin_cos(u);
    for _ in 0..2 {
        (s, c) = (2.0 * s * c, (c - s) * (c + s));
    }
    (s.clamp(-1.0, 1.0), c.clamp(-1.0, 1.0))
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
