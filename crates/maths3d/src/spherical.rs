//! Spherical coordinates, in the two conventions of the course.
//!
//! - **Math convention** ([`Spherical`]): right-handed, z up; θ is the azimuth measured in the
//!   xy plane from +x (it plays the role of the longitude), φ is the zenith angle measured
//!   from +z, in [0, π] (the latitude is π/2 − φ).
//! - **Game convention** ([`SphericalHp`]): the course's left-handed frame (x right, y up,
//!   z forward); heading h turns right about y, pitch p looks down.

use crate::angles::{angle_sum, atan2, is_pole, turns_to_wrap, wrap_pi, wrap_two_pi};
use crate::scaled;
use crate::steps::{Rule, Step, Trace};
use crate::trig::sin_cos;
use core::f64::consts::{FRAC_PI_2, PI, TAU};
use glam::DVec3;

/// Math-convention spherical coordinates: radius r, azimuth θ, zenith φ (radians).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spherical {
    pub r: f64,
    pub theta: f64,
    pub phi: f64,
}

/// Game-convention spherical coordinates: radius r, heading h, pitch p (radians).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SphericalHp {
    pub r: f64,
    pub h: f64,
    pub p: f64,
}

/// Math convention → Cartesian: `x = r sin φ cos θ`, `y = r sin φ sin θ`, `z = r cos φ`.
///
/// ```
/// use maths3d::spherical::{to_cartesian, Spherical};
/// use std::f64::consts::FRAC_PI_2;
/// let v = to_cartesian(Spherical { r: 2.0, theta: FRAC_PI_2, phi: FRAC_PI_2 });
/// assert!(v.distance(glam::DVec3::new(0.0, 2.0, 0.0)) < 1e-15);
/// ```
pub fn to_cartesian(s: Spherical) -> DVec3 {
    let (st, ct) = sin_cos(s.theta);
    let (sp, cp) = sin_cos(s.phi);
    DVec3::new(s.r * sp * ct, s.r * sp * st, s.r * cp)
}

/// Cartesian → canonical math-convention spherical: `r = ‖v‖`, `θ = atan2(y, x)`,
/// `φ = atan2(√(x² + y²), z)` (accurate everywhere, unlike `acos(z / r)` near the poles).
/// Canonical: r ≥ 0, θ ∈ (−π, π], φ ∈ [0, π], r = 0 ⇒ θ = φ = 0, φ ∈ {0, π} ⇒ θ = 0 (also
/// for a point so near the z axis that φ rounds to 0 or π).
///
/// ```
/// use maths3d::spherical::{from_cartesian, to_cartesian};
/// let v = glam::DVec3::new(1.0, -2.0, 0.5);
/// assert!(to_cartesian(from_cartesian(v)).distance(v) < 1e-14);
/// assert_eq!(from_cartesian(glam::DVec3::new(1e-17, 1e-17, -2.0)).theta, 0.0);
/// ```
pub fn from_cartesian(v: DVec3) -> Spherical {
    let phi = atan2(v.x.hypot(v.y), v.z);
    let on_axis = phi == 0.0 || phi == PI;
    Spherical {
        r: scaled::length(v),
        theta: if on_axis { 0.0 } else { atan2(v.y, v.x) },
        phi,
    }
}

