//! Euler angles in the course's convention: heading h (about y, positive turns the nose
//! right), pitch p (about x, positive looks down), bank b (about z), applied from upright to
//! object in the order h, then p, then b. Radians.
//!
//! Conversions to and from matrices and quaternions live in [`crate::conversions`].

use crate::angles::{angle_sum, is_pole, turns_to_wrap, wrap_pi};
use crate::steps::{Rule, Step, Trace};
use core::f64::consts::{FRAC_PI_2, PI};

/// Heading, pitch, bank (radians).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Euler {
    pub h: f64,
    pub p: f64,
    pub b: f64,
}

impl Euler {
    /// Heading, pitch, bank in radians.
    ///
    /// ```
    /// let e = maths3d::Euler::new(0.1, 0.2, 0.3);
    /// assert_eq!(e.to_array(), [0.1, 0.2, 0.3]);
    /// ```
    pub const fn new(h: f64, p: f64, b: f64) -> Self {
        Euler { h, p, b }
    }

    /// From degrees, for examples and tests: `x · π / 180` for each angle.
    ///
    /// ```
    /// let e = maths3d::Euler::from_degrees(180.0, 90.0, 0.0);
    /// assert_eq!(e.to_array(), [std::f64::consts::PI, std::f64::consts::FRAC_PI_2, 0.0]);
    /// ```
    pub fn from_degrees(h: f64, p: f64, b: f64) -> Self {
        Euler::new(h.to_radians(), p.to_radians(), b.to_radians())
    }

    /// `[h, p, b]` in degrees: `x · 180 / π` for each angle.
    ///
    /// ```
    /// let d = maths3d::Euler::from_degrees(30.0, 45.0, 60.0).to_degrees();
    /// for (a, b) in d.iter().zip([30.0, 45.0, 60.0]) { assert!((a - b).abs() < 1e-12); }
    /// ```
    pub fn to_degrees(self) -> [f64; 3] {
        [
            self.h.to_degrees(),
            self.p.to_degrees(),
            self.b.to_degrees(),
        ]
    }

    /// `[h, p, b]` in radians, the layout of the wasm boundary.
    ///
    /// ```
    /// assert_eq!(maths3d::Euler::new(1.0, 2.0, 3.0).to_array(), [1.0, 2.0, 3.0]);
    /// ```
    pub fn to_array(self) -> [f64; 3] {
        [self.h, self.p, self.b]
    }
}

/// True when (h, p, b) is in canonical form: −π < h ≤ π, −π/2 ≤ p ≤ π/2, −π < b ≤ π, and
/// |p| = π/2 ⇒ b = 0.
///
/// ```
/// use maths3d::euler::{is_canonical, Euler};
/// assert!(is_canonical(Euler::from_degrees(10.0, 90.0, 0.0)));
/// assert!(!is_canonical(Euler::from_degrees(30.0, 90.0, 20.0)));
/// ```
pub fn is_canonical(e: Euler) -> bool {
    let in_pi = |a: f64| a > -PI && a <= PI;
    in_pi(e.h)
        && in_pi(e.b)
        && e.p.abs() <= FRAC_PI_2
        && (!is_pole(e.p) || (e.b == 0.0 && e.p.abs() == FRAC_PI_2))
}

/// The canonical Euler triple of the same orientation. See [`canonical_steps`].
///
/// Precondition: h, p, b finite.
///
/// ```
/// use maths3d::euler::{canonical, Euler};
/// let c = canonical(Euler::from_degrees(30.0, 100.0, 20.0)).to_degrees();
/// let expected = [-150.0, 80.0, -160.0];
/// for i in 0..3 { assert!((c[i] - expected[i]).abs() < 1e-12, "{c:?}"); }
/// ```
pub fn canonical(e: Euler) -> Euler {
    canonical_steps(e).last().map_or(e, |s| s.state)
}

/// The canonicalization algorithm, one step per rule (the book's code is not followed: it adds
/// bank to heading whatever the sign of pitch):
///
/// 1. [`Rule::WrapPitch`]: p into (−π, π].
/// 2. [`Rule::PitchBeyondVertical`]: if |p| > π/2, p ← ±π − p, h += π, b += π (the alias
///    (h + π, π − p, b + π) describes the same orientation).
/// 3. [`Rule::GimbalMergeBank`]: if |p| = π/2, only h − b (p = +π/2) or h + b (p = −π/2)
///    matters: h ← h ∓ b, b ← 0.
/// 4. [`Rule::WrapBank`]: b into (−π, π].
/// 5. [`Rule::WrapHeading`]: h into (−π, π].
///
/// ```
/// use maths3d::euler::{canonical_steps, Euler};
/// use maths3d::steps::Rule;
/// let steps = canonical_steps(Euler::from_degrees(30.0, -90.0, 20.0));
/// assert_eq!(steps[2].rule, Rule::GimbalMergeBank);
/// let c = steps.last().unwrap().state.to_degrees();
/// assert!((c[0] - 50.0).abs() < 1e-12 && c[2] == 0.0); // (30, −90, 20) → (50, −90, 0)
/// ```
pub fn canonical_steps(e: Euler) -> Vec<Step<Euler>> {
    let mut t = Trace::new();
    let mut c = e;

    let turns = turns_to_wrap(c.p);
    let p = wrap_pi(c.p);
    t.push(Rule::WrapPitch { turns }, p != c.p, Euler { p, ..c });
    c.p = p;

    let beyond = c.p.abs() > FRAC_PI_2 && !is_pole(c.p);
    if beyond {
        c = Euler::new(
            angle_sum(c.h, PI),
            PI.copysign(c.p) - c.p,
            angle_sum(c.b, PI),
        );
    }
    t.push(Rule::PitchBeyondVertical, beyond, c);

    let pole = is_pole(c.p);
    if pole {
        c.p = FRAC_PI_2.copysign(c.p);
        // h ∓ b as angles: neither rounded away nor overflowing when they are huge
        c.h = if c.p > 0.0 {
            angle_sum(c.h, -c.b)
        } else {
            angle_sum(c.h, c.b)
        };
        c.b = 0.0;
    }
    t.push(Rule::GimbalMergeBank, pole, c);

    let turns = turns_to_wrap(c.b);
    let b = wrap_pi(c.b);
    t.push(Rule::WrapBank { turns }, b != c.b, Euler { b, ..c });
    c.b = b;

    let turns = turns_to_wrap(c.h);
    let h = wrap_pi(c.h);
    t.push(Rule::WrapHeading { turns }, h != c.h, Euler { h, ..c });
    t.steps
}
