//! Angles, polar, cylindrical and spherical coordinates.

use crate::check::{Call, Code, Floats, Num, Res};
use glam::{DVec2, DVec3};
use maths3d::angles;
use maths3d::cylindrical::{self, Cylindrical};
use maths3d::polar::{self, Polar};
use maths3d::spherical::{self, Spherical, SphericalHp};
use wasm_bindgen::prelude::*;

/// The course's atan2: result in (−π, π], atan2(0, 0) = 0, atan2(−0, −1) = +π.
#[wasm_bindgen(js_name = atan2)]
pub fn atan2(y: &Num, x: &Num) -> Res<f64> {
    let c = Call("atan2");
    c.scalar(angles::atan2(c.num("y", y), c.num("x", x)))
}

/// `a − 2π⌊(a + π)/2π⌋`, in (−π, π].
#[wasm_bindgen(js_name = wrapPi)]
pub fn wrap_pi(a: &Num) -> Res<f64> {
    let c = Call("wrapPi");
    c.scalar(angles::wrap_pi(c.num("a", a)))
}

/// Radians → degrees.
#[wasm_bindgen(js_name = degrees)]
pub fn degrees(rad: &Num) -> Res<f64> {
    let c = Call("degrees");
    c.scalar(angles::degrees(c.num("rad", rad)))
}

/// Degrees → radians.
#[wasm_bindgen(js_name = radians)]
pub fn radians(deg: &Num) -> Res<f64> {
    let c = Call("radians");
    c.scalar(angles::radians(c.num("deg", deg)))
}

/// (r, θ) checked finite.
fn polar_args(c: Call, r: &Num, theta: &Num) -> Polar {
    Polar::new(c.num("r", r), c.num("θ", theta))
}

/// (x, y, z) checked finite.
fn xyz(c: Call, x: &Num, y: &Num, z: &Num) -> DVec3 {
    DVec3::new(c.num("x", x), c.num("y", y), c.num("z", z))
}

/// (r, θ) → [x, y].
#[wasm_bindgen(js_name = polarToCartesian)]
pub fn polar_to_cartesian(r: &Num, theta: &Num) -> Res<Floats> {
    let c = Call("polarToCartesian");
    c.out(polar::to_cartesian(polar_args(c, r, theta)).to_array())
}

/// (x, y) → canonical [r, θ].
#[wasm_bindgen(js_name = cartesianToPolar)]
pub fn cartesian_to_polar(x: &Num, y: &Num) -> Res<Floats> {
    let c = Call("cartesianToPolar");
    let p = polar::from_cartesian(DVec2::new(c.num("x", x), c.num("y", y)));
    c.out([p.r, p.theta])
}

/// (r, θ) → canonical [r, θ].
#[wasm_bindgen(js_name = canonicalPolar)]
pub fn canonical_polar(r: &Num, theta: &Num) -> Res<Floats> {
    let c = Call("canonicalPolar");
    let p = polar::canonical(polar_args(c, r, theta));
    c.out([p.r, p.theta])
}

/// The k-th alias ((−1)ᵏ r, θ + kπ).
#[wasm_bindgen(js_name = polarAlias)]
pub fn polar_alias(r: &Num, theta: &Num, k: &Num) -> Res<Floats> {
    let c = Call("polarAlias");
    let p = polar_args(c, r, theta);
    let k = c.num("k", k);
    if k.fract() != 0.0 || k.abs() > 1e6 {
        return Err(c.fail("k", Code::NotIntegerInRange, -1e6, 1e6, ""));
    }
    let p = polar::alias(p, k as i64);
    c.out([p.r, p.theta])
}

/// (r, θ, z) → [x, y, z].
#[wasm_bindgen(js_name = cylindricalToCartesian)]
pub fn cylindrical_to_cartesian(r: &Num, theta: &Num, z: &Num) -> Res<Floats> {
    let c = Call("cylindricalToCartesian");
    let cy = Cylindrical {
        r: c.num("r", r),
        theta: c.num("θ", theta),
        z: c.num("z", z),
    };
    c.out(cylindrical::to_cartesian(cy).to_array())
}