/// The canonical form of math-convention spherical coordinates (same point): r ≥ 0,
/// −π < θ ≤ π, 0 ≤ φ ≤ π, r = 0 ⇒ θ = φ = 0, φ ∈ {0, π} ⇒ θ = 0.
///
/// ```
/// use maths3d::spherical::{canonical, to_cartesian, Spherical};
/// let s = Spherical { r: -2.0, theta: 4.0, phi: 5.0 };
/// let c = canonical(s);
/// assert!(c.r >= 0.0 && c.phi >= 0.0 && c.phi <= std::f64::consts::PI);
/// assert!(to_cartesian(c).distance(to_cartesian(s)) < 1e-14);
/// ```
pub fn canonical(s: Spherical) -> Spherical {
    if s.r == 0.0 {
        return Spherical {
            r: 0.0,
            theta: 0.0,
            phi: 0.0,
        };
    }
    let (mut r, mut theta, mut phi) = (s.r, s.theta, s.phi);
    if r < 0.0 {
        r = -r;
        theta = angle_sum(theta, PI);
        phi = angle_sum(PI, -phi);
    }
    phi = wrap_two_pi(phi);
    if phi > PI {
        phi = TAU - phi;
        theta = angle_sum(theta, PI);
    }
    theta = wrap_pi(theta);
    if phi == 0.0 || phi == PI {
        theta = 0.0;
    }
    Spherical { r, theta, phi }
}

/// Game convention → Cartesian (left-handed, y up): `x = r cos p sin h`, `y = −r sin p`,
/// `z = r cos p cos h`. Heading 0, pitch 0 points forward (+z).
///
/// ```
/// use maths3d::spherical::{hp_to_cartesian, SphericalHp};
/// use std::f64::consts::FRAC_PI_2;
/// // pitch +90°: looking straight down
/// let v = hp_to_cartesian(SphericalHp { r: 1.0, h: 0.3, p: FRAC_PI_2 });
/// assert!(v.distance(glam::DVec3::new(0.0, -1.0, 0.0)) < 1e-15);
/// ```
pub fn hp_to_cartesian(s: SphericalHp) -> DVec3 {
    let (sh, ch) = sin_cos(s.h);
    let (sp, cp) = sin_cos(s.p);
    DVec3::new(s.r * cp * sh, -s.r * sp, s.r * cp * ch)
}

/// Cartesian → canonical game-convention spherical: `r = ‖v‖`, `h = atan2(x, z)`,
/// `p = atan2(−y, √(x² + z²))` (the course's `arcsin(−y / r)`, computed without losing
/// accuracy near the poles). On the vertical axis, h = 0 (also for a point so near it that p
/// is within the pole tolerance of ±π/2: there p = ±π/2 and h = 0, as in the canonical form);
/// at the origin, h = p = 0.
///
/// ```
/// use maths3d::spherical::{cartesian_to_hp, hp_to_cartesian};
/// let v = glam::DVec3::new(1.0, 1.0, -1.0);
/// let s = cartesian_to_hp(v);
/// assert!(hp_to_cartesian(s).distance(v) < 1e-15);
/// let pole = cartesian_to_hp(glam::DVec3::new(6.1e-17, -2.0, 1.1e-16));
/// assert_eq!((pole.h, pole.p), (0.0, std::f64::consts::FRAC_PI_2));
/// ```
pub fn cartesian_to_hp(v: DVec3) -> SphericalHp {
    let p = atan2(-v.y, v.x.hypot(v.z));
    let r = scaled::length(v);
    // within the pole tolerance of `hp_canonical`: the pole itself, as the canonical form has it
    if is_pole(p) {
        return SphericalHp {
            r,
            h: 0.0,
            p: FRAC_PI_2.copysign(p),
        };
    }
    SphericalHp {
        r,
        h: atan2(v.x, v.z),
        p,
    }
}

/// The alias `(h ± π, π − p)` of a direction (same point, same r).
///
/// ```
/// use maths3d::spherical::{hp_alias, hp_to_cartesian, SphericalHp};
/// let s = SphericalHp { r: 1.0, h: 0.5, p: 0.25 };
/// assert!(hp_to_cartesian(hp_alias(s)).distance(hp_to_cartesian(s)) < 1e-15);
/// ```
pub fn hp_alias(s: SphericalHp) -> SphericalHp {
    SphericalHp {
        r: s.r,
        h: s.h + PI,
        p: PI - s.p,
    }
}

