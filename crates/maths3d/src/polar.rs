//! 2D polar coordinates (r, θ): the pole is the origin, the polar axis is +x, θ is measured
//! counterclockwise from it, in radians. First turn by θ, then move forward by r.

use crate::angles::{angle_sum, atan2, turns_to_wrap, wrap_pi};
use crate::steps::{Rule, Step, Trace};
use crate::trig::sin_cos;
use core::f64::consts::PI;
use glam::DVec2;

/// A point in polar coordinates: signed distance `r` and angle `theta` (radians).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Polar {
    pub r: f64,
    pub theta: f64,
}

impl Polar {
    /// The pair (r, θ), θ in radians.
    ///
    /// ```
    /// let p = maths3d::polar::Polar::new(2.0, 0.5);
    /// assert_eq!((p.r, p.theta), (2.0, 0.5));
    /// ```
    pub const fn new(r: f64, theta: f64) -> Self {
        Polar { r, theta }
    }
}

/// Polar → Cartesian: `x = r cos θ`, `y = r sin θ`. Defined for every (r, θ), aliases included.
///
/// ```
/// use maths3d::polar::{to_cartesian, Polar};
/// let v = to_cartesian(Polar::new(2.0, std::f64::consts::FRAC_PI_2));
/// assert!(v.x.abs() < 1e-15 && (v.y - 2.0).abs() < 1e-15);
/// ```
pub fn to_cartesian(p: Polar) -> DVec2 {
    let (s, c) = sin_cos(p.theta);
    DVec2::new(p.r * c, p.r * s)
}

/// Cartesian → canonical polar: `r = √(x² + y²)`, `θ = atan2(y, x)` (the course's table, so
/// the origin gives θ = 0 and due west gives θ = +π).
///
/// Precondition: x, y finite.
///
/// ```
/// use maths3d::polar::{from_cartesian, to_cartesian};
/// use glam::DVec2;
/// let v = DVec2::new(-1.0, 1.0);
/// let p = from_cartesian(v);
/// assert!((p.r - 2f64.sqrt()).abs() < 1e-15);
/// assert!((p.theta - 0.75 * std::f64::consts::PI).abs() < 1e-15);
/// assert!(to_cartesian(p).distance(v) < 1e-15); // round trip
/// ```
pub fn from_cartesian(v: DVec2) -> Polar {
    Polar::new(v.x.hypot(v.y), atan2(v.y, v.x))
}

/// The k-th alias of (r, θ): `((−1)ᵏ r, θ + kπ)`, the same point for every integer k.
///
/// ```
/// use maths3d::polar::{alias, to_cartesian, Polar};
/// let p = Polar::new(3.0, 0.5);
/// let a = alias(p, 3);
/// assert_eq!(a.r, -3.0);
/// assert!(to_cartesian(a).distance(to_cartesian(p)) < 1e-14);
/// ```
pub fn alias(p: Polar, k: i64) -> Polar {
    let sign = if k.rem_euclid(2) == 0 { 1.0 } else { -1.0 };
    Polar::new(sign * p.r, p.theta + k as f64 * PI)
}

/// The canonical form of (r, θ): `r ≥ 0`, `−π < θ ≤ π`, and `r = 0 ⇒ θ = 0`.
///
/// The course's algorithm: if r = 0 then θ ← 0; if r < 0 then r ← −r and θ += π; then whole
/// turns bring θ into (−π, π]. See [`canonical_steps`] for the same algorithm step by step.
///
/// Precondition: r, θ finite.
///
/// ```
/// use maths3d::polar::{canonical, Polar};
/// use maths3d::angles::radians;
/// let c = canonical(Polar::new(-5.0, radians(-720.0)));
/// assert_eq!(c.r, 5.0);
/// assert!((c.theta - std::f64::consts::PI).abs() < 1e-12); // (−5, −720°) → (5, 180°)
/// ```
pub fn canonical(p: Polar) -> Polar {
    canonical_steps(p).last().map_or(p, |s| s.state)
}

/// The course's polar canonicalization, one [`Step`] per rule: [`Rule::ZeroRadius`],
/// [`Rule::NegativeRadius`], [`Rule::WrapTheta`]. The last step holds the canonical form.
///
/// ```
/// use maths3d::polar::{canonical_steps, Polar};
/// use maths3d::steps::Rule;
/// let steps = canonical_steps(Polar::new(-1.0, 0.0));
/// assert_eq!(steps[1].rule, Rule::NegativeRadius);
/// assert!(steps[1].applied);
/// assert_eq!(steps.last().unwrap().state.r, 1.0);
/// ```
pub fn canonical_steps(p: Polar) -> Vec<Step<Polar>> {
    let mut t = Trace::new();
    let mut s = p;
    if s.r == 0.0 {
        s = Polar::new(0.0, 0.0);
        t.push(Rule::ZeroRadius, true, s);
        t.push(Rule::NegativeRadius, false, s);
        t.push(Rule::WrapTheta { turns: 0 }, false, s);
        return t.steps;
    }
    t.push(Rule::ZeroRadius, false, s);
    let negative = s.r < 0.0;
    if negative {
        s = Polar::new(-s.r, angle_sum(s.theta, PI));
    }
    t.push(Rule::NegativeRadius, negative, s);
    let turns = turns_to_wrap(s.theta);
    let wrapped = wrap_pi(s.theta);
    let changed = wrapped != s.theta;
    s.theta = wrapped;
    t.push(Rule::WrapTheta { turns }, changed, s);
    t.steps
}
