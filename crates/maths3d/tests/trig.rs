//! Tier 3: the core's sine and cosine against the C library (`f64::sin`, `f64::cos`, correctly
//! range-reduced) over the whole finite f64 range: every binade from the subnormals to
//! 1.8 · 10³⁰⁸, the values closest to multiples of π/2, and proptest's own doubles.

use maths3d::trig::{sin_cos, sin_cos_inline};
use proptest::prelude::*;

/// Tolerance of the course: every angle, however large, within 10⁻⁹ of the true sine.
const TOLERANCE: f64 = 1e-9;

/// Large angles where a short reduction fails: powers of ten, and the worst case of
/// [`worst_case_for_reduction`]'s neighbourhood is tested separately.
const HARD: [f64; 6] = [1e6, 1.6e6, 1e9, 1e15, 1e22, 1e300];

/// 6381956970095103 · 2⁷⁹⁷, the double closest to a multiple of π/2 (Kahan and McDonald;
/// Muller, *Elementary Functions*): r there is about 2⁻⁶¹, so a reduction that keeps too few
/// bits of 2/π gets even the sign of sin wrong.
fn worst_case_for_reduction() -> f64 {
    6381956970095103.0 * 2f64.powi(797)
}

/// A small deterministic generator (xorshift64*), so the sweep is the same on every run.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
}

/// The larger of |sin − libm sin| and |cos − libm cos| at x. A result beyond ±1 counts as an
/// error of at least 1.
fn error(x: f64) -> f64 {
    let (s, c) = sin_cos(x);
    assert_eq!(
        (s, c),
        sin_cos_inline(x),
        "sin_cos and sin_cos_inline differ at {x:e}"
    );
    let beyond_one = if s.abs() > 1.0 || c.abs() > 1.0 {
        1.0
    } else {
        0.0
    };
    (s - x.sin()).abs().max((c - x.cos()).abs()).max(beyond_one)
}

#[test]
fn sin_cos_within_1e_minus_9_of_the_c_library_in_every_binade() {
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let mut worst = (0.0f64, 0.0f64);
    for biased in 0u64..2047 {
        for i in 0..400 {
            let mantissa = rng.next() >> 12;
            let sign = if i % 2 == 0 { 0 } else { 1u64 << 63 };
            let x = f64::from_bits(sign | (biased << 52) | mantissa);
            let e = error(x);
            if e > worst.0 {
                worst = (e, x);
            }
        }
    }
    for x in HARD
        .iter()
        .copied()
        .chain([worst_case_for_reduction(), f64::MAX, -f64::MAX])
    {
        let e = error(x);
        if e > worst.0 {
            worst = (e, x);
        }
    }
    println!(
        "worst |error| of sin/cos over the f64 range: {:e} at x = {:e}",
        worst.0, worst.1
    );
    assert!(
        worst.0 <= TOLERANCE,
        "expected |error| ≤ {TOLERANCE:e}, got {:e} at x = {:e}",
        worst.0,
        worst.1
    );
}

#[test]
fn sin_cos_keep_their_sign_at_the_hardest_reduction() {
    // x is within 2⁻⁶¹ of a multiple of π/2: cos x ≈ −4.7 · 10⁻¹⁹, and its sign and first
    // digits are right only if the reduction kept 120 bits of 2/π
    let x = worst_case_for_reduction();
    let (s, c) = sin_cos(x);
    println!(
        "x = {x:e}: sin {s:e} (libm {:e}), cos {c:e} (libm {:e})",
        x.sin(),
        x.cos()
    );
    let sin_error = (s - x.sin()).abs();
    assert!(
        sin_error <= 2.0 * f64::EPSILON,
        "sin({x:e}): expected {:e}, got {s:e}, difference {sin_error:e}",
        x.sin()
    );
    let relative = ((c - x.cos()) / x.cos()).abs();
    assert!(
        relative <= 1e-14,
        "cos({x:e}): expected {:e}, got {c:e}, relative difference {relative:e}",
        x.cos()
    );
}

#[test]
fn polar_to_cartesian_of_a_huge_angle_stays_on_the_unit_circle() {
    let v = maths3d::polar::to_cartesian(maths3d::polar::Polar::new(1.0, 1e20));
    let expected = [1e20f64.cos(), 1e20f64.sin()];
    for (got, want) in [v.x, v.y].into_iter().zip(expected) {
        assert!(
            (got - want).abs() <= TOLERANCE,
            "polarToCartesian(1, 1e20): expected {want:e}, got {got:e}, difference {:e}",
            (got - want).abs()
        );
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(20_000))]

    #[test]
    fn sin_cos_within_1e_minus_9_for_any_finite_double(x in any::<f64>().prop_filter("finite", |x| x.is_finite())) {
        let e = error(x);
        prop_assert!(e <= TOLERANCE, "x = {x:e}: |error| {e:e} > {TOLERANCE:e}");
    }
}