/// (x, y, z) → canonical [r, θ, z].
#[wasm_bindgen(js_name = cartesianToCylindrical)]
pub fn cartesian_to_cylindrical(x: &Num, y: &Num, z: &Num) -> Res<Floats> {
    let c = Call("cartesianToCylindrical");
    let cy = cylindrical::from_cartesian(xyz(c, x, y, z));
    c.out([cy.r, cy.theta, cy.z])
}

/// (r, θ, φ) checked finite.
fn spherical_args(c: Call, r: &Num, theta: &Num, phi: &Num) -> Spherical {
    Spherical {
        r: c.num("r", r),
        theta: c.num("θ", theta),
        phi: c.num("φ", phi),
    }
}

/// Math convention (right-handed, z up): (r, θ, φ) → [x, y, z].
#[wasm_bindgen(js_name = sphericalToCartesian)]
pub fn spherical_to_cartesian(r: &Num, theta: &Num, phi: &Num) -> Res<Floats> {
    let c = Call("sphericalToCartesian");
    let s = spherical_args(c, r, theta, phi);
    c.out(spherical::to_cartesian(s).to_array())
}

/// Math convention: (x, y, z) → canonical [r, θ, φ], φ ∈ [0, π].
#[wasm_bindgen(js_name = cartesianToSpherical)]
pub fn cartesian_to_spherical(x: &Num, y: &Num, z: &Num) -> Res<Floats> {
    let c = Call("cartesianToSpherical");
    let s = spherical::from_cartesian(xyz(c, x, y, z));
    c.out([s.r, s.theta, s.phi])
}

/// Math convention: canonical [r, θ, φ] of the same point.
#[wasm_bindgen(js_name = canonicalSpherical)]
pub fn canonical_spherical(r: &Num, theta: &Num, phi: &Num) -> Res<Floats> {
    let c = Call("canonicalSpherical");
    let s = spherical::canonical(spherical_args(c, r, theta, phi));
    c.out([s.r, s.theta, s.phi])
}

/// (r, h, p) checked finite.
pub(crate) fn hp(c: Call, r: &Num, h: &Num, p: &Num) -> SphericalHp {
    SphericalHp {
        r: c.num("r", r),
        h: c.num("h", h),
        p: c.num("p", p),
    }
}

/// Game convention (left-handed, y up): (r, h, p) → [x, y, z] with x = r cos p sin h,
/// y = −r sin p, z = r cos p cos h.
#[wasm_bindgen(js_name = sphericalHpToCartesian)]
pub fn spherical_hp_to_cartesian(r: &Num, h: &Num, p: &Num) -> Res<Floats> {
    let c = Call("sphericalHpToCartesian");
    c.out(spherical::hp_to_cartesian(hp(c, r, h, p)).to_array())
}

/// Game convention: (x, y, z) → canonical [r, h, p].
#[wasm_bindgen(js_name = cartesianToSphericalHp)]
pub fn cartesian_to_spherical_hp(x: &Num, y: &Num, z: &Num) -> Res<Floats> {
    let c = Call("cartesianToSphericalHp");
    let s = spherical::cartesian_to_hp(xyz(c, x, y, z));
    c.out([s.r, s.h, s.p])
}

/// Game convention: canonical [r, h, p] of the same point.
#[wasm_bindgen(js_name = canonicalSphericalHp)]
pub fn canonical_spherical_hp(r: &Num, h: &Num, p: &Num) -> Res<Floats> {
    let c = Call("canonicalSphericalHp");
    let s = spherical::hp_canonical(hp(c, r, h, p));
    c.out([s.r, s.h, s.p])
}

/// The alias (h + π, π − p) of the same point.
#[wasm_bindgen(js_name = sphericalHpAlias)]
pub fn spherical_hp_alias(r: &Num, h: &Num, p: &Num) -> Res<Floats> {
    let c = Call("sphericalHpAlias");
    let s = spherical::hp_alias(hp(c, r, h, p));
    c.out([s.r, s.h, s.p])
}