/// The canonical form of (r, h, p): r ≥ 0, −π < h ≤ π, −π/2 ≤ p ≤ π/2, r = 0 ⇒ h = p = 0,
/// |p| = π/2 ⇒ h = 0. See [`hp_canonical_steps`].
///
/// ```
/// use maths3d::spherical::{hp_canonical, SphericalHp};
/// use maths3d::angles::radians;
/// // turn right 90° and look down 135° ≡ turn left 90° and look down 45°
/// let c = hp_canonical(SphericalHp { r: 1.0, h: radians(90.0), p: radians(135.0) });
/// assert!((c.h - radians(-90.0)).abs() < 1e-12 && (c.p - radians(45.0)).abs() < 1e-12);
/// ```
pub fn hp_canonical(s: SphericalHp) -> SphericalHp {
    hp_canonical_steps(s).last().map_or(s, |st| st.state)
}

/// The course's spherical canonicalization, with the deck's errata fixed (p may equal −90°,
/// and the final step |p| = 90° ⇒ h = 0 is there), one step per rule:
/// [`Rule::ZeroRadius`], [`Rule::NegativeRadius`] (r ← −r, h += 180°, p ← −p),
/// [`Rule::WrapPitch`] (into [−90°, 270°)), [`Rule::PitchBeyondVertical`] (p > 90° ⇒
/// h += 180°, p ← 180° − p), [`Rule::WrapHeading`], [`Rule::PoleHeadingZero`].
///
/// ```
/// use maths3d::spherical::{hp_canonical_steps, SphericalHp};
/// use maths3d::steps::Rule;
/// let steps = hp_canonical_steps(SphericalHp { r: 2.0, h: 1.0, p: std::f64::consts::FRAC_PI_2 });
/// let last = steps.last().unwrap();
/// assert_eq!(last.rule, Rule::PoleHeadingZero);
/// assert!(last.applied && last.state.h == 0.0);
/// ```
pub fn hp_canonical_steps(s: SphericalHp) -> Vec<Step<SphericalHp>> {
    let mut t = Trace::new();
    let mut c = s;
    let zero = c.r == 0.0;
    if zero {
        c = SphericalHp {
            r: 0.0,
            h: 0.0,
            p: 0.0,
        };
    }
    t.push(Rule::ZeroRadius, zero, c);
    let negative = c.r < 0.0;
    if negative {
        c = SphericalHp {
            r: -c.r,
            h: angle_sum(c.h, PI),
            p: -c.p,
        };
    }
    t.push(Rule::NegativeRadius, negative, c);
    // [−π/2, 3π/2): shift by π/2 and wrap into [0, 2π).
    let shifted = c.p + FRAC_PI_2;
    let (turns, wrapped) = if (0.0..TAU).contains(&shifted) {
        (0, c.p)
    } else if shifted.abs() < 1e6 {
        let turns = -((shifted / TAU).floor() as i64);
        (turns, c.p + turns as f64 * TAU)
    } else {
        // exact reduction; the count of turns saturates to i64
        let wrapped = wrap_two_pi(shifted) - FRAC_PI_2;
        (((wrapped - c.p) / TAU).round() as i64, wrapped)
    };
    t.push(
        Rule::WrapPitch { turns },
        turns != 0,
        SphericalHp { p: wrapped, ..c },
    );
    c.p = wrapped;
    let beyond = c.p > FRAC_PI_2 && !is_pole(c.p);
    if beyond {
        c.h = angle_sum(c.h, PI);
        c.p = PI - c.p;
    }
    t.push(Rule::PitchBeyondVertical, beyond, c);
    let turns = turns_to_wrap(c.h);
    let h = wrap_pi(c.h);
    t.push(
        Rule::WrapHeading { turns },
        h != c.h,
        SphericalHp { h, ..c },
    );
    c.h = h;
    let pole = is_pole(c.p) && c.r != 0.0;
    if pole {
        c.p = FRAC_PI_2.copysign(c.p);
        c.h = 0.0;
    }
    t.push(Rule::PoleHeadingZero, pole, c);
    t.steps
}
